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


def test_copies_among_a_frames_proposals_are_tracked_once_and_scored_as_before(junction_run):
    """score_executed_many tracks and scores each frame's distinct proposals once (PDM-Closed's 15 hold about half
    copies); every subscore of every proposal, EP included, equals tracking and scoring all of them (to the rounding of the
    batch's shape, 1e-14 m of progress)."""
    from cosim.control import plan_to_reference, simulate
    from cosim.planners.idm_policy import idm_proposals_many
    from cosim.planners.pdm import LATERAL_OFFSETS_M, SPEED_FRACTIONS
    from cosim.scoring.config import ScorerConfig
    from cosim.scoring.executed import distinct_rows, score_executed_many
    from cosim.scoring.layers import constant_velocity_agents, scoring_map
    from cosim.scoring.scene import SceneBatch, ScoringScene
    from cosim.scoring.scorer import score_proposal_batch

    m, log, seen = junction_run
    cfg, layers = ScorerConfig(), scoring_map(m, log.route)
    obs = seen[::3]
    pdm = PDMClosedPlanner(plan_steps=40)
    pdm.reset(m, log.route, 2)
    props = idm_proposals_many(pdm.route, obs, [o.route_progress_m for o in obs], np.array(LATERAL_OFFSETS_M),
                               np.array(SPEED_FRACTIONS), steps=40, dt_s=0.1, cfg=pdm.idm)[:, :, 5:41:5]
    # cruising at the limit its 15 differ here (they copy each other where the speed fractions clip: waiting, following);
    # copies of three, the first twice, interleaved
    props = np.concatenate([props[:, :1], props[:, [4, 0]], props[:, 1:], props[:, [9, 0]]], 1)
    props[1::2, 3] = props[1::2, 4]  # every other frame: one distinct proposal fewer (padded in its scorer call)
    first, inverse = distinct_rows(props.reshape(len(obs), props.shape[1], -1))
    assert [len(u) for u in first][:4] == [15, 14, 15, 14] and inverse[0][:3].tolist() == [0, 1, 0]
    got = score_executed_many(obs, props, layers, m.num_lanes, cfg)
    for f, o in enumerate(obs):  # all of them, frame by frame
        refs = np.stack([plan_to_reference(o.ego_state, p, 0.5, 4.0, cfg.dt_s) for p in props[f]])
        states = simulate(refs, o.ego_state, cfg.dt_s)
        lane_states = np.zeros((1, m.num_lanes), np.int8)
        lane_states[0, o.map.lane] = o.map.tl_state
        scene = ScoringScene(layers.smap, constant_velocity_agents(o.agents, layers.red_light_mask(lane_states)[0],
                                                                   cfg.n_samples))
        want = score_proposal_batch(states[None], SceneBatch.stack([scene]), cfg, v1=False)
        for k, v in want.items():
            np.testing.assert_allclose(got[f][k], v[0], rtol=0, atol=1e-9, err_msg=f"{k} frame {f}")  # (batch rounding)


def test_the_windows_of_a_block_are_each_window(junction_run):
    """RolloutAgents.window_batch (a block of frames' 4 s windows gathered in one pass) is SceneBatch.from_tracks of
    each window_tracks: windows at the start, inside and running past the rollout's end, lights offset."""
    from cosim.scoring.layers import RolloutAgents, scoring_map
    from cosim.scoring.scene import SceneBatch

    m, log, _ = junction_run
    smap = scoring_map(m, log.route).smap
    table = RolloutAgents(log.agents)
    S = len(log.agents)
    red = np.random.default_rng(1).random((S + 5, smap.n_polygons)) < 0.3
    ks = np.arange(S)  # every window, the last ones running past the end
    want = SceneBatch.from_tracks(smap, [table.window_tracks(k, red[k + 5:k + 5 + 41], 41) for k in ks])
    got = table.window_batch(smap, ks, red, 5, 41)
    for f in ("red_light", "obj_start", "obj_group"):
        assert np.array_equal(getattr(got, f), getattr(want, f)), f
    assert got.agents.ids == want.agents.ids and len(got.agents.ids) > 20
    for f in ("boxes", "valid", "speed_mps", "is_agent", "first_speed_mps", "red_light", "radius_m", "track_bbox"):
        assert getattr(got.agents, f).tobytes() == getattr(want.agents, f).tobytes(), f
