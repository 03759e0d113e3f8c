"""Closed-loop post-processing of the MomADv2 modes: re-timing, route snapping, rule-based selection."""

import numpy as np
import pytest

from cosim.map.polyline import Polyline
from planner.postprocess import (RetimeConfig, SnapConfig, brake_along, extend_along, forward_start, retime, snap_to_center,
                                 snap_to_lanes)


def _straight(speed, T=12, dt=0.5, y=0.0):
    t = dt * np.arange(1, T + 1)
    return np.column_stack([speed * t, np.full(T, y)])


def _speeds(p, v0, dt=0.5):
    pts = np.vstack([[0.0, 0.0], p])
    return np.linalg.norm(np.diff(pts, axis=0), axis=1) / dt


def test_retime_starts_at_the_ego_speed_with_bounded_accel_and_jerk():
    cfg = RetimeConfig()
    modes = np.stack([_straight(30.0), _straight(5.0), _straight(12.0)])
    out = retime(modes, 12.0, 0.0, cfg)
    for p in out:
        v = _speeds(p, 12.0)
        a = np.diff(np.r_[12.0, v]) / 0.5
        assert abs(v[0] - 12.0) <= cfg.accel_max_mps2 * 0.5 + 1e-6
        assert a.max() <= cfg.accel_max_mps2 + 1e-6 and a.min() >= -cfg.decel_max_mps2 - 1e-6
        assert np.abs(np.diff(a)).max() <= cfg.jerk_max_mps3 * 0.5 * 2 + 1e-6  # segment-average jerk
    np.testing.assert_allclose(out[2], modes[2], atol=1e-6)  # a mode at the ego's speed is unchanged
    v_fast, v_slow = _speeds(out[0], 12.0), _speeds(out[1], 12.0)
    assert v_fast[-1] > 20.0 and v_slow[-1] < 7.0  # each mode's intent (its speed) is still the target


def test_retime_keeps_the_path_and_never_passes_a_stop_point():
    ang = np.linspace(0.05, 1.2, 12)
    curve = np.column_stack([30 * np.sin(ang), 30 * (1 - np.cos(ang))])  # an arc, 36 m long
    out = retime(curve[None], 4.0, 0.0)[0]
    r = np.hypot(out[:, 0], out[:, 1] - 30.0)
    assert np.abs(r[out[:, 0] < curve[-1, 0]] - 30.0).max() < 0.3  # still on the arc (chord error only)
    stop = np.concatenate([_straight(8.0, T=4), np.repeat(_straight(8.0, T=4)[-1:], 8, 0)])  # stops at 16 m
    out = retime(stop[None], 15.0, 0.0)[0]
    assert out[:, 0].max() <= 16.0 + 1e-6 and np.all(np.diff(out[:, 0]) >= -1e-9)


def test_extend_along_continues_parallel_to_the_route():
    ang = np.linspace(0, np.pi / 2, 200)
    center = Polyline.from_points(np.column_stack([50 * np.sin(ang), 50 * (1 - np.cos(ang))]))  # left turn
    short = _straight(2.0, T=12, y=1.0)[None]  # 12 m straight, 1 m left of the centre line
    ext = extend_along(short, center, length_m=40.0)
    assert ext.shape[1] > 12
    s, lat = center.project(ext[0, 12:])
    np.testing.assert_allclose(lat, lat[0], atol=0.05)  # lateral offset kept
    assert np.all(np.diff(s) > 0)
    fast = retime(short, 10.0, 0.0, RetimeConfig(), center=center)[0]  # faster than the path is long
    _, lat = center.project(fast)
    assert np.abs(lat).max() < 1.5  # follows the curve instead of the tangent


def test_retime_goes_or_stands_but_never_creeps():
    creep = _straight(0.2)[None]  # the mode inches forward: 0.8 m in 4 s
    out = retime(creep, 0.15, 0.0, RetimeConfig(creep_m=1.0))[0]
    np.testing.assert_allclose(out, 0.0, atol=1e-12)  # held where it is
    start = _straight(5.0)[None]  # a real start from standstill
    out = retime(start, 0.0, 0.0, RetimeConfig(creep_m=1.0))[0]
    assert out[7, 0] > 5.0 and np.all(np.diff(out[:, 0]) > 0)


def test_a_mode_that_reverses_first_is_retimed_from_its_first_waypoint_ahead():
    back = np.column_stack([[-0.5, -1.0, -0.6, 0.2, 1.7, 3.6, 5.7, 8.0, 10.3, 12.6, 14.9, 17.2], np.zeros(12)])
    fwd = _straight(5.0)
    out = retime(np.stack([back, fwd]), 0.0, 0.0, RetimeConfig())
    assert np.all(np.diff(np.concatenate([[0.0], out[0, :, 0]])) >= 0.0)  # never backwards
    assert out[0, 3, 0] > 0.5  # under way at 2 s (driven literally: back, then forward)
    np.testing.assert_array_equal(forward_start(fwd[None]), fwd[None])  # a plain mode is untouched
    np.testing.assert_allclose(forward_start(back[None])[0, :9, 0], back[3:, 0])
    np.testing.assert_allclose(forward_start(back[None])[0, 9:, 0], 17.2 + 2.3 * np.arange(1, 4))


def test_snap_pulls_onto_the_line_with_a_ramp_and_ignores_far_points():
    cfg = SnapConfig(ramp_s=1.5, max_dist_m=2.5)
    line = np.column_stack([np.linspace(-10, 100, 50), np.zeros(50)])[None]
    p = _straight(10.0, y=1.0)[None]
    out = snap_to_lanes(p, line, cfg)[0]
    np.testing.assert_allclose(out[:, 0], p[0, :, 0], atol=1e-9)
    np.testing.assert_allclose(out[:2, 1], [1 - 1 / 3, 1 - 2 / 3], atol=1e-9)  # 0.5 s, 1.0 s of the ramp
    assert np.abs(out[2:, 1]).max() < 1e-9
    far = _straight(10.0, y=3.0)[None]
    np.testing.assert_allclose(snap_to_lanes(far, line, cfg), far)
    np.testing.assert_allclose(snap_to_lanes(p, None, cfg), p)


def test_snap_to_center_starts_from_the_egos_offset_not_the_networks():
    cfg = SnapConfig(ramp_s=1.5, max_dist_m=2.5)
    # the ego 0.6 m left of the centre line (y = -0.6 in its own frame); the plan drifts right by 0.3 m/s
    center = Polyline.from_points(np.column_stack([np.linspace(-10, 150, 81), np.full(81, -0.6)]))
    p = _straight(10.0)
    p[:, 1] -= 0.3 * 0.5 * np.arange(1, 13)
    out = snap_to_center(p[None], center, cfg)[0]
    np.testing.assert_allclose(out[:, 0], p[:, 0], atol=1e-9)  # arc length along the line kept
    # lateral: the ego's offset (+0.6 from the line) fading over 1.5 s, whatever the plan's drift
    np.testing.assert_allclose(out[:3, 1] + 0.6, [0.6 * 2 / 3, 0.6 / 3, 0.0], atol=1e-9)
    np.testing.assert_allclose(out[3:, 1], -0.6, atol=1e-9)
    far = _straight(10.0, y=3.5)[None]  # an intended manoeuvre: left alone
    np.testing.assert_allclose(snap_to_center(far, center, cfg), far)


def _replanned_offsets(ramp_s: float, l0_m: float, yaw0_rad: float, v_mps: float = 5.0, frames: int = 20) -> np.ndarray:
    """Lateral offsets (m, left +) of an ego re-planned every 0.5 s on a straight line, as in closed loop: each
    frame a straight plan at v is snapped to the line from where the tracker (LQR + bicycle) put the ego."""
    from cosim.control import plan_to_reference, simulate
    from cosim.control.state import make_state

    st, lat = make_state(0.0, l0_m, yaw0_rad, v_mps), []
    for _ in range(frames):
        x, y, h = st[:3]
        c, s = np.cos(h), np.sin(h)
        d = np.column_stack([np.linspace(-20.0, 400.0, 211) - x, np.full(211, -y)])  # the line, ego frame
        center = Polyline.from_points(np.column_stack([d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c]))
        plan = snap_to_center(_straight(v_mps)[None], center, SnapConfig(ramp_s=ramp_s))[0]
        w = np.column_stack([x + plan[:, 0] * c - plan[:, 1] * s, y + plan[:, 0] * s + plan[:, 1] * c])
        step = np.diff(np.vstack([[x, y], w]), axis=0)
        states = simulate(plan_to_reference(st, np.column_stack([w, np.arctan2(step[:, 1], step[:, 0])]))[None], st)[0]
        lat += list(states[1:6, 1])
        st = states[5]
    return np.array(lat)


@pytest.mark.parametrize("l0_m,yaw0_rad", [(0.9, 0.0), (0.9, 0.1), (-0.5, -0.05)])
def test_the_planners_snap_ramp_brings_the_ego_back_to_the_line_without_overshooting(l0_m, yaw0_rad):
    """Out of a sharp turn the ego is ~1 m off its lane's centre line, still heading away from it. Re-planned every
    0.5 s, the 1.5 s ramp returned it so steeply that the tracker swung 0.4-0.6 m past the line, and kept
    oscillating (measured closed loop: the unseen spider net, +0.94 m -> -0.58 m, the right corners off a 3.2 m
    lane); the planner's ramp returns it with at most 0.2 m past the line and within 0.15 m of it after 6 s."""
    from planner.agent import SNAP_RAMP_S

    lat = _replanned_offsets(SNAP_RAMP_S, l0_m, yaw0_rad)
    past = -lat.min() if l0_m > 0 else lat.max()
    assert past <= 0.2 and abs(lat[59]) <= 0.15
    old = _replanned_offsets(1.5, l0_m, yaw0_rad)  # the ramp before: what the test is about
    assert (-old.min() if l0_m > 0 else old.max()) > 0.3


def test_the_ramp_option_reaches_the_planner(nets):
    from cosim.errors import InputError
    from planner.agent import SNAP_RAMP_S, STOP_DECELS_MPS2, MomADv2Planner, parse_opts

    assert MomADv2Planner.from_spec("").snap_cfg.ramp_s == SNAP_RAMP_S
    assert MomADv2Planner.from_spec("ramp=1.5").snap_cfg.ramp_s == 1.5
    # and the plans: the ego 0.8 m left of its lane's centre, every mode is snapped from there; with the longer
    # ramp each keeps as much of the offset at 1 s or more (the stop candidates too: they are snapped the same way)
    m, route, obs = _cross_obs(nets, 60.0, 8.0, "G", left_m=0.8)
    lat = {}
    for r in (1.5, 3.0):
        p = MomADv2Planner.from_spec(f"ramp={r}")
        p.reset(m, route, 0)
        c = np.asarray(p.plan(obs).candidates)
        lat[r] = route.centerline.project(c[:, 1, :2])[1]  # every candidate's lateral offset at 1 s
    d = lat[3.0] - lat[1.5]
    assert len(d) == 6 + len(STOP_DECELS_MPS2) and (d >= 0.0).all()
    assert np.median(d[:6]) > 0.1 and (d[6:] > 0.05).all()  # the network's 6 modes, then the stops
    for bad in ("ramp=fast", "ramp=0", "ramp=9"):
        with pytest.raises(InputError, match="ramp"):
            parse_opts(bad)


def test_snap_to_center_takes_far_waypoints_off_the_road_as_errors_not_manoeuvres():
    """Far from the centre line on another lane: a manoeuvre, kept. Far and outside the drivable area (the
    network running straight off a curved single-lane ramp): its error, put on the line."""
    cfg = SnapConfig(ramp_s=1.5, max_dist_m=2.5)
    center = Polyline.from_points(np.column_stack([np.linspace(-10, 150, 81), np.zeros(81)]))
    p = _straight(10.0)
    p[6:, 1] -= 3.0 + 1.0 * np.arange(6)  # 3-8 m right of the line from 3.5 s on
    asked = []

    def on_a_lane(pts):
        asked.append(len(pts))
        return np.zeros(len(pts), bool)

    np.testing.assert_allclose(snap_to_center(p[None], center, cfg, off_road=on_a_lane)[0, 6:], p[6:])
    assert asked == [6]  # only the far waypoints are looked up
    out = snap_to_center(p[None], center, cfg, off_road=lambda pts: np.ones(len(pts), bool))[0]
    np.testing.assert_allclose(out[:, 1], 0.0, atol=1e-9)
    assert (np.diff(out[:, 0]) >= 0).all()


def test_snap_to_center_never_moves_a_standing_plan_sideways_or_back():
    cfg = SnapConfig(ramp_s=1.5, max_dist_m=2.5, max_slope=0.25)
    center = Polyline.from_points(np.column_stack([np.linspace(-10, 150, 81), np.full(81, -0.6)]))
    standing = np.zeros((1, 12, 2))
    standing[0, :, 0] = -0.05 * np.arange(1, 13)  # the network's standing mode creeps back a little
    out = snap_to_center(standing, center, cfg)[0]
    np.testing.assert_allclose(out, 0.0, atol=1e-9)  # the ego's own place: no sideways step, no reversing
    slow = _straight(0.4)[None]  # 2.4 m in 6 s
    out = snap_to_center(slow, center, cfg)[0]
    lat = out[:, 1] + 0.6  # offset from the line
    ds = np.diff(np.concatenate([[0.0], out[:, 0]]))
    assert np.all(np.diff(np.concatenate([[0.6], lat])) >= -0.25 * ds - 1e-9)  # <= 0.25 m sideways per m
    assert np.all(ds >= 0.0)


def test_snap_to_center_ignores_the_far_side_of_a_u_turn():
    # a U-shaped centre line: the return leg passes 4 m beside the start, out of the plans' reach
    th = np.linspace(-np.pi / 2, np.pi / 2, 60)
    arc = np.column_stack([40 + 2 * np.cos(th), 2 + 2 * np.sin(th)])
    pts = np.vstack([np.column_stack([np.linspace(-5, 40, 20), np.zeros(20)]), arc[1:],
                     np.column_stack([np.linspace(40, -5, 20), np.full(20, 4.0)])[1:]])
    center = Polyline.from_points(pts)
    p = _straight(4.0, T=8)  # 16 m straight ahead: never reaches the curve
    p[:, 1] += 2.2  # 2.2 m left of the line, 1.8 m from the return leg
    out = snap_to_center(p[None], center, cfg=SnapConfig())[0]
    assert np.abs(out[:, 1]).max() < 1e-9  # onto the near leg (the ego's offset is 0), not the return leg


def test_brake_along_stops_within_the_decel_bound():
    out = brake_along(_straight(10.0), 10.0, 4.0)
    v = _speeds(out, 10.0)
    assert np.all(np.diff(out[:, 0]) >= -1e-9) and v[-1] == pytest.approx(0.0, abs=1e-9)
    assert out[-1, 0] == pytest.approx(10.0 ** 2 / (2 * 4.0))


def test_rules_prefer_the_candidate_that_brakes_for_a_stopped_car(nets):
    """RuleSelector on a real map: keeping speed into a stopped car or leaving the road loses to braking."""
    from cosim.map import load_map
    from cosim.map.route import build_route
    from cosim.observation import ObservationBuilder
    from cosim.types import AgentStates
    from cosim.control.state import make_state
    from planner.select import RuleSelector

    m = load_map(nets["straight"])
    route = build_route(m, ["ab"])
    y = float(route.centerline.points[0, 1])
    ego = make_state(100.0, y, 0.0, 10.0)
    car = AgentStates(np.array([7]), np.array([[130.0, y]]), np.zeros(1), np.zeros(1), np.zeros(1),
                      np.full(1, 4.5), np.full(1, 1.8), np.zeros(1, np.int8))
    obs = ObservationBuilder(m, route).build(3, 2, 1.5, ego, ego[None], car, (), 100.0)
    t = 0.5 * np.arange(1, 13)
    keep = np.column_stack([100 + 10 * t, np.full(12, y), np.zeros(12)])
    tc = np.minimum(t, 10 / 3.0)
    brake = np.column_stack([100 + 10 * tc - 1.5 * tc ** 2, np.full(12, y), np.zeros(12)])
    off = keep.copy()
    off[:, 1] += np.minimum(t, 2.0) * 6.0  # swerves 12 m off the single lane
    rank, rule = RuleSelector(m, route).rank(obs, np.stack([keep, brake, off]), np.array([0.6, 0.2, 0.2]))
    assert int(np.argmax(rank)) == 1 and rule[1] > 0
    assert rule[0] == 0.0 and rule[2] == 0.0  # collision, off-road
    # the map's drivable area: on the lane (and its edge zone inside it) no, 12 m off it and past its end yes
    sel = RuleSelector(m, route)
    pts = np.array([[[150.0, y], [150.0, y + 1.2], [150.0, y + 12.0], [1200.0, y]]])
    np.testing.assert_array_equal(sel.off_road(pts), [[False, False, True, True]])


def test_waypoint_headings_are_the_path_tangent_not_the_lagging_chord():
    """On an arc the heading at a waypoint is the tangent there; the incoming chord lags by half a segment's
    turn (0.05 rad at 20 m/s on a 100 m radius), which the tracker follows to the outside of the curve."""
    from planner.agent import headings

    R, v = 100.0, 20.0
    th = v * 0.5 * np.arange(1, 13) / R
    for sign in (1.0, -1.0):  # left and right curves
        xy = np.stack([R * np.sin(th), sign * R * (1 - np.cos(th))], -1)
        np.testing.assert_allclose(headings(xy)[:-1], sign * th[:-1], atol=1e-9)
    # a plan that stops keeps its last moving heading; a standing plan keeps the ego's (0)
    stop = np.array([[1.0, 0.5], [2.0, 1.0], [2.05, 1.02], [2.05, 1.02]])
    h = headings(stop)
    assert h[2] == pytest.approx(h[1]) and h[3] == pytest.approx(h[1])
    np.testing.assert_array_equal(headings(np.zeros((5, 2))), 0.0)


def _cross_obs(nets, gap_m, v, light, left_m=0.0, s0_m=None):
    """(map, route, observation) of the ego on the crossing's west arm at v, its front bumper gap_m before the stop
    line (or at route progress s0_m) and left_m to the left of the route line (negative: right), every light
    `light` ("G", "y", "r"), no agents."""
    from cosim.control.state import make_state
    from cosim.map import load_map
    from cosim.map.route import build_route
    from cosim.observation import ObservationBuilder
    from cosim.types import AgentStates
    from cosim.vehicle import PACIFICA

    m = load_map(nets["cross"])
    route = build_route(m, ["w_in", "c_e"])
    s0 = float(route.junction_s_m[0, 0]) - PACIFICA.front_length_m - gap_m  # the stop line: where the connector starts
    s0 = s0 if s0_m is None else s0_m
    x, y, h = route.centerline.interpolate(np.array([s0]))[0]
    x, y = x - left_m * np.sin(h), y + left_m * np.cos(h)
    ego = make_state(x, y, h, v)
    n_links = int(m.lane_link[m.lane_tls >= 0].max()) + 1
    none = AgentStates(np.zeros(0, np.int64), np.zeros((0, 2)), np.zeros(0), np.zeros(0), np.zeros(0), np.zeros(0),
                       np.zeros(0), np.zeros(0, np.int8))
    return m, route, ObservationBuilder(m, route).build(3, 2, 1.5, ego, ego[None], none, (light * n_links,), s0)


def _go_or_stand(obs, v, decel_mps2=2.0):
    """(2, 12, 3) world plans at 0.5 s from the ego's pose, straight along its heading: go on at v, brake to stand."""
    x, y, h = obs.ego_state[:3]
    t = 0.5 * np.arange(1, 13)
    tc = np.minimum(t, v / decel_mps2)
    return np.stack([np.stack([x + np.cos(h) * d, y + np.sin(h) * d, np.full(12, h)], 1)
                     for d in (v * t, v * tc - 0.5 * decel_mps2 * tc ** 2)])


def _yellow_scene(nets, gap_m, v=10.0):
    """The ego on the crossing's west arm, gap_m before its stop line at v, every light yellow; candidates:
    keep v, and brake to stand 2 m before the line (ego frame poses at 0.5 s)."""
    m, route, obs = _cross_obs(nets, gap_m, v, "y")
    s0 = obs.route_progress_m
    t = 0.5 * np.arange(1, 13)
    a = v * v / (2.0 * max(gap_m - 2.0, 0.5))
    tc = np.minimum(t, v / a)
    s_keep, s_stop = s0 + v * t, s0 + v * tc - 0.5 * a * tc ** 2
    keep, stop = route.centerline.interpolate(s_keep), route.centerline.interpolate(s_stop)
    return m, route, obs, np.stack([keep, stop])


@pytest.mark.parametrize("gap_m", [40.0, 8.0])
def test_rules_stop_for_a_yellow_light_only_where_the_ego_can_stop_comfortably(nets, gap_m):
    """Yellow counts as red for the rules when the ego can stop before the line at 3 m/s^2 (as for the IDM /
    PDM-Closed proposals): 40 m before it at 10 m/s the braking candidate wins; 8 m before it (17 m needed) the
    light does not hold the ego back. Without the rule (yellow ignored) keeping speed wins at 40 m too."""
    from planner.select import RuleSelector, SelectConfig

    m, route, obs, cands = _yellow_scene(nets, gap_m)
    prob = np.array([0.5, 0.5])
    scores = {}
    for name, cfg in (("rule", SelectConfig()), ("ignored", SelectConfig(yellow_stop_decel_mps2=None))):
        sel = RuleSelector(m, route, cfg=cfg)
        rank, _ = sel.rank(obs, cands, prob)
        scores[name] = (int(np.argmax(rank)), sel.last_scores["tlc"].copy())
    if gap_m > 20:
        assert scores["rule"][0] == 1 and scores["rule"][1][0] == 0.0  # keeping speed runs the (stoppable) yellow
        assert scores["ignored"][0] == 0 and scores["ignored"][1][0] == 1.0
    else:
        assert scores["rule"][1][0] == 1.0 and scores["rule"][0] == scores["ignored"][0]


def test_the_yellow_option_reaches_the_rules(nets):
    from planner.agent import MomADv2Planner

    m, route, _, _ = _yellow_scene(nets, 40.0)
    for spec, want in (("", 3.0), ("yellow=off", None), ("yellow=on", 3.0)):
        p = MomADv2Planner.from_spec(spec)
        p.reset(m, route, 0)
        assert p.selector.cfg.yellow_stop_decel_mps2 == want


def _red_scene(nets, gap_m=27.0, v=8.0):
    """The ego on the crossing's west arm at v, its front bumper gap_m before the stop line, every light red;
    candidates (0.5 s poses): brake gently at 1 m/s^2 (its front 3 m before the line at 4 s, 3 m past it at
    6 s), brake to stand 2 m before the line, and hold 5 m/s (past the line at 5.4 s, still at 5 m/s)."""
    m, route, obs = _cross_obs(nets, gap_m, v, "r")
    s0 = obs.route_progress_m
    t = 0.5 * np.arange(1, 13)
    out = []
    for a in (1.0, v * v / (2.0 * (gap_m - 2.0))):
        tc = np.minimum(t, v / a)
        out.append(route.centerline.interpolate(s0 + v * tc - 0.5 * a * tc ** 2))
    out.append(route.centerline.interpolate(s0 + 5.0 * t))
    return m, route, obs, np.stack(out)


def test_rules_see_a_red_light_the_plan_reaches_after_the_scoring_horizon(nets):
    """A gently braking plan that passes NAVSIM's 4 s TLC but stops past the stop line fails TLC in the rules;
    the plan that stops before the line wins. With the 4 s horizon only (redplan=off), the gentle plan's
    extra progress wins and the ego creeps into the junction on red. A plan still at 5 m/s when it reaches
    the line after 4 s is not held back (it is re-planned long before it gets there)."""
    from planner.select import RuleSelector, SelectConfig

    m, route, obs, cands = _red_scene(nets)
    prob = np.full(3, 1.0 / 3.0)
    got = {}
    for whole in (True, False):
        sel = RuleSelector(m, route, cfg=SelectConfig(red_whole_plan=whole))
        rank, _ = sel.rank(obs, cands, prob)
        got[whole] = (int(np.argmax(rank)), sel.last_scores["tlc"].copy())
    assert got[True][0] != 0 and list(got[True][1]) == [0.0, 1.0, 1.0]
    assert got[False][0] == 0 and list(got[False][1]) == [1.0, 1.0, 1.0]


def test_the_red_tests_of_both_rules_are_one_query_with_each_poses_own_answer(nets):
    """rank() asks _on_red once for the red-after-horizon waypoints and the stop candidates' margin poses together:
    every pose's answer must be the one it gets alone, whatever poses share its query (near or far, on or off
    red), and a stop candidate's TLC with both rules on is what the two rules give one after the other."""
    from planner.select import RuleSelector

    m, route, obs, cands = _red_scene(nets)
    sel = RuleSelector(m, route)
    poses = np.concatenate([cands.reshape(-1, 3), cands[:, -1] + np.array([400.0, 0.0, 0.0])])
    alone = np.array([sel._on_red(obs, p[None])[0] for p in poses])
    assert alone.any() and not alone.all()
    np.testing.assert_array_equal(sel._on_red(obs, poses), alone)
    np.testing.assert_array_equal(sel._on_red(obs, poses[::-1]), alone[::-1])
    # both rules at once: the gentle plan (0) fails after the horizon; the standing plan (1) as a stop candidate
    # keeps TLC (it stands 2 m short of the line, beyond the 1.5 m margin), the fast one (2) is not held back
    rank, rule = sel.rank(obs, cands, np.full(3, 1.0 / 3.0), None, np.array([False, True, False]))
    assert list(sel.last_scores["tlc"]) == [0.0, 1.0, 1.0]
    end = cands[1, -1].copy()
    end[:2] += sel.cfg.stop_margin_m * np.array([np.cos(end[2]), np.sin(end[2])])
    assert not sel._on_red(obs, end[None])[0]


def test_the_redplan_option_reaches_the_rules(nets):
    from planner.agent import MomADv2Planner

    m, route, _, _ = _red_scene(nets)
    for spec, want in (("", True), ("redplan=off", False), ("redplan=on", True)):
        p = MomADv2Planner.from_spec(spec)
        p.reset(m, route, 0)
        assert p.selector.cfg.red_whole_plan is want


def test_soften_kinks_rounds_a_kinked_connector_and_leaves_smooth_lines_bit_for_bit():
    from planner.postprocess import soften_kinks

    straight = np.column_stack([2.0 * np.arange(40), np.full(40, 3.0)])
    th = 2.0 * np.arange(40) / 50.0  # a 50 m radius at 2 m spacing: 0.04 rad per vertex
    arc = np.column_stack([50.0 * np.sin(th), 50.0 * (1.0 - np.cos(th))])
    for line in (straight, arc):
        np.testing.assert_array_equal(soften_kinks(line), line)
    # 20 m straight, then 50 degrees to the right at one vertex (a netgenerate connector)
    a = -np.radians(50.0)
    kink = np.vstack([np.column_stack([2.0 * np.arange(11), np.zeros(11)]),
                      np.array([20.0, 0.0]) + 2.0 * np.arange(1, 11)[:, None] * np.array([[np.cos(a), np.sin(a)]])])
    out = soften_kinks(kink)

    def max_turn(p):
        d = np.diff(p, axis=0)
        h = np.arctan2(d[:, 1], d[:, 0])
        return np.abs((np.diff(h) + np.pi) % (2 * np.pi) - np.pi).max()

    assert max_turn(kink) == pytest.approx(-a)
    assert max_turn(out) < 0.45 * -a  # the heading step spread over the neighbouring vertices
    assert np.abs(out - kink).max() < 0.8  # the corner is cut by less than a metre
    np.testing.assert_array_equal(out[[0, -1]], kink[[0, -1]])
    np.testing.assert_array_equal(out[:7], kink[:7])  # away from the kink nothing moves


def test_the_kinks_option_reaches_the_planner():
    from cosim.errors import InputError
    from planner.agent import MomADv2Planner, parse_opts

    assert MomADv2Planner.from_spec("").soft_kinks is True
    assert MomADv2Planner.from_spec("kinks=raw").soft_kinks is False
    with pytest.raises(InputError, match="kinks"):
        parse_opts("kinks=round")


def test_rules_brake_for_a_cone_instead_of_touching_it(nets):
    """A cone 12 m ahead at 10 m/s: every candidate hits it (NAVSIM's NC 0.5). Halved only (cones=touch), a plan
    is still chosen and the ego ploughs on; failing NC (the default), every mode fails and the planner brakes."""
    from cosim.map import load_map
    from cosim.map.route import build_route
    from cosim.observation import ObservationBuilder
    from cosim.types import AgentStates, AgentType
    from cosim.control.state import make_state
    from planner.agent import MomADv2Planner
    from planner.select import RuleSelector, SelectConfig

    m = load_map(nets["straight"])
    route = build_route(m, ["ab"])
    y = float(route.centerline.points[0, 1])
    ego = make_state(100.0, y, 0.0, 10.0)
    cone = AgentStates(np.array([900001]), np.array([[112.0 + 1.461 + 2.6, y]]), np.zeros(1), np.zeros(1), np.zeros(1),
                       np.full(1, 0.4), np.full(1, 0.4), np.array([int(AgentType.STATIC)], np.int8))
    obs = ObservationBuilder(m, route).build(3, 2, 1.5, ego, ego[None], cone, (), 100.0)
    t = 0.5 * np.arange(1, 13)
    keep = np.column_stack([100 + 10 * t, np.full(12, y), np.zeros(12)])
    tc = np.minimum(t, 10 / 3.0)
    brake = np.column_stack([100 + 10 * tc - 1.5 * tc ** 2, np.full(12, y), np.zeros(12)])
    cands, prob = np.stack([keep, brake]), np.array([0.5, 0.5])
    touch = RuleSelector(m, route, cfg=SelectConfig(static_fatal=False))
    rank, _ = touch.rank(obs, cands, prob)
    assert list(touch.last_scores["nc"]) == [0.5, 0.5] and (rank > 0).any()
    avoid = RuleSelector(m, route, cfg=SelectConfig())
    rank, _ = avoid.rank(obs, cands, prob)
    assert list(avoid.last_scores["nc"]) == [0.0, 0.0] and (rank <= 0).all()  # -> the planner's brake fallback
    assert MomADv2Planner.from_spec("").select_cfg.static_fatal is True
    assert MomADv2Planner.from_spec("cones=touch").select_cfg.static_fatal is False


def test_rules_brake_hard_enough_behind_a_lead_that_keeps_braking(nets):
    """13.9 m/s, a lead 30 m ahead at 10 m/s braking at 7 m/s^2 (the hard suite's hard-braking lead). Forecast at
    constant velocity it is 40 m farther on in 4 s, so braking at 2 m/s^2 looks safe and wins on progress; it
    stands in 1.4 s, 7 m on, and only the 6 m/s^2 stop avoids it. With forecast=brake (the planner's default) the
    rules see that (measured: 4 of the hard suite's 8 at-fault runs, every hard-braking lead but grid_hard's)."""
    from cosim.map import load_map
    from cosim.map.route import build_route
    from cosim.observation import ObservationBuilder
    from cosim.types import AgentStates, AgentType
    from cosim.control.state import make_state
    from planner.agent import MomADv2Planner
    from planner.select import RuleSelector, SelectConfig

    m = load_map(nets["straight"])
    route = build_route(m, ["ab"])
    y = float(route.centerline.points[0, 1])
    ego = make_state(100.0, y, 0.0, 13.9)
    lead = AgentStates(np.array([7]), np.array([[130.0, y]]), np.zeros(1), np.array([10.0]), np.array([-7.0]),
                       np.full(1, 5.0), np.full(1, 2.0), np.array([int(AgentType.CAR)], np.int8))
    obs = ObservationBuilder(m, route).build(3, 2, 1.5, ego, ego[None], lead, (), 100.0)
    t = 0.5 * np.arange(1, 13)
    plans = []
    for a in (2.0, 6.0):
        tc = np.minimum(t, 13.9 / a)
        plans.append(np.column_stack([100 + 13.9 * tc - 0.5 * a * tc ** 2, np.full(12, y), np.zeros(12)]))
    cands, prob = np.stack(plans), np.array([0.5, 0.5])
    cv = RuleSelector(m, route, cfg=SelectConfig())
    rank, _ = cv.rank(obs, cands, prob)
    assert list(cv.last_scores["nc"]) == [1.0, 1.0] and int(np.argmax(rank)) == 0
    brake = RuleSelector(m, route, cfg=SelectConfig(braking_mps2=0.5))
    rank, _ = brake.rank(obs, cands, prob)
    assert brake.last_scores["nc"][0] == 0.0 and brake.last_scores["nc"][1] == 1.0 and int(np.argmax(rank)) == 1
    assert MomADv2Planner.from_spec("").select_cfg.braking_mps2 == 0.5
    assert MomADv2Planner.from_spec("forecast=cv").select_cfg.braking_mps2 is None


def test_detour_paths_shift_to_the_offset_smoothly_and_keep_it():
    from planner.postprocess import detour_paths

    center = Polyline.from_points(np.column_stack([np.linspace(-10, 200, 106), np.full(106, -0.4)]))  # ego 0.4 m left
    p = detour_paths(center, [3.2, -3.2], 8.0, 12)
    np.testing.assert_allclose(p[:, :, 0], np.tile(4.0 * np.arange(1, 13), (2, 1)), atol=1e-9)  # 8 m/s spacing
    lat = p[..., 1] + 0.4  # from the centre line
    # from the ego's own offset along a smoothstep over 2.5 s x 8 m/s = 20 m: at 4 m, 3 (0.2)^2 - 2 (0.2)^3 = 0.104
    np.testing.assert_allclose(lat[:, 0], [0.4 + 2.8 * 0.104, 0.4 - 3.6 * 0.104], atol=1e-9)
    np.testing.assert_allclose(lat[:, 5:], np.array([[3.2], [-3.2]]) * np.ones((2, 7)), atol=1e-9)  # 20 m on: there
    assert (np.diff(lat[0]) >= -1e-12).all() and (np.diff(lat[1]) <= 1e-12).all()  # monotone, no overshoot
    slow = detour_paths(center, [3.2], 1.0, 12)  # a standing ego still plans at 6 m/s (the re-timing starts it)
    np.testing.assert_allclose(slow[0, :, 0], 3.0 * np.arange(1, 13), atol=1e-9)


def _cones(xy):
    from cosim.types import AgentStates, AgentType

    xy = np.atleast_2d(np.asarray(xy, float))
    n = len(xy)
    return AgentStates(900000 + np.arange(n), xy, np.zeros(n), np.zeros(n), np.zeros(n), np.full(n, 0.5),
                       np.full(n, 0.5), np.full(n, int(AgentType.STATIC), np.int8))


def test_the_planner_detours_around_cones_in_its_lane_into_the_free_lane_beside_it(nets):
    """The ego at 8 m/s on a 2-lane arm, cones on its lane's centre 20-40 m ahead, the left lane free: with the
    detour candidates (default) the plan moves into the left lane and keeps going; without them (detour=off) every
    mode in the lane would hit a cone and the planner brakes to stand behind them (hard suite, lane closure)."""
    from cosim.observation import ObservationBuilder
    from planner.agent import MomADv2Planner

    m, route, obs0 = _cross_obs(nets, 120.0, 8.0, "G")
    s0 = obs0.route_progress_m
    cones = route.centerline.interpolate(s0 + np.arange(20.0, 41.0, 4.0))[:, :2]
    n_links = int(m.lane_link[m.lane_tls >= 0].max()) + 1
    obs = ObservationBuilder(m, route).build(3, 2, 1.5, obs0.ego_state, obs0.ego_state[None], _cones(cones),
                                             ("G" * n_links,), s0)
    got = {}
    for spec in ("", "detour=off"):
        p = MomADv2Planner.from_spec(spec)
        p.reset(m, route, 0)
        plan = p.plan(obs).poses
        _, lat = route.centerline.project(plan[:, :2])
        got[spec] = (lat, float(np.linalg.norm(plan[-1, :2] - obs.ego_state[:2])))
    lat, dist = got[""]
    assert lat[5] > 2.5 and dist > 30.0  # into the left lane (3.2 m) by 3 s, still driving
    lat, dist = got["detour=off"]
    assert np.abs(lat).max() < 1.0 and dist < 25.0  # stays in its lane and stops short of the first cone


def test_detours_are_offered_only_for_a_static_object_near_the_route_line_ahead(nets):
    from planner.agent import MomADv2Planner

    m, route, obs = _cross_obs(nets, 120.0, 8.0, "G")
    s0 = obs.route_progress_m
    p = MomADv2Planner.from_spec("")
    p.reset(m, route, 0)
    on_line = route.centerline.interpolate(np.array([s0 + 30.0]))[0, :2]
    side = on_line + np.array([0.0, 5.0])  # the arm runs along x: 5 m to the side
    behind = route.centerline.interpolate(np.array([s0 - 10.0]))[0, :2]
    from dataclasses import replace

    from planner.scene import detour_offsets

    ask = lambda xy: detour_offsets(route, replace(obs, agents=_cones(xy)), p.route_lane_width_m)
    np.testing.assert_allclose(ask(on_line)[0], [p.route_lane_width_m, -p.route_lane_width_m])
    assert abs(p.route_lane_width_m - 3.2) < 0.01  # SUMO's default lane width
    assert ask(side) is None and ask(behind) is None and detour_offsets(route, obs, 3.2) is None  # behind: the ego is in its lane
    assert MomADv2Planner.from_spec("detour=off").detour is False


def test_comfort_stops_ramp_the_braking_at_bounded_jerk_and_stop_where_the_kinematics_say():
    """From 10 m/s and no acceleration, braking ramps to d at 2 m/s^3 and holds: the distance to standstill is
    v t_r - j t_r^3 / 6 + (v - d^2 / 2j)^2 / 2d with t_r = d / j (26.09 m at 2.5 m/s^2); distances never shrink
    and the implied deceleration never exceeds d."""
    from planner.postprocess import comfort_stops

    v, j = 10.0, 2.0
    decels = (1.5, 2.5, 3.5)
    s = comfort_stops(v, 0.0, decels, 24)  # 12 s: every row at a standstill
    assert s.shape == (3, 24) and (np.diff(s, axis=1) >= -1e-12).all()
    for row, d in zip(s, decels):
        tr = d / j
        want = v * tr - j * tr ** 3 / 6.0 + (v - d * d / (2.0 * j)) ** 2 / (2.0 * d)
        assert abs(row[-1] - want) < 0.2
        seg = np.diff(np.concatenate([[0.0], row])) / 0.5
        assert (np.diff(np.concatenate([[v], seg])) / 0.5 >= -d - 1e-9).all()  # 0.5 s speed steps
    assert s[0, -1] > s[1, -1] > s[2, -1]  # gentler braking stops farther away
    # braking already under way (a = -2) continues from there instead of starting at zero
    assert comfort_stops(v, -2.0, (2.5,), 24)[0, -1] < s[1, -1] - 1.0


def test_the_planner_stops_for_a_yellow_light_comfortably_with_the_stop_candidates(nets):
    """13.9 m/s, 42 m before a yellow light it can stop for (32 m at 3 m/s^2), the shipped checkpoint: the
    network's modes either cross the line or stop short at ~8 m/s^2; with the comfortable stops among the
    candidates the plan brakes at most at NAVSIM's comfort bound (4.05 m/s^2) and stands before the line.
    stops=off leaves the candidates as the network's modes."""
    from planner.agent import MomADv2Planner, STOP_DECELS_MPS2

    v, gap = 13.9, 42.0
    m, route, obs, _ = _yellow_scene(nets, gap, v)
    got = {}
    for spec in ("", "stops=off"):
        p = MomADv2Planner.from_spec(spec)
        p.reset(m, route, 0)
        poses = p.plan(obs).poses
        speeds = np.hypot(*np.diff(np.vstack([obs.ego_state[:2], poses[:, :2]]), axis=0).T) / 0.5
        got[spec] = (np.diff(np.r_[v, speeds]) / 0.5, float(np.sum(speeds) * 0.5), len(p.plan(obs).candidates))
    acc, dist, n = got[""]
    assert acc.min() > -4.05 and dist < gap
    seen = []  # the stop candidates reach the rules flagged must_comply (the network's modes not)
    p = MomADv2Planner.from_spec("")
    p.reset(m, route, 0)
    rank = p.selector.rank
    p.selector.rank = lambda *a: (seen.append(a[4]), rank(*a))[1]
    p.plan(obs)
    k = got["stops=off"][2]
    assert list(seen[0]) == [False] * k + [True] * (n - k)
    # 40 m before the line the 3.5 m/s^2 stop would stand 0.7 m short of it, inside the 1.5 m the tracker may roll
    # on after a plan stands: refused (the hard stop again); without the margin it is chosen
    from dataclasses import replace

    m, route, obs, _ = _yellow_scene(nets, 40.0, v)
    for margin, comfortable in ((1.5, False), (0.0, True)):
        p = MomADv2Planner.from_spec("")
        p.select_cfg = replace(p.select_cfg, stop_margin_m=margin)
        p.reset(m, route, 0)
        poses = p.plan(obs).poses
        speeds = np.hypot(*np.diff(np.vstack([obs.ego_state[:2], poses[:, :2]]), axis=0).T) / 0.5
        assert bool((np.diff(np.r_[v, speeds]) / 0.5).min() > -4.05) is comfortable
    # 1.5 m/s^2 is still above 3 m/s in the junction at 6 s, 3.5 m/s^2 stands before the line, 2.5 m/s^2 would
    # crawl across the line at < 3 m/s and is not offered (never slow inside a junction)
    assert n - got["stops=off"][2] == len(STOP_DECELS_MPS2) - 1
    assert got["stops=off"][0].min() < -4.05  # the hard stop the network offered


def test_a_candidate_that_must_comply_never_wins_by_standing_off_the_road(nets):
    """The ego 12 m off the road at 2 m/s: going on and braking to stand both fail DAC, which the ranking then
    leaves out, and standing wins on the other terms. A candidate flagged must_comply (the planner's own stop
    candidates) ranks 0 there, so the ego drives on instead of standing off the road for ever."""
    from planner.select import RuleSelector

    m, route, obs = _cross_obs(nets, 0.0, 2.0, "G", left_m=12.0, s0_m=30.0)
    cands = _go_or_stand(obs, 2.0)  # go on at 2 m/s, brake at 2 m/s^2 to stand
    sel = RuleSelector(m, route)
    rank, _ = sel.rank(obs, cands, np.array([0.5, 0.5]))
    assert list(sel.last_scores["dac"]) == [0.0, 0.0] and int(np.argmax(rank)) == 1
    rank, rule = sel.rank(obs, cands, np.array([0.5, 0.5]), None, np.array([False, True]))
    assert rule[1] == 0.0 and rank[1] == 0.0 and rank[0] > 0.0



def test_a_stop_within_the_margin_of_a_red_line_still_beats_driving_through_it(nets):
    """1.5 m before a red light at 0.9 m/s: the stop candidate fails the 1.5 m margin (its last pose moved 1.5 m
    ahead is on the red connector) and going on crosses the red. The margin is a preference: were it a rule, every
    candidate would fail TLC, the ranking would drop TLC and the ego would drive through the red (measured:
    unseen_grid, seed 2023)."""
    from planner.select import RuleSelector

    m, route, obs = _cross_obs(nets, 1.5, 0.9, "r")
    go = _go_or_stand(obs, 3.0)[0]  # on at 3 m/s: across the line
    stand = _go_or_stand(obs, 0.9)[1]  # 2 m/s^2 to stand, 0.2 m on
    sel = RuleSelector(m, route)
    end = stand[-1].copy()
    end[:2] += sel.cfg.stop_margin_m * np.array([np.cos(end[2]), np.sin(end[2])])
    assert sel._on_red(obs, end[None])[0]  # the margin fails the stop here (the case at stake)
    rank, rule = sel.rank(obs, np.stack([go, stand]), np.array([0.9, 0.1]), None, np.array([False, True]))
    assert list(sel.last_scores["tlc"]) == [0.0, 1.0]
    assert int(np.argmax(rank)) == 1 and rule[1] > 0.0 and rank[0] == 0.0


def test_off_the_road_the_rules_rank_progress_among_the_modes_not_ep_1_for_all(nets):
    """Every proposal fails DAC (left out of the ranking): NAVSIM's EP is 1 for all (no proposal passes its
    multipliers), so a mode crawling at 0.3 m/s in its lane (LK 1) beat the modes that drive on (LK 0) and the
    ego stood off the road for the rest of the run (unseen_spider, seed 2021). With EP normalised among the
    proposals passing the multipliers the ranking keeps, driving on wins; PDM-Closed's ranking is unchanged."""
    from cosim.scoring.config import ScorerConfig
    from cosim.scoring.executed import selection_score
    from planner.agent import MomADv2Planner

    cfg = ScorerConfig()
    one, zero = np.ones(2), np.zeros(2)
    scores = {"nc": one, "dac": zero, "ddc": one, "tlc": one, "multiplicative": zero, "pdm_score_v2": zero,
              "ep": one, "ttc": one, "hc": one, "lk": np.array([0.0, 1.0]), "progress_m": np.array([20.0, 1.2])}
    navsim, kept = selection_score(scores, cfg), selection_score(scores, cfg, renormalise_ep=True)
    assert int(np.argmax(navsim)) == 1 and int(np.argmax(kept)) == 0
    np.testing.assert_allclose(kept, [(5 + 5 + 2) / 14, (5 * 1.2 / 20 + 5 + 2 + 2) / 14])
    # where a proposal passes every multiplier, nothing changes
    ok = dict(scores, dac=np.array([1.0, 0.0]), multiplicative=np.array([1.0, 0.0]), pdm_score_v2=np.array([0.9, 0.0]))
    np.testing.assert_array_equal(selection_score(ok, cfg), selection_score(ok, cfg, renormalise_ep=True))
    assert MomADv2Planner.from_spec("").select_cfg.renormalise_ep is True
    assert MomADv2Planner.from_spec("epnorm=navsim").select_cfg.renormalise_ep is False
    # the rules use it: 12 m right of the road at 3 m/s, going on vs braking to stand, both off the road
    from planner.select import RuleSelector, SelectConfig

    m, route, obs = _cross_obs(nets, 0.0, 3.0, "G", left_m=-12.0, s0_m=30.0)
    cands = _go_or_stand(obs, 3.0)
    rules = {}
    for renorm in (True, False):
        sel = RuleSelector(m, route, cfg=SelectConfig(renormalise_ep=renorm))
        rules[renorm] = sel.rank(obs, cands, np.array([0.5, 0.5]))[1]
        assert list(sel.last_scores["dac"]) == [0.0, 0.0]
    assert rules[True][1] < rules[True][0] and rules[False][1] == rules[False][0]


def test_the_stops_are_offered_every_frame_or_for_lights_only(nets):
    """stops=always (default): the stop candidates join every frame; stops=lights: only where a red or stoppable
    yellow stop line is within 100 m (hard suite: -0.022 EPDMS against always, the same at-fault runs); off: never."""
    from dataclasses import replace

    from cosim.types import TLState
    from planner.agent import MomADv2Planner, STOP_DECELS_MPS2

    m, route, yellow, _ = _yellow_scene(nets, 42.0, 13.9)
    green = replace(yellow, map=replace(yellow.map, tl_state=np.full_like(yellow.map.tl_state, TLState.GREEN)))
    n = {}
    for spec in ("stops=lights", "", "stops=off"):
        for name, obs in (("yellow", yellow), ("green", green)):
            p = MomADv2Planner.from_spec(spec)
            p.reset(m, route, 0)
            n[spec, name] = len(p.plan(obs).candidates)
    modes = n["stops=off", "green"]
    assert n["stops=off", "yellow"] == modes
    assert n["stops=lights", "green"] == modes and n["stops=lights", "yellow"] > modes  # only for the yellow light
    assert n["", "green"] > modes and n["", "yellow"] > modes
    assert max(n.values()) <= modes + len(STOP_DECELS_MPS2)


def test_no_stop_candidate_stands_closer_than_2_m_to_where_a_braking_lead_will(nets):
    """The rules forecast agents at constant velocity, so behind a lead that keeps braking a gentle stop looked safe
    and was not (hard suite, junction cut-in: the lead braking at 4 m/s^2, the ego chose 2.5 m/s^2 and hit it). A
    lead 30 m ahead at 10 m/s braking at 4 m/s^2 will stand 40 m ahead (its rear): every stop from 13.9 m/s runs
    past that and none is offered; the same lead not braking leaves them all."""
    from dataclasses import replace

    from cosim.types import AgentStates, TLState
    from planner.agent import MomADv2Planner, STOP_DECELS_MPS2
    from planner.scene import braking_lead_stand_m

    m, route, obs, _ = _yellow_scene(nets, 80.0, 13.9)
    obs = replace(obs, map=replace(obs.map, tl_state=np.full_like(obs.map.tl_state, TLState.GREEN)))
    x, y, h = route.centerline.interpolate(np.array([obs.route_progress_m + 30.0 + 2.3]))[0]
    n = {}
    for accel in (-4.0, 0.0):
        lead = AgentStates(np.array([7]), np.array([[x, y]]), np.array([h]), np.array([10.0]), np.array([accel]),
                           np.array([4.6]), np.array([1.9]), np.zeros(1, np.int8))
        p = MomADv2Planner.from_spec("")
        p.reset(m, route, 0)
        assert abs(braking_lead_stand_m(route, replace(obs, agents=lead)) - (30.0 + 100.0 / 8.0)) < 0.5 if accel < 0 \
            else braking_lead_stand_m(route, replace(obs, agents=lead)) is None
        n[accel] = len(p.plan(replace(obs, agents=lead)).candidates)
    p = MomADv2Planner.from_spec("stops=off")
    p.reset(m, route, 0)
    modes = len(p.plan(obs).candidates)
    assert n[-4.0] == modes and n[0.0] == modes + len(STOP_DECELS_MPS2)
