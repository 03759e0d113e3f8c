"""The planning view's agent forecasts (cosim.scoring.layers.constant_velocity_agents): constant velocity, as
PDM-Closed plans; with braking_mps2, an agent braking harder than that keeps braking until it stands."""

import numpy as np

from cosim.scoring.layers import constant_velocity_agents
from cosim.types import AgentStates, AgentType


def _agents(speed, accel):
    n = len(speed)
    return AgentStates(np.arange(1, n + 1), np.column_stack([np.zeros(n), 10.0 * np.arange(n)]), np.zeros(n),
                       np.array(speed, float), np.array(accel, float), np.full(n, 4.0), np.full(n, 2.0),
                       np.full(n, int(AgentType.CAR), np.int8))


def test_a_braking_agent_keeps_braking_to_a_stop_and_the_others_keep_their_speed():
    a = _agents([10.0, 10.0, 0.0], [-5.0, -0.3, -5.0])  # braking hard; easing off; standing
    t = 0.1 * np.arange(41)
    cv = constant_velocity_agents(a, np.zeros(0, bool))
    np.testing.assert_allclose(cv.boxes[:, 0, 0], 10.0 * t)  # CV: the braking lead 40 m on at 4 s
    got = constant_velocity_agents(a, np.zeros(0, bool), braking_mps2=0.5)
    # 10 m/s at -5 m/s^2: 7.5 m at 1 s, standing after 2 s at 10 m (hand kinematics, not the formula's code)
    np.testing.assert_allclose(got.boxes[[10, 20, 30, 40], 0, 0], [7.5, 10.0, 10.0, 10.0], atol=1e-12)
    np.testing.assert_allclose(got.speed_mps[[0, 10, 20, 40], 0], [10.0, 5.0, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(got.boxes[:, 1], cv.boxes[:, 1])  # -0.3 m/s^2: under the threshold, CV
    np.testing.assert_allclose(got.boxes[:, 2], cv.boxes[:, 2])  # standing: stays
    np.testing.assert_allclose(got.boxes[:, :, 1:], cv.boxes[:, :, 1:])  # only along its heading, only x here


def test_a_batch_of_frames_is_each_frames_view():
    """constant_velocity_batch (PDM-Closed's and the rules' planning views of a block of frames, moved in one pass)
    is SceneBatch.from_tracks of each frame's constant_velocity_tracks: the same objects, groups and lights, frames
    without agents and with braking ones among them."""
    from scoring_helpers import build_map

    from cosim.scoring.layers import constant_velocity_batch, constant_velocity_tracks
    from cosim.scoring.scene import SceneBatch

    smap = build_map()
    rng = np.random.default_rng(6)
    frames = [_agents(rng.uniform(0, 12, n), rng.uniform(-6, 1, n)) for n in (3, 0, 5, 1, 0, 4)]
    red = rng.random((len(frames), smap.n_polygons)) < 0.5
    want = SceneBatch.from_tracks(smap, [constant_velocity_tracks(a, r, braking_mps2=2.0) for a, r in zip(frames, red)])
    got = constant_velocity_batch(smap, frames, red, braking_mps2=2.0)
    for f in ("red_light", "obj_start", "obj_group"):
        assert np.array_equal(getattr(got, f), getattr(want, f)), f
    assert got.agents.ids == want.agents.ids
    for f in ("boxes", "valid", "speed_mps", "is_agent", "first_speed_mps", "red_light", "radius_m", "track_bbox"):
        assert getattr(got.agents, f).tobytes() == getattr(want.agents, f).tobytes(), f
    assert (red[0] != red[2]).any() and (got.agents.speed_mps[-1] < got.agents.speed_mps[0]).any()  # lights differ; some brake
