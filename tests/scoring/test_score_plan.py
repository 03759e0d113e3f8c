"""score_plan: LQR-tracked reference + agent, human filter (§5.8, v2.2), EC (§5.5), EPDMS / PDMS."""

import numpy as np
import pytest
from scoring_helpers import X0, X1, rect, road_polygons, scene

from cosim.control import make_state
from cosim.scoring import Plan, PreviousFrame, ScorerConfig, score_plan

Y = -5.25


def _straight(x0: float, speed: float, n: int = 8, dt: float = 0.5) -> Plan:
    k = np.arange(1, n + 1)
    return Plan(np.stack([x0 + speed * dt * k, np.full(n, Y), np.zeros(n)], 1), dt)


def _stop(x0: float) -> Plan:
    return Plan(np.tile([x0, Y, 0.0], (8, 1)), 0.5)


def _gap_scene():
    """Roadblock E interrupted at x in [30, 31]: every car driving through fails DAC."""
    polys = [p for p in road_polygons() if p[2] != "E"]
    polys += [(rect(X0, -7.0, 30.0, 0.0), "ROADBLOCK", "Ea"), (rect(31.0, -7.0, X1, 0.0), "ROADBLOCK", "Eb")]
    return scene(polys=polys)


EGO = make_state(0.0, Y, 0.0, 10.0)


def test_clean_drive_scores_one():
    out = score_plan(scene(), EGO, _straight(0.0, 10.0), _straight(0.0, 10.0))
    assert out["epdms"] == pytest.approx(1.0) and out["pdms"] == pytest.approx(1.0)
    assert out["ec"] == {"computed": False, "denominator": 14.0}
    assert out["subscores"]["ec"] is None
    assert out["progress_m"]["agent"] == pytest.approx(out["progress_m"]["reference"])


def test_human_filter_forgives_a_shared_violation():
    sc = _gap_scene()
    out = score_plan(sc, EGO, _straight(0.0, 10.0), _straight(0.0, 10.0), human=_straight(0.0, 10.0))
    assert out["subscores_raw"]["dac"] == 0.0
    assert out["human"]["dac"] == 0.0
    assert out["subscores"]["dac"] == 1.0
    assert out["human_filter"] == {"applied": True, "forgiven": ["dac"]}
    # Everything else is 1 (EP: both proposals' masked progress is 0 -> floor -> 1).
    assert out["epdms"] == pytest.approx(1.0)
    assert out["pdms"] == 0.0  # v1.1 has no human filter
    assert out["pdm_score_v2"] == 0.0  # NAVSIM does not filter the pdm_score column


def test_human_filter_keeps_an_unshared_violation():
    sc = _gap_scene()
    # The human stops (the tracker still rolls ~11 m, front bumper < 16 m): human DAC 1.
    out = score_plan(sc, EGO, _straight(0.0, 10.0), _straight(0.0, 10.0), human=_stop(0.0))
    assert out["human"]["dac"] == 1.0
    assert out["subscores"]["dac"] == 0.0
    assert out["human_filter"]["forgiven"] == []
    assert out["epdms"] == 0.0


def test_human_filter_can_be_disabled():
    sc = _gap_scene()
    out = score_plan(
        sc, EGO, _straight(0.0, 10.0), _straight(0.0, 10.0), human=_straight(0.0, 10.0),
        cfg=ScorerConfig(human_filter=False),
    )
    assert out["subscores"]["dac"] == 0.0 and out["epdms"] == 0.0


def test_ec_with_previous_frame():
    prev_ego = make_state(-5.0, Y, 0.0, 10.0)
    same = PreviousFrame(prev_ego, _straight(-5.0, 10.0), 0.5)
    out = score_plan(scene(), EGO, _straight(0.0, 10.0), _straight(0.0, 10.0), previous=same)
    assert out["subscores"]["ec"] == 1.0
    assert out["ec"] == {"computed": True, "denominator": 16.0}
    assert out["epdms"] == pytest.approx(1.0)
    # The previous frame planned to stop: very different accelerations over the 3.5 s overlap.
    stop = PreviousFrame(prev_ego, _stop(-5.0), 0.5)
    out = score_plan(scene(), EGO, _straight(0.0, 10.0), _straight(0.0, 10.0), previous=stop)
    assert out["subscores"]["ec"] == 0.0
    assert out["epdms"] == pytest.approx(14.0 / 16.0)


def test_ep_against_a_faster_reference():
    out = score_plan(scene(), EGO, _straight(0.0, 5.0), _straight(0.0, 10.0))
    ep = out["subscores"]["ep"]
    assert ep == pytest.approx(out["progress_m"]["agent"] / out["progress_m"]["reference"])
    assert 0.5 < ep < 0.8  # the agent brakes from 10 to 5 m/s through the tracker
    assert out["epdms"] == pytest.approx((5 * ep + 5 + 2 + 2) / 14)
    assert out["reference"]["ep"] == 1.0


def test_bad_plan_is_rejected():
    with pytest.raises(ValueError, match="plan"):
        score_plan(scene(), EGO, Plan(np.zeros((0, 3)), 0.5), _straight(0.0, 10.0))


def test_metric_functions_match_score_proposals():
    from scoring_helpers import const_states, track

    from cosim.scoring import metrics, score_proposals

    sc = scene([track(30.0, -1.75, 0.0), track(1.461 + 5.0 * np.linspace(0, 4, 41), -1.75, 5.0)])
    states = np.stack([const_states(0.0, -1.75, 10.0), const_states(0.0, -5.25, 5.0), const_states(0.0, -6.0, 3.0)])
    out = score_proposals(states, sc)
    np.testing.assert_array_equal(metrics.no_at_fault_collisions(states, sc), out["nc"])
    np.testing.assert_array_equal(metrics.drivable_area_compliance(states, sc), out["dac"])
    np.testing.assert_array_equal(metrics.driving_direction_compliance(states, sc), out["ddc"])
    np.testing.assert_array_equal(metrics.traffic_light_compliance(states, sc), out["tlc"])
    np.testing.assert_array_equal(metrics.time_to_collision_within_bound(states, sc), out["ttc"])
    np.testing.assert_array_equal(metrics.time_to_collision_within_bound(states, sc, version="v1"), out["ttc_v1"])
    np.testing.assert_array_equal(metrics.lane_keeping(states, sc), out["lk"])
    np.testing.assert_allclose(metrics.ego_progress_raw_m(states, sc), out["progress_m"])
    np.testing.assert_array_equal(metrics.comfort_v1(states), out["c"])
    np.testing.assert_array_equal(metrics.history_comfort(states, None), out["hc"])
