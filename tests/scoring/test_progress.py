"""EP (§4.3): raw progress, v1.1 masked and v2 unmasked normalisation, the 5 m floor."""

import numpy as np
from scoring_helpers import const_states, scene, track

from cosim.scoring import ScorerConfig, score_proposals
from cosim.scoring.progress import ego_progress_v1, ego_progress_v2

CFG = ScorerConfig()


def test_floor_both_below_5m_gives_ep_1():
    raw = np.array([4.0, 1.0])
    np.testing.assert_array_equal(ego_progress_v2(raw, np.ones(2), CFG), [1.0, 1.0])
    np.testing.assert_array_equal(ego_progress_v1(raw, np.ones(2), CFG), [1.0, 1.0])
    # v1.1 keeps EP = 0 where a multiplier is 0; v2 does not.
    np.testing.assert_array_equal(ego_progress_v1(raw, np.array([1.0, 0.0]), CFG), [1.0, 0.0])
    np.testing.assert_array_equal(ego_progress_v2(raw, np.array([1.0, 0.0]), CFG), [1.0, 1.0])


def test_ratio_and_masking():
    raw = np.array([40.0, 20.0])  # [reference, agent]
    np.testing.assert_allclose(ego_progress_v2(raw, np.ones(2), CFG), [1.0, 0.5])
    np.testing.assert_allclose(ego_progress_v1(raw, np.ones(2), CFG), [1.0, 0.5])
    # Reference fails a multiplier: its progress no longer bounds the agent.
    np.testing.assert_allclose(ego_progress_v2(raw, np.array([0.0, 1.0]), CFG), [1.0, 1.0])  # clip(40/20)
    np.testing.assert_allclose(ego_progress_v1(raw, np.array([0.0, 1.0]), CFG), [0.0, 1.0])
    # Static-object collision of the reference (NC 0.5) halves its bound: 20 / max(20, 20).
    np.testing.assert_allclose(ego_progress_v2(raw, np.array([0.5, 1.0]), CFG), [1.0, 1.0])
    # Exactly 5 m is not above the floor.
    np.testing.assert_allclose(ego_progress_v2(np.array([5.0, 2.0]), np.ones(2), CFG), [1.0, 1.0])


def test_progress_through_score_proposals():
    # Box-centre progress along the centerline: 10 m/s and 5 m/s for 4 s = 40 m and 20 m.
    states = np.stack([const_states(0.0, -5.25, 10.0), const_states(0.0, -5.25, 5.0)])
    out = score_proposals(states, scene(), CFG)
    np.testing.assert_allclose(out["progress_m"], [40.0, 20.0], atol=1e-9)
    np.testing.assert_allclose(out["ep"], [1.0, 0.5], atol=1e-12)
    # Weighted v2 score of the agent: (5·0.5 + 5 + 2 + 2) / 14; v1.1: (5·0.5 + 5 + 2) / 12.
    np.testing.assert_allclose(out["pdm_score_v2"][1], 11.5 / 14)
    np.testing.assert_allclose(out["pdm_score_v1"][1], 9.5 / 12)
    # Both slow (< 5 m): EP 1 for both.
    slow = np.stack([const_states(0.0, -5.25, 1.0), const_states(0.0, -5.25, 0.5)])
    np.testing.assert_array_equal(score_proposals(slow, scene(), CFG)["ep"], [1.0, 1.0])


def test_backwards_motion_is_zero_progress():
    out = score_proposals(const_states(0.0, -5.25, 5.0, heading=np.pi)[None], scene(), CFG)
    assert out["progress_m"][0] == 0.0


def test_agent_behind_a_failing_reference():
    # Reference (index 0) hits a stopped car (NC 0): masked bound 0. Agent progress 20 m is the
    # normaliser: v2 EP of the agent 1; v1.1 also 1 (its own masked progress is the max).
    sc = scene([track(30.0, -1.75, 0.0)])
    states = np.stack([const_states(0.0, -1.75, 10.0), const_states(0.0, -5.25, 5.0)])
    out = score_proposals(states, sc, CFG)
    assert out["nc"][0] == 0.0 and out["nc"][1] == 1.0
    np.testing.assert_allclose(out["ep"], [1.0, 1.0])
    np.testing.assert_allclose(out["ep_v1"], [0.0, 1.0])
