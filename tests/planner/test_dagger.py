"""DAgger data collection: the labels are the teacher's (PDM-Closed's) plans from the visited states,
the executed plan is the teacher's with probability beta and the learner's otherwise, a push moves the
ego off the learner's path, and the rounds never touch held-out networks or seeds."""

import os

import numpy as np
import pytest

from cosim.map import load_map
from cosim.planners import make_planner
from cosim.session import ScenarioSpec, run_scenario
from planner.dagger import DaggerPlanner, round_scenarios
from planner.features import se2_inv_apply

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NET = os.path.join(ROOT, "networks", "junction.net.xml")
SPEC = ScenarioSpec(NET, os.path.join(ROOT, "routes", "junction.rou.xml"), 8.0, 4, 20.0)


@pytest.fixture(scope="module")
def m():
    return load_map(NET)


def collect(m, tmp, beta, perturb_p=0.0):
    p = DaggerPlanner(make_planner("momadv2"), make_planner("pdm"), beta, seed=0, perturb_p=perturb_p)
    return p, run_scenario(SPEC, p, str(tmp), m)[2]


def test_beta_one_drives_the_teacher_and_labels_are_its_plans(m, tmp_path):
    p, log = collect(m, tmp_path / "d", 1.0)
    ref = run_scenario(SPEC, "pdm", str(tmp_path / "r"), m)[2]
    assert np.array_equal(np.asarray(log.ego), np.asarray(ref.ego))  # the teacher drove
    assert len(p.rows) == len(ref.frames) >= 10
    for row, fr, st in zip(p.rows, ref.frames, (np.asarray(ref.ego)[f.step] for f in ref.frames)):
        want = se2_inv_apply(fr.plan_poses[:12, :2], st[0], st[1], st[2])
        assert np.allclose(row["future"][:, :2], want, atol=1e-4)  # float32 labels
        assert row["frame_id"] == fr.frame_id


def test_beta_zero_drives_the_learner_and_the_teacher_only_labels(m, tmp_path):
    p, log = collect(m, tmp_path / "d", 0.0)
    ref = run_scenario(SPEC, "momadv2", str(tmp_path / "r"), m)[2]
    assert np.array_equal(np.asarray(log.ego), np.asarray(ref.ego))
    first = log.frames[5]
    st = np.asarray(log.ego)[first.step]
    lab = p.rows[5]["future"][:, :2]
    mine = se2_inv_apply(first.plan_poses[:12, :2], st[0], st[1], st[2])
    assert np.abs(lab - mine).max() > 0.05  # the label is not the executed learner plan


def test_a_push_moves_the_ego_off_the_learners_path(m, tmp_path):
    _, pushed = collect(m, tmp_path / "p", 0.0, perturb_p=1.0)
    _, plain = collect(m, tmp_path / "q", 0.0)
    d = np.hypot(*(np.asarray(pushed.ego)[:, :2] - np.asarray(plain.ego)[:, :2]).T)
    assert d.max() > 0.3


def test_rounds_use_new_seeds_on_training_nets_only(tmp_path):
    for rnd in (1, 2):
        sc = round_scenarios(str(tmp_path), rnd, quick=True)
        assert sc and all(s["split"] == "train" for s in sc)
        nets = {s["net"][1] if isinstance(s["net"], tuple) else os.path.basename(s["net"]) for s in sc}
        assert not any(n.endswith("_val") for n in nets)
        assert all(os.path.dirname(s["net"]) == os.path.join(ROOT, "networks") for s in sc if isinstance(s["net"], str))
        assert all(s["seed"] >= 5000 for s in sc) and any(s.get("hard") for s in sc)
        assert len({s["id"] for s in sc}) == len(sc)
    a, b = round_scenarios(str(tmp_path), 1, True), round_scenarios(str(tmp_path), 2, True)
    assert {s["seed"] for s in a}.isdisjoint({s["seed"] for s in b})


def test_memory_windows_step_one_planning_interval_in_either_kind_of_data():
    """Expert data has a frame every 0.1 s (a planning interval is 5 frames), DAgger data a frame per
    planning interval: SSM-Q's history slot k must be k * 0.5 s back in both."""
    import torch

    from planner.train import window

    class DS:  # two rollouts of 30 frames: expert (stride 5) then DAgger (stride 1)
        start = torch.tensor([0] * 30 + [30] * 30)
        stride = torch.tensor([5] * 30 + [1] * 30)
        a = {"command": torch.zeros(60, dtype=torch.long)}
        pose = torch.zeros(60, 3)

    pose = torch.zeros(60, 3)
    pose[:, 0] = torch.arange(60, dtype=torch.float32)  # x encodes the frame index
    DS.pose = pose
    cache = (torch.arange(60, dtype=torch.float32)[:, None, None].expand(60, 2, 4).clone(), torch.zeros(60, 2, 12, 2))
    h = window(DS, cache, torch.tensor([25, 55]), 4, torch.Generator().manual_seed(0), trunc_p=0.0)
    assert h["hist_Q"][0, :, 0, 0].tolist() == [20.0, 15.0, 10.0, 5.0]
    assert h["hist_Q"][1, :, 0, 0].tolist() == [54.0, 53.0, 52.0, 51.0]
    assert h["hist_present"].all()
