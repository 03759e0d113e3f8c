"""What the planner reads off the scene to decide which extra candidates to offer (pure functions of the route and
one observation): a braking lead, a red or stoppable-yellow stop line ahead, a static object on the route's lane."""

from __future__ import annotations

import numpy as np

from cosim.map.route import Route
from cosim.planners.forecast import stoppable_yellow
from cosim.types import AgentType, Observation, PolylineKind, TLState
from cosim.vehicle import PACIFICA

_CONNECTOR, _RED = int(PolylineKind.CONNECTOR_CENTER), int(TLState.RED)  # plain ints: an IntEnum against an array costs ~4x

LEAD_LATERAL_M = 1.8  # a lead: the nearest agent ahead this near the route line, heading along it
STOP_LIGHT_M = 100.0  # stops=lights: offered where a red / stoppable yellow stop line is this close ahead
DETOUR_AHEAD_M, DETOUR_LATERAL_M = 60.0, 2.0  # detour=on: a static object this near the route line ahead ...
DETOUR_SHIFT_S, RETURN_SHIFT_S = 2.5, 4.0  # ... the detour's lane change, and the return past it


def braking_lead_stand_m(route: Route | None, obs: Observation) -> float | None:
    """Where the nearest agent ahead on the route (within LEAD_LATERAL_M of its centre line) will stand if it keeps
    braking as now (harder than 0.5 m/s^2): its rear's arc length from the ego's rear axle; None otherwise."""
    a = obs.agents
    if route is None or not len(a):
        return None
    s0 = obs.route_progress_m
    s, lat = route.centerline.project(a.xy_m, s_range_m=(s0, s0 + 120.0))
    along = np.cos(a.yaw_rad - route.centerline.heading_at(s))  # heading along the route
    ahead = (s > s0) & (np.abs(lat) < LEAD_LATERAL_M) & (along > 0.5)
    if not ahead.any():
        return None
    i = np.flatnonzero(ahead)[np.argmin(s[ahead])]
    if a.accel_mps2[i] > -0.5:
        return None
    v = max(float(a.speed_mps[i]) * float(along[i]), 0.0)
    return float(s[i] - s0 - 0.5 * a.length_m[i] + v * v / (2.0 * -float(a.accel_mps2[i])))


def detour_offsets(route: Route | None, obs: Observation, lane_width_m: float) -> tuple[np.ndarray, float] | None:
    """(lateral offsets (m, left +), shift time (s)) of the detour candidates: into the lanes beside the route's
    (lane_width_m to either side) where a static object (a cone) stands within DETOUR_LATERAL_M of the route line
    within DETOUR_AHEAD_M ahead, back to the route's lane past it; None otherwise."""
    a = obs.agents
    if route is None or not len(a):
        return None
    static = a.kind == int(AgentType.STATIC)
    if not static.any():
        return None
    s0 = obs.route_progress_m
    s, lat = route.centerline.project(a.xy_m[static], s_range_m=(s0 - DETOUR_AHEAD_M, s0 + DETOUR_AHEAD_M))
    near = np.abs(lat) < DETOUR_LATERAL_M
    if ((s > s0) & (s < s0 + DETOUR_AHEAD_M) & near).any():
        return np.array([lane_width_m, -lane_width_m]), DETOUR_SHIFT_S
    _, l0 = route.centerline.project(obs.ego_state[:2], s_range_m=(s0 - 5.0, s0 + 5.0))
    if abs(float(l0)) > 1.0 and ((s <= s0) & (s > s0 - DETOUR_AHEAD_M) & near).any():
        # past the work zone, still in the lane beside it: back to the route's lane, more gently than the snapped
        # modes (over RETURN_SHIFT_S: they swung across the lane after the detour and clipped the kerb, and every
        # moving mode then failed DAC; measured: arterial, lane closure, seed 3000, standing for the last 14 s)
        return np.array([0.0]), RETURN_SHIFT_S
    return None


def light_ahead(route: Route | None, obs: Observation, yellow_stop_decel_mps2: float | None) -> bool:
    """An on-route stop line within STOP_LIGHT_M ahead of the ego's front whose light is red, or yellow and
    stoppable at yellow_stop_decel_mps2 (planner.select): where the stop candidates are offered with stops=lights."""
    if route is None:
        return False
    mp, s0 = obs.map, obs.route_progress_m
    stop = (mp.kind == _CONNECTOR) & mp.on_route & (mp.tl_state == _RED)
    if yellow_stop_decel_mps2 is not None:
        stop |= stoppable_yellow(route, obs, (s0 - 10.0, s0 + STOP_LIGHT_M + 10.0), yellow_stop_decel_mps2)
    if not stop.any():
        return False
    s_line = route.centerline.project(mp.points_m[stop, 0], s_range_m=(s0 - 10.0, s0 + STOP_LIGHT_M + 10.0))[0]
    room = s_line - (s0 + PACIFICA.front_length_m)
    return bool(((room > -1.0) & (room < STOP_LIGHT_M)).any())
