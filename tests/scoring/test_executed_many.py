"""Whole-rollout scoring paths equal the frame-by-frame ones: PDM-Closed over every frame at once (the EP
reference), and the rollout's agent table sliced per 4 s window."""

import os

import numpy as np
import pytest

from cosim.map import load_map
from cosim.planners.pdm import PDMClosedPlanner
from cosim.session import ScenarioSpec, run_scenario


ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@pytest.fixture(scope="module")
def junction_run(tmp_path_factory):
    net = os.path.join(ROOT, "networks", "junction.net.xml")
    m = load_map(net)
    seen = []
    spec = ScenarioSpec(net, os.path.join(ROOT, "routes", "junction.rou.xml"), 25.0, 2, 20.0)
    log = run_scenario(spec, "idm", str(tmp_path_factory.mktemp("j")), m,
                       frame_hooks=(lambda obs, plan: seen.append(obs),))[2]
    return m, log, seen


def test_rollout_agent_table_windows_equal_agents_from_frames(junction_run):
    from cosim.scoring.layers import RolloutAgents, agents_from_frames

    _, log, _ = junction_run
    table = RolloutAgents(log.agents)
    red = np.random.default_rng(0).random((len(log.agents), 7)) < 0.1
    for k in list(range(0, len(log.agents), 7)) + [len(log.agents) - 12]:
        a, b = agents_from_frames(log.agents[k:k + 41], red[k:k + 41]), table.window(k, red[k:k + 41])
        assert a.ids == b.ids and a.n_objects > 0
        for f in ("boxes", "valid", "speed_mps", "is_agent", "first_speed_mps", "red_light", "radius_m", "track_bbox"):
            np.testing.assert_array_equal(getattr(b, f), getattr(a, f), err_msg=f)


def test_plan_many_equals_plan_frame_by_frame(junction_run):
    m, log, seen = junction_run
    assert len(seen) >= 20 and any(len(o.agents) for o in seen)
    pdm = PDMClosedPlanner(plan_steps=40)
    pdm.reset(m, log.route, 2)
    one = [pdm.plan(o) for o in seen]
    many = pdm.plan_many(seen)
    for a, b in zip(one, many):
        np.testing.assert_allclose(b.poses, a.poses, rtol=0, atol=1e-9)
        np.testing.assert_allclose(b.candidates, a.candidates, rtol=0, atol=1e-9)
    assert len({p.poses.round(3).tobytes() for p in one}) > 10  # the frames really differ


def test_rollout_agent_table_keeps_static_objects_and_gaps():
    # a cone (static) seen at some instants only, a car that leaves and comes back, an empty instant
    from cosim.scoring.layers import RolloutAgents, agents_from_frames
    from cosim.types import AgentStates, AgentType

    def at(uids, kinds, x0):
        n = len(uids)
        return AgentStates(np.array(uids), np.c_[x0 + np.arange(n), np.zeros(n)], np.full(n, 0.3), np.full(n, 2.0),
                           np.zeros(n), np.full(n, 4.0), np.full(n, 1.8), np.array(kinds, np.int8))

    car, cone = int(AgentType.CAR), int(AgentType.STATIC)
    frames = [at([7, 3], [car, cone], 0.0), AgentStates.empty(), at([3], [cone], 1.0), at([7], [car], 2.0)] * 12
    table = RolloutAgents(frames)
    red = np.zeros((len(frames), 2), bool)
    for k in (0, 1, 5, len(frames) - 3):
        a, b = agents_from_frames(frames[k:k + 41], red[k:k + 41]), table.window(k, red[k:k + 41])
        assert a.ids == b.ids
        for f in ("boxes", "valid", "speed_mps", "is_agent"):
            np.testing.assert_array_equal(getattr(b, f), getattr(a, f), err_msg=f)
    assert table.static.tolist() == [True, False]  # uid 3 (the cone), uid 7 (the car)


def test_a_block_of_frames_scores_as_its_frames_one_at_a_time(tmp_path):
    # the evaluator scores 16 frames per scorer call: each frame's numbers must be its own (a braking lead, so
    # that collisions, TTC, lights and comfort differ from frame to frame)
    from cosim.evaluation.frames import FRAME_KEYS, _reference_plans, score_frame_block
    from cosim.scoring.config import ScorerConfig
    from cosim.scoring.layers import scoring_map

    net = os.path.join(ROOT, "networks", "junction.net.xml")
    m = load_map(net)
    spec = ScenarioSpec(net, os.path.join(ROOT, "routes", "junction.rou.xml"), 25.0, 2, 20.0, "hard-braking-lead")
    log = run_scenario(spec, "idm", str(tmp_path), m)[2]
    cfg = ScorerConfig()
    layers = scoring_map(m, log.route)
    frames = [f for f in log.frames if f.step + cfg.n_samples - 1 < len(log.ego)]
    steps = np.array([f.step for f in frames])
    refs = _reference_plans(log, m, frames, steps, cfg)
    plans = [f.plan_poses for f in frames]
    block = score_frame_block(log, m, layers, frames, plans, refs, cfg)
    varied = {f"{v} {k}" for v in ("ps", "cl") for k in FRAME_KEYS if np.ptp(block[v][k]) > 0}
    assert {"ps nc", "ps ttc", "ps tlc", "cl hc"} <= varied, varied  # the frames really differ
    for i in range(len(frames)):
        one = score_frame_block(log, m, layers, frames[i:i + 1], plans[i:i + 1], refs[i:i + 1], cfg)
        for view in ("ps", "cl"):
            for k in FRAME_KEYS:
                np.testing.assert_allclose(block[view][k][i], one[view][k][0], rtol=0, atol=1e-9, err_msg=f"{view} {k} {i}")
        # tracked in one call of many proposals or of a few (numpy or float path): equal to rounding
        np.testing.assert_allclose(block["plan_states"][i], one["plan_states"][0], rtol=0, atol=1e-9)
