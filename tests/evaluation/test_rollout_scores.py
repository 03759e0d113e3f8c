"""Rollout-level scoring on hand-made nets: the expert scores near 1, constant velocity is penalised
where it should be, scores.json has NAVSIM's headline numbers, the two-stage replay is exact."""

import json
import os

import numpy as np
import pytest

from cosim.cli import main
from cosim.evaluation.report import evaluate
from cosim.map import load_map
from cosim.session import ScenarioSpec, run_scenario

LEFT_TURN = '<routes><route id="ego" edges="w_in c_n"/></routes>'


@pytest.fixture(scope="module")
def left_turn(nets, tmp_path_factory):
    d = tmp_path_factory.mktemp("lt")
    routes = d / "lt.rou.xml"
    routes.write_text(LEFT_TURN)
    spec = ScenarioSpec(nets["cross"], str(routes), seconds=30.0, seed=1, warmup_s=0.0)
    m = load_map(nets["cross"])
    runs = {p: run_scenario(spec, p, str(d), m)[2] for p in ("expert", "cv", "pdm")}
    return m, spec, runs


def test_expert_scores_near_one(left_turn):
    m, _, runs = left_turn
    s = evaluate(runs["expert"], m, None)
    assert s["epdms"] > 0.9 and s["nc"] == 1.0 and s["dac"] == 1.0


def test_constant_velocity_is_penalised_for_leaving_the_road(left_turn):
    m, _, runs = left_turn
    cv = evaluate(runs["cv"], m, runs["expert"])
    ex = evaluate(runs["expert"], m, None)
    # cv drives straight through the junction instead of turning left: off the route, off the road
    assert cv["scenario"]["left_drivable_area"] or cv["ddc"] < 1.0
    assert cv["epdms"] < ex["epdms"] - 0.05
    assert cv["scenario"]["route_completion"] < 0.6


def test_pdm_drives_the_turn_cleanly(left_turn):
    m, _, runs = left_turn
    s = evaluate(runs["pdm"], m, runs["expert"])
    ex = evaluate(runs["expert"], m, None)
    assert s["scenario"]["route_completion"] > ex["scenario"]["route_completion"] - 0.15
    assert not s["scenario"]["at_fault_collision"] and not s["scenario"]["left_drivable_area"]
    assert s["epdms"] > 0.8
    assert all(np.isfinite(s["open_loop"][f"l2_{h}s"]) for h in (1, 2, 3, 4))


def test_two_stage_replay_reproduces_stage_one_exactly(left_turn, tmp_path):
    from cosim.evaluation.robustness import RobustnessConfig, two_stage

    m, spec, runs = left_turn
    cfg = RobustnessConfig(stage2_s=6.0, perturbations=((0.3, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0)))
    r = two_stage(spec, "pdm", runs["pdm"], m, str(tmp_path), cfg)
    assert all(x["replay_exact"] for x in r["restarts"])
    w = [x["weight"] for x in r["restarts"]]
    assert w[1] == 1.0 and w[0] == pytest.approx(np.exp(-0.09 / 0.2))
    s2 = sum(wi * x["epdms"] for wi, x in zip(w, r["restarts"])) / sum(w)
    assert r["epdms_two_stage"] == pytest.approx(r["stage1_epdms"] * s2)


def test_scores_json_has_the_headline_numbers(nets, tmp_path):
    out = str(tmp_path / "run")
    assert main(["sim", "--net", nets["cross"], "--planner", "idm", "--seconds", "12", "--warmup", "5",
                 "--out", out, "--quiet"]) == 0
    s = json.load(open(os.path.join(out, "scores.json")))
    for k in ("epdms", "pdms", "nc", "dac", "ddc", "tlc", "ep", "ttc", "c", "lk", "hc", "ec"):
        assert s[k] is None or 0.0 <= s[k] <= 1.0, k
    assert s["planner"] == "idm" and s["seed"] == 0 and s["network"].endswith("cross.net.xml")
    assert len(s["closed_loop"]["per_frame"]["epdms"]) == len(s["pseudo_sim"]["per_frame"]["epdms"]) > 0
    assert {"scenario", "nuplan", "bench2drive", "open_loop"} <= set(s)


def test_open_loop_numbers_do_not_depend_on_the_plans_spacing(left_turn):
    """The same plans given at 0.1 s instead of 0.5 s: the same L2, collision rate and TPC."""
    from dataclasses import replace

    from cosim.control.simulate import interpolate_poses

    m, _, runs = left_turn
    log = runs["pdm"]
    ego = np.asarray(log.ego)
    fine = []
    for f in log.frames:
        t = 0.5 * np.arange(len(f.plan_poses) + 1)
        p = interpolate_poses(t, np.vstack([ego[f.step, :3], f.plan_poses]), 0.1 * np.arange(1, 5 * len(f.plan_poses) + 1))
        fine.append(replace(f, plan_poses=p, plan_dt_s=0.1, candidates=None))
    a = evaluate(log, m, runs["expert"])["open_loop"]
    b = evaluate(replace(log, frames=fine), m, runs["expert"])["open_loop"]
    for k in ("l2_1s", "l2_2s", "l2_3s", "col_1s", "col_3s", "tpc_1s", "tpc_3s"):
        assert b[k] == pytest.approx(a[k], abs=1e-6), k



def test_frames_score_the_same_however_they_are_batched(left_turn):
    """The expert reference's process scores frames in whatever batches the stream brings, the scoring itself in
    blocks of FRAME_BLOCK: the EP reference plans and both views must be the same bits either way."""
    from cosim.evaluation.frames import concat_blocks, frame_inputs, red_mask, reference_plans, score_frame_block
    from cosim.scoring.config import ScorerConfig
    from cosim.scoring.layers import scoring_map

    m, _, runs = left_turn
    log, cfg = runs["pdm"], ScorerConfig()
    frames = [f for f in log.frames if f.step + cfg.n_samples - 1 < len(log.ego)][:20]
    inputs = [frame_inputs(log, f, f.step) for f in frames]
    layers = scoring_map(m, log.route)
    red = red_mask(log, m, layers)

    def scored(cuts):
        refs, blocks = [], []
        for i0, i1 in zip((0,) + cuts, cuts + (len(frames),)):
            refs += reference_plans(m, log.route, log.seed, inputs[i0:i1], cfg)
            blocks.append(score_frame_block(log, m, layers, frames[i0:i1], [f.plan_poses for f in frames[i0:i1]],
                                            refs[i0:i1], cfg, None, red))
        return np.array(refs), concat_blocks(blocks)

    refs, whole = scored(())
    for cuts in ((1,), (3, 4, 11), tuple(range(1, 20))):
        r, b = scored(cuts)
        np.testing.assert_array_equal(r, refs)
        np.testing.assert_array_equal(b["plan_states"], whole["plan_states"])
        for view in ("ps", "cl"):
            for k, v in whole[view].items():
                np.testing.assert_array_equal(b[view][k], v, err_msg=f"{cuts} {view} {k}")
