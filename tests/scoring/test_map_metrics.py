"""DAC (§4.2), DDC (§5.1 / §4.6), TLC (§5.2), LK (§5.3) and the ego-area flags (§3)."""

import numpy as np
import pytest
from scoring_helpers import TIME, X0, X1, build_agents, build_map, const_states, rect, road_polygons, scene

from cosim.control.state import StateIndex as S
from cosim.scoring import ScorerConfig, ScoringScene, score_proposals
from cosim.scoring.ego_area import compute_ego_area, ego_geometry

CFG = ScorerConfig()


def _score(states, sc):
    states = np.asarray(states)
    return score_proposals(states[None] if states.ndim == 2 else states, sc, CFG)


# ---------------------------------------------------------------------------------------- DAC
def test_one_corner_off_the_road_fails_dac():
    # Ego centre y = -6.0: right corners at y = -7.1485, 0.15 m outside roadblock E (y >= -7).
    out = _score(np.stack([const_states(0.0, -6.0, 5.0), const_states(0.0, -5.25, 5.0)]), scene())
    np.testing.assert_array_equal(out["dac"], [0.0, 1.0])
    assert out["multiplicative"][0] == 0.0 and out["pdm_score_v1"][0] == 0.0


def test_lane_polygons_alone_are_not_drivable():
    # Only LANE polygons (no roadblock): every corner is "non-drivable" (§3).
    polys = [(rect(X0, -7, X1, -3.5), "LANE", "E_0")]
    out = _score(const_states(0.0, -5.25, 5.0), scene(polys=polys, route=("E_0",)))
    assert out["dac"][0] == 0.0


def test_ego_area_flags():
    smap = build_map()
    states = np.stack([const_states(0.0, -5.25, 5.0), const_states(0.0, -3.4, 5.0), const_states(0.0, 1.75, 5.0)])
    area = compute_ego_area(ego_geometry(states, CFG), smap)
    np.testing.assert_array_equal(area.multiple_lanes.all(axis=1), [False, True, False])
    np.testing.assert_array_equal(area.oncoming.all(axis=1), [False, False, True])  # W_0 is off route
    assert not area.non_drivable.any()



def test_multiple_lanes_counts_every_lane_of_every_corner():
    """MULTIPLE_LANES on overlapping lanes (a wide lane over two narrow ones, a short one inside), random poses of
    many proposals, against the rectangles tested directly: a corner in more than one lane, one lane holding all
    4 corners, corners in no lane."""
    lanes = {"E_0": (-7.0, -3.5), "E_1": (-3.5, 0.0), "WIDE": (-6.0, -0.5), "W_0": (0.0, 3.5)}
    short = (40.0, 60.0, -7.0, -2.0)  # x0, x1, y0, y1
    polys = [(rect(X0, -7.0, X1, 3.5), "ROADBLOCK", "R")] + [(rect(X0, y0, X1, y1), "LANE", k) for k, (y0, y1) in lanes.items()]
    polys.append((rect(short[0], short[2], short[1], short[3]), "LANE", "SHORT"))
    smap = build_map(polys, route=("E_0", "E_1", "WIDE", "SHORT"))
    rng = np.random.default_rng(11)
    n = 40
    states = np.stack([const_states(rng.uniform(0, 70), rng.uniform(-8, 4), rng.uniform(0, 3),
                                    heading=rng.uniform(-0.6, 0.6)) for _ in range(n)])
    geo = ego_geometry(states, CFG)
    area = compute_ego_area(geo, smap)
    x, y = geo.corners[..., 0], geo.corners[..., 1]  # (n, T, 4)
    rects = [(X0, X1, y0, y1) for y0, y1 in lanes.values()] + [short]
    inside = np.stack([(x > a) & (x < b) & (y > c) & (y < d) for a, b, c, d in rects], -1)  # (n, T, 4, lanes)
    want = (inside.any(2).sum(-1) > 1) & ~inside.all(2).any(-1)
    assert want.any() and (~want).any() and (inside.all(2).any(-1) & (inside.any(2).sum(-1) > 1)).any()
    np.testing.assert_array_equal(area.multiple_lanes, want)


# ---------------------------------------------------------------------------------------- DDC
@pytest.mark.parametrize("speed, expected", [(10.0, 0.0), (3.0, 0.5), (1.5, 1.0)])
def test_ddc_in_the_oncoming_lane(speed, expected):
    # Centre in the off-route lane W_0 the whole time. The worst window sums 11 increments of
    # speed·0.1 s: 11 m (>= 6 -> 0), 3.3 m (2..6 -> 0.5), 1.65 m (< 2 -> 1).
    out = _score(const_states(0.0, 1.75, speed), scene())
    assert out["ddc"][0] == expected
    assert out["ddc_v1"][0] == expected
    assert out["dac"][0] == 1.0


def test_ddc_v2_ignores_intersections_v1_does_not():
    polys = road_polygons() + [(rect(X0, 0.0, X1, 3.5), "INTERSECTION", "J")]
    out = _score(const_states(0.0, 1.75, 10.0), scene(polys=polys))
    assert out["ddc"][0] == 1.0
    assert out["ddc_v1"][0] == 0.0


def test_ddc_on_route_lanes_is_compliant():
    out = _score(const_states(0.0, -1.75, 10.0), scene())
    assert out["ddc"][0] == 1.0


# ---------------------------------------------------------------------------------------- TLC
def _junction_polygons():
    """Road split at a junction x in [60, 70]: connectors J_E0 (on route) and J_W0 (off route)."""
    return [
        (rect(X0, -7.0, 60.5, 0.0), "ROADBLOCK", "E"),
        (rect(69.5, -7.0, X1, 0.0), "ROADBLOCK", "E2"),
        (rect(X0, 0.0, X1, 3.5), "ROADBLOCK", "W"),
        (rect(X0, -7.0, 60.0, -3.5), "LANE", "E_0"),
        (rect(70.0, -7.0, X1, -3.5), "LANE", "E2_0"),
        (rect(X0, 0.0, X1, 3.5), "LANE", "W_0"),
        (rect(60.0, -7.0, 70.0, 3.5), "INTERSECTION", "J"),
        (rect(60.0, -7.0, 70.0, -3.5), "LANE_CONNECTOR", "J_E0"),
        (rect(60.0, 0.0, 70.0, 3.5), "LANE_CONNECTOR", "J_W0"),
    ]


def _tlc(states, red_ids):
    smap = build_map(_junction_polygons(), route=("E_0", "J_E0", "E2_0"))
    red = smap.red_light_mask([red_ids] * 41)
    sc = ScoringScene(smap, build_agents([], smap.n_polygons, red))
    return _score(states, sc)["tlc"]


def test_entering_a_red_connector_fails_tlc():
    # Front bumper 44.049 + 10 t reaches the red connector (x >= 60) at t = 1.6 s.
    assert _tlc(const_states(40.0, -5.25, 10.0), ["J_E0"])[0] == 0.0


def test_tlc_passes_when_stopped_before_the_line_or_light_is_off_route():
    assert _tlc(const_states(40.0, -5.25, 0.0), ["J_E0"])[0] == 1.0
    assert _tlc(const_states(40.0, -5.25, 10.0), [])[0] == 1.0
    # NAVSIM only turns on-route connectors into red-light polygons: J_W0 is ignored.
    assert _tlc(const_states(40.0, 1.75, 10.0), ["J_W0"])[0] == 1.0


def test_tlc_has_no_exemption_at_t0():
    # Already standing inside the red connector.
    assert _tlc(const_states(63.0, -5.25, 0.0), ["J_E0"])[0] == 0.0


def test_tlc_thin_red_connector_crossing_the_box():
    # A red connector strip narrower than the ego and wider than the road crosses the stopped ego
    # box: no vertex of either lies inside the other, only edges cross (§5.2 "intersects").
    polys = _junction_polygons() + [(rect(57.0, -9.0, 57.3, -1.0), "LANE_CONNECTOR", "X")]
    smap = build_map(polys, route=("E_0", "X"))
    red = smap.red_light_mask([["X"]] * 41)
    sc = ScoringScene(smap, build_agents([], smap.n_polygons, red))
    assert _score(const_states(55.0, -5.25, 0.0), sc)["tlc"][0] == 0.0  # box x in [53.9, 59.0]
    assert _score(const_states(50.0, -5.25, 0.0), sc)["tlc"][0] == 1.0  # box x in [48.9, 54.0]


# ----------------------------------------------------------------------------------------- LK
def test_lane_change_fails_lk_staying_passes():
    # Change from E_0 (centerline, y = -5.25) to E_1 (y = -1.75) between 0.5 s and 1.5 s, then
    # stay: more than 0.5 m off the centerline from t = 0.7 s on, 34 consecutive samples >= 20.
    lc = const_states(0.0, -5.25, 10.0)
    lc[:, S.Y] = -5.25 + 3.5 * np.clip(TIME - 0.5, 0.0, 1.0)
    out = _score(np.stack([lc, const_states(0.0, -5.25, 10.0)]), scene())
    np.testing.assert_array_equal(out["lk"], [0.0, 1.0])
    np.testing.assert_array_equal(out["ddc"], [1.0, 1.0])  # E_1 is on route


@pytest.mark.parametrize("n_off, expected", [(19, 1.0), (20, 0.0)])
def test_lk_needs_20_consecutive_samples(n_off, expected):
    st = const_states(0.0, -5.25, 10.0)
    st[5 : 5 + n_off, S.Y] += 0.6
    assert _score(st, scene())["lk"][0] == expected


def test_lk_skips_intersection_samples_without_resetting():
    # 12 samples off, 6 samples back on the centerline, 12 samples off: two runs of 12 -> LK 1.
    # If the 6 middle samples lie in an intersection they are skipped (no reset): 24 in a row -> 0.
    st = const_states(0.0, -5.25, 10.0)
    st[5:17, S.Y] += 0.6
    st[23:35, S.Y] += 0.6
    assert _score(st, scene())["lk"][0] == 1.0
    x_center = st[:, S.X] + 1.461
    polys = road_polygons() + [(rect(x_center[17] - 0.5, -7.0, x_center[22] + 0.5, 3.5), "INTERSECTION", "J")]
    assert _score(st, scene(polys=polys))["lk"][0] == 0.0
