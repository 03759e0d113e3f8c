"""PDM-Closed's IDM proposals search their lead every lead_update_steps steps (as PDM does) against the agents'
constant-velocity forecast at that step: checked against a scalar IDM written out here on a straight road, and the
forecast kept at those instants only equal to the full forecast's rows."""

import numpy as np
import pytest

from cosim.map import load_map
from cosim.map.route import build_route
from cosim.planners import forecast, idm_policy
from cosim.planners.idm_policy import IDMConfig
from cosim.types import AgentStates, AgentType, MapPolylines, Observation, PolylineKind, TLState
from cosim.vehicle import PACIFICA


def _obs(route, agents, ego_s, v_ego, red_at_s=None):
    pose = route.centerline.interpolate(np.array([ego_s]))[0]
    ego = np.zeros(11)
    ego[0], ego[1], ego[2], ego[3] = pose[0], pose[1], pose[2], v_ego
    if red_at_s is None:
        mp = MapPolylines(np.zeros((0, 2, 2)), np.zeros(0, np.int8), np.zeros(0, int), np.zeros(0), np.zeros(0, bool),
                          np.zeros(0, np.int8), ())
    else:  # one red on-route connector starting (its stop line) at red_at_s
        pts = route.centerline.interpolate(np.array([red_at_s, red_at_s + 10.0]))[:, :2]
        mp = MapPolylines(pts[None], np.array([PolylineKind.CONNECTOR_CENTER], np.int8), np.zeros(1, int),
                          np.full(1, 13.9), np.ones(1, bool), np.array([TLState.RED], np.int8), ())
    return Observation(0, -1, 0.0, ego, ego[None], agents, mp, tuple(route.edge_ids), ego_s, 0)


def _cars(route, s, lat, speed, yaw_off=0.0):
    s, lat, speed = (np.atleast_1d(np.asarray(a, float)) for a in (s, lat, speed))
    p = route.centerline.interpolate(s)
    n = np.stack([-np.sin(p[:, 2]), np.cos(p[:, 2])], 1)
    xy = p[:, :2] + lat[:, None] * n
    k = len(s)
    return AgentStates(np.arange(k), xy, p[:, 2] + yaw_off, speed, np.zeros(k), np.full(k, 4.6), np.full(k, 1.9),
                       np.full(k, int(AgentType.CAR), np.int8))


def _scalar_idm(route, s0, v0, frac, lead_s0, lead_v, lead_len, steps, dt, cfg):
    """One proposal behind one lead car driving along the lane at lead_v (the lead searched every
    lead_update_steps steps, at its position then); the arc lengths at the steps + 1 instants."""
    s, v, out = s0, v0, [s0]
    gap, v_lead = np.inf, 0.0
    root = 2.0 * np.sqrt(cfg.accel_max_mps2 * cfg.decel_max_mps2)
    for k in range(steps):
        if k % cfg.lead_update_steps == 0:
            lead_s = lead_s0 + lead_v * k * dt
            gap, v_lead = (lead_s - lead_len / 2 - (s + PACIFICA.front_length_m), lead_v) if lead_s > s else (np.inf, 0.0)
        v_des = frac * float(route.speed_limit_at(np.array([s]))[0])
        g = gap if np.isfinite(gap) else 1e6
        s_star = cfg.min_gap_m + v * cfg.headway_s + v * (v - v_lead) / root
        a = cfg.accel_max_mps2 * (1.0 - (v / max(v_des, 0.1)) ** cfg.exponent - (s_star / max(g, cfg.min_gap_m)) ** 2)
        a = min(max(a, -cfg.decel_max_mps2), cfg.accel_max_mps2)
        v_new = max(v + a * dt, 0.0)
        s += 0.5 * (v + v_new) * dt
        v = v_new
        out.append(s)
    return np.array(out)


@pytest.mark.parametrize("fractions", [(1.0,), (0.2, 0.6, 1.0)])  # one proposal: the float loop; more: numpy
def test_proposals_follow_a_lead_found_at_its_forecast_position(nets, fractions):
    m = load_map(nets["straight"])
    route = build_route(m, ["ab"])
    cfg = IDMConfig()
    # a slower lead 25 m ahead, closing in; a car in the next lane that no corridor holds
    agents = _cars(route, [225.0, 240.0], [0.0, 3.5 + 0.0], [4.0, 2.0])
    obs = _obs(route, agents, 200.0, 12.0)
    steps, dt = 40, 0.1
    props = idm_policy.idm_proposals(route, obs, 200.0, np.array([0.0]), np.array(fractions), steps=steps, dt_s=dt,
                                     cfg=cfg)
    s = route.centerline.project(props[..., :2])[0]
    for q, frac in enumerate(fractions):
        want = _scalar_idm(route, 200.0, 12.0, frac, 225.0, 4.0, 4.6, steps, dt, cfg)
        np.testing.assert_allclose(s[q], want, rtol=0, atol=1e-6)
    assert s[-1, -1] - 200.0 < 12.0 * steps * dt - 5.0  # it did brake for the lead


def test_the_forecast_at_every_second_step_is_the_full_forecasts_rows(nets):
    m = load_map(nets["straight"])
    route = build_route(m, ["ab"])
    rng = np.random.default_rng(3)
    agents = _cars(route, rng.uniform(150, 400, 12), rng.uniform(-6, 6, 12), rng.uniform(0, 15, 12),
                   rng.uniform(-0.6, 0.6, 12))
    obs = _obs(route, agents, 200.0, 10.0, red_at_s=330.0)
    window = (180.0, 460.0)
    full = forecast.forecast_obstacles(route, agents, obs, 40, 0.1, window)
    assert full.s_m.shape == (41, 13)  # 12 cars and the red light's stop line
    for every in (2, 3):
        part = forecast.forecast_obstacles(route, agents, obs, 40, 0.1, window, every=every)
        for name in ("s_m", "lat_m", "half_long_m", "half_lat_m", "v_long_mps"):
            assert np.array_equal(getattr(part, name), getattr(full, name)[::every]), name
