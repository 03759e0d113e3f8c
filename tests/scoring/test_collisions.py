"""NC (§4.1) and TTC (§4.4) on hand-built scenes; expected values worked out from the definitions."""

import numpy as np
import pytest
from scoring_helpers import FRONT_M, REAR_M, TIME, const_states, scene, track

from cosim.scoring import ScorerConfig, score_proposals

CFG = ScorerConfig()
Y = -5.25  # centre of lane E_0


def _score(states, sc):
    return score_proposals(np.asarray(states)[None] if np.ndim(states) == 2 else states, sc, CFG)


def test_rear_ended_by_faster_car_is_not_at_fault():
    # Ego 5 m/s; a car 2 m behind at 8 m/s closes at 3 m/s: first overlap t = 0.7 s with its
    # centroid straight behind the rear axle (180° > 150°): ACTIVE_REAR, so the car goes on the
    # ignore list. It then drives "through" the ego and would touch the front edge at t ≈ 2.4 s
    # (ACTIVE_FRONT, at fault) -- ignored because the list is sticky.
    car_front0 = -REAR_M - 2.0
    sc = scene([track(car_front0 - 2.25 + 8.0 * TIME, Y, 8.0)])
    out = _score(const_states(0.0, Y, 5.0), sc)
    assert out["nc"][0] == 1.0
    # NAVSIM quirk kept: TTC compares the ego rear axle at t with the car at t + 0.9 s, which is
    # then ahead of it (at t = 0 the car centroid at 0.9 s is 1.8 m ahead of the rear axle).
    assert out["ttc"][0] == 0.0


def test_driving_into_a_stopped_car_is_at_fault():
    # Ego 10 m/s, front bumper at 4.049 m; stopped car's rear at 20 m: overlap from t = 1.6 s.
    sc = scene([track(20.0 + 2.25, Y, 0.0)])
    out = _score(const_states(0.0, Y, 10.0), sc)
    assert out["nc"][0] == 0.0
    assert out["ttc"][0] == 0.0 and out["ttc_v1"][0] == 0.0
    assert out["multiplicative"][0] == 0.0 and out["pdm_score_v2"][0] == 0.0 and out["pdm_score_v1"][0] == 0.0


def test_static_object_scores_half():
    sc = scene([track(20.0 + 0.5, Y, 0.0, length=1.0, width=1.0, agent=False)])
    out = _score(const_states(0.0, Y, 10.0), sc)
    assert out["nc"][0] == 0.5
    assert out["multiplicative"][0] == 0.5


def test_collision_type_uses_first_appearance_speed():
    # Same geometry as the rear-end case, but the car's first record has speed 0: it is a
    # "stopped track" for the whole horizon, so being rear-ended by it is at fault (§11.3).
    car_x = -REAR_M - 2.0 - 2.25 + 8.0 * TIME
    speed = np.full(41, 8.0)
    speed[0] = 0.0
    out = _score(const_states(0.0, Y, 5.0), scene([track(car_x, Y, speed)]))
    assert out["nc"][0] == 0.0
    # First seen at frame 5 (absent before) with 8 m/s: a moving track again -> rear, not at fault.
    valid = np.arange(41) >= 5
    out = _score(const_states(0.0, Y, 5.0), scene([track(car_x, Y, speed, valid=valid)]))
    assert out["nc"][0] == 1.0


def test_stopped_ego_is_not_at_fault_and_has_no_ttc():
    # Ego stands still (speed 0 <= 0.05); a car from behind at 5 m/s runs into it.
    car_x = -REAR_M - 1.0 - 2.25 + 5.0 * TIME
    out = _score(const_states(0.0, Y, 0.0), scene([track(car_x, Y, 5.0)]))
    assert out["nc"][0] == 1.0
    assert out["ttc"][0] == 1.0  # ego speed < 0.005 m/s: every TTC pair is skipped


@pytest.mark.parametrize("ego_y, car_y0, expected", [(Y, -1.75, 1.0), (-3.4, 0.1, 0.0)])
def test_lateral_collision_fault_depends_on_multiple_lanes(ego_y, car_y0, expected):
    # A car alongside (centroid level with the ego box centre, same speed) drifts right at 1 m/s
    # and touches the ego's left side at t = 1.5 s: relative angle 54° (not behind), front edge
    # x = rear + 4.049 beyond the car (x <= rear + 3.711): ACTIVE_LATERAL. Within lane E_0 that
    # is not at fault; straddling E_0 / E_1 (MULTIPLE_LANES) it is.
    ego = const_states(0.0, ego_y, 5.0)
    car = track(1.461 + 5.0 * TIME, car_y0 - 1.0 * TIME, 5.0)
    out = _score(ego, scene([car]))
    assert out["nc"][0] == expected


def test_ttc_violation_ahead_without_collision():
    # Ego brakes from 10 m/s at -4 m/s^2 and stops after 12.5 m (front at 16.549 m); a stopped car's
    # rear is at 17.549 m, so no overlap ever (NC 1). The constant-velocity projection does
    # overlap: at t = 1.6 s the front is at 14.93 m and v·0.9 s = 3.24 m reaches 18.17 m.
    ego = const_states(0.0, Y, 10.0, accel=-4.0)
    rear = FRONT_M + 13.5
    out = _score(ego, scene([track(rear + 2.25, Y, 0.0)]))
    assert out["nc"][0] == 1.0
    assert out["ttc"][0] == 0.0 and out["ttc_v1"][0] == 0.0
    # 3 m farther away the projection peaks at 18.17 m < 20.549 m: TTC 1.
    out = _score(ego, scene([track(rear + 3.0 + 2.25, Y, 0.0)]))
    assert out["ttc"][0] == 1.0 and out["nc"][0] == 1.0


def test_v1_ttc_reaches_past_4s_with_a_5s_observation_v2_stops_at_step_31():
    # v1.1 observations cover 5 s (51 frames). Ego at a constant 4 m/s; a stopped car whose rear is
    # 18 m ahead of the front bumper is reached at t = 4.5 s: no collision within 4 s (NC 1).
    # With constant speed the projection equals the future position, so TTC fails iff contact
    # happens at some t + Δ with t in the evaluated range: v1.1 (t <= 4.0 s, Δ <= 0.9 s) sees
    # t = 3.6 s + 0.9 s; v2 (t <= 3.1 s) does not.
    ego = const_states(0.0, Y, 4.0)
    out = _score(ego, scene([track(FRONT_M + 18.0 + 2.25, Y, 0.0)], n_frames=51))
    assert out["nc"][0] == 1.0
    assert out["ttc"][0] == 1.0
    assert out["ttc_v1"][0] == 0.0
    # With only 41 frames the v1.1 variant cannot look past 4.0 s either.
    out = _score(ego, scene([track(FRONT_M + 18.0 + 2.25, Y, 0.0)]))
    assert out["ttc_v1"][0] == 1.0


def test_fcl_and_sat_narrow_phase_agree():
    sc = scene([track(20.0 + 2.25, Y, 0.0), track(1.461 + 5.0 * TIME, -1.75 - TIME, 5.0)])
    states = np.stack([const_states(0.0, Y, 10.0), const_states(0.0, Y, 5.0)])
    a = score_proposals(states, sc, ScorerConfig(collision_narrow_phase="fcl"))
    b = score_proposals(states, sc, ScorerConfig(collision_narrow_phase="sat"))
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)
