"""The obstacles PDM-Closed's IDM proposals brake for: agents at constant velocity and the stop lines of red (and
stoppable yellow) lights on the route, projected on the route's centre line; for many frames at once.

Every frame's agents and stop lines go through the same arrays (a frame's columns are its agents in order, then its
stop lines), so a block of frames costs a few numpy calls instead of a few dozen each; every value is still the
one-frame arithmetic's, elementwise, and each point is projected onto its own frame's window only
(Polyline.project_in_windows): the same bits as one frame at a time (tests/test_idm_forecast.py).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.arrays import fold, xy_bounds
from cosim.map.polyline import Polyline
from cosim.map.route import Route
from cosim.types import AgentStates, Observation, PolylineKind, TLState
from cosim.vehicle import PACIFICA

# plain ints: an array compared with an IntEnum member costs ~4x the comparison with its value (measured: 4.5 vs 1.0 us)
_CONNECTOR, _RED, _YELLOW = int(PolylineKind.CONNECTOR_CENTER), int(TLState.RED), int(TLState.YELLOW)

_AGENT_COLUMNS = ("xy_m", "yaw_rad", "speed_mps", "length_m", "width_m")


@dataclass(frozen=True)
class Obstacles:
    """Forecast obstacles projected on the centre line. T instants, N obstacles.

    s_m: (T, N) arc length of the centre; lat_m: (T, N) lateral offset; half_long_m / half_lat_m:
    (T, N) the box's extent along / across the path; v_long_mps: (T, N) speed along the path.
    """

    s_m: np.ndarray
    lat_m: np.ndarray
    half_long_m: np.ndarray
    half_lat_m: np.ndarray
    v_long_mps: np.ndarray


@dataclass(frozen=True)
class AgentColumns:
    """The agents of F frames end to end, N in all: frame (N,) int, ascending; xy_m (N, 2); yaw_rad, speed_mps,
    length_m, width_m (N,); direction (N, 2) (cos, sin of the yaw)."""

    frame: np.ndarray
    xy_m: np.ndarray
    yaw_rad: np.ndarray
    speed_mps: np.ndarray
    length_m: np.ndarray
    width_m: np.ndarray
    direction: np.ndarray

    @staticmethod
    def of(agents: list[AgentStates]) -> "AgentColumns":
        counts = np.array([len(a.uid) for a in agents], dtype=np.int64)
        some = [a for a in agents if len(a)]
        if not some:
            z = np.zeros(0)
            return AgentColumns(np.zeros(0, np.int64), np.zeros((0, 2)), z, z, z, z, np.zeros((0, 2)))
        xy, yaw, speed, length, width = (np.concatenate([getattr(a, f) for a in some]) for f in _AGENT_COLUMNS)
        return AgentColumns(np.repeat(np.arange(len(agents)), counts), xy, yaw, speed, length, width,
                            np.stack([np.cos(yaw), np.sin(yaw)], 1))

    def select(self, keep: np.ndarray) -> "AgentColumns":
        return AgentColumns(*(getattr(self, f)[keep] for f in ("frame", "xy_m", "yaw_rad", "speed_mps", "length_m",
                                                                 "width_m", "direction")))


def stoppable_yellow(route: Route, obs: Observation, window: tuple[float, float], decel_mps2: float = 3.0) -> np.ndarray:
    """(P,) bool: the observation's yellow on-route connector centre lines whose start (the stop line) the ego
    can still stop before at decel_mps2 (its front, at its speed now). Planners treat those as red: stop if you
    can, go if you cannot (the dilemma zone)."""
    mp = obs.map
    yellow = (mp.kind == _CONNECTOR) & mp.on_route & (mp.tl_state == _YELLOW)
    if yellow.any():
        v = max(float(obs.ego_state[3]), 0.0)
        s_line = route.centerline.project(mp.points_m[yellow, 0], s_range_m=window)[0]
        room = s_line - (obs.route_progress_m + PACIFICA.front_length_m)
        yellow[np.flatnonzero(yellow)[~(room > v * v / (2.0 * decel_mps2))]] = False
    return yellow


def may_reach(line: Polyline, i0: np.ndarray, i1: np.ndarray, agents: AgentColumns, horizon_s: float,
              reach_m: float) -> np.ndarray:
    """(N,) bool: the agent's constant-velocity path over horizon_s can come within reach_m plus its own half
    extent of its frame's window of the centre line (the segments i0[f] <= j < i1[f], Polyline.windows). The
    others are farther than that from every window segment at every instant, so no proposal's corridor (|lateral
    offset| + half ego width) ever holds them, nor do they overlap the ego now: leaving them out changes no
    proposal."""
    if len(i0) == 1:  # one frame (a planner's own plan): its window's vertices
        w = line.points[int(i0[0]):int(i1[0]) + 1]
        lo, hi = xy_bounds(w)
        lo, hi = lo[None], hi[None]
    else:
        pad = np.vstack([line.points, line.points[-1:]])  # reduceat's last index may be one past the window's end
        at = np.stack([i0, i1 + 1], 1).ravel()  # the even slots reduce each window's vertices, the odd ones unused
        lo, hi = np.minimum.reduceat(pad, at, axis=0)[0::2], np.maximum.reduceat(pad, at, axis=0)[0::2]
    f = agents.frame
    end = agents.xy_m + horizon_s * agents.speed_mps[:, None] * agents.direction
    a_lo, a_hi = np.minimum(agents.xy_m, end), np.maximum(agents.xy_m, end)
    margin = reach_m + 0.5 * (agents.length_m + agents.width_m) + 1.0  # + 1 m: rounding never decides
    return fold(np.logical_and, (a_lo <= hi[f] + margin[:, None]) & (a_hi >= lo[f] - margin[:, None]))


def forecast_obstacles_many(route: Route, observations: list[Observation], lo_m: np.ndarray, hi_m: np.ndarray,
                            agents: AgentColumns, steps: int, dt_s: float, every: int = 1,
                            yellow_stop_decel_mps2: float = 3.0) -> tuple[np.ndarray, ...]:
    """For F frames, their agents at constant velocity and their red stop lines (and yellow ones the ego can still
    stop before comfortably: a deviation from PDM-Closed, which ignores yellow and so runs into the dilemma zone at
    every light) at the steps 0, every, 2 every, ... <= steps, projected on the route within each frame's arc-length
    window [lo_m[f], hi_m[f]]: (s, lat, half_long, half_lat, v_long), each (F, T, N) with N the largest count, the
    padding s 0, lat inf, extents and speed 0 (an obstacle in no corridor). Each instant is computed on its own,
    so any `every` gives the same rows for the instants it keeps."""
    F, line, cat = len(observations), route.centerline, np.concatenate
    i0, i1 = line.windows(lo_m, hi_m)
    t = np.arange(0, steps + 1, every) * dt_s
    n_t = len(t)
    fid = agents.frame
    n_agents = np.bincount(fid, minlength=F)
    stops, n_stop = [], np.zeros(F, np.int64)
    for f, o in enumerate(observations):  # a stop line: a static zero-size obstacle at the connector's first point
        mp = o.map
        red = (mp.kind == _CONNECTOR) & mp.on_route & (mp.tl_state == _RED)
        red |= stoppable_yellow(route, o, (lo_m[f], hi_m[f]), yellow_stop_decel_mps2)
        if red.any():
            stops.append(mp.points_m[red, 0])
            n_stop[f] = len(stops[-1])
    n_max = int((n_agents + n_stop).max()) if F else 0
    out = tuple(np.full((F, n_t, n_max), fill) for fill in (0.0, np.inf, 0.0, 0.0, 0.0))
    if n_max == 0:
        return out
    n_a, n_s = len(fid), int(n_stop.sum())
    xy = agents.xy_m[None] + t[:, None, None] * (agents.speed_mps[:, None] * agents.direction)[None]  # (T, N, 2)
    if n_s:
        xy = cat([xy, np.broadcast_to(cat(stops), (n_t, n_s, 2))], axis=1)
    z = np.zeros(n_s)
    yaw, speed = cat([agents.yaw_rad, z]), cat([agents.speed_mps, z])
    length, width = cat([agents.length_m, z + 0.2]), cat([agents.width_m, z + 0.2])
    if F == 1:  # one frame: its columns are the padded ones, in order
        s, lat = line.project(xy, (lo_m[0], hi_m[0]))
        col_f = col_k = None
    else:
        stop_f = np.repeat(np.arange(F), n_stop)
        col_f = cat([fid, stop_f])
        col_k = cat([np.arange(n_a) - (np.cumsum(n_agents) - n_agents)[fid],
                     n_agents[stop_f] + np.arange(n_s) - (np.cumsum(n_stop) - n_stop)[stop_f]])
        s, lat = np.empty((n_t, len(col_f))), np.empty((n_t, len(col_f)))
        for a, b in projection_groups(i0, i1, n_t * (n_agents + n_stop)):
            cols = np.flatnonzero((col_f >= a) & (col_f < b))
            if len(cols):
                f = np.broadcast_to(col_f[cols], (n_t, len(cols))).ravel()
                s_g, lat_g = line.project_in_windows(xy[:, cols], i0[f], i1[f])
                s[:, cols], lat[:, cols] = s_g.reshape(n_t, -1), lat_g.reshape(n_t, -1)
    d = yaw - line.heading_at(s)
    c, sn = np.abs(np.cos(d)), np.abs(np.sin(d))
    values = (s, lat, 0.5 * (length * c + width * sn), 0.5 * (length * sn + width * c), speed * np.cos(d))
    for o, v in zip(out, values):
        if F == 1:
            o[0] = v
        else:
            o.transpose(0, 2, 1)[col_f, col_k] = v.T
    return out


def forecast_obstacles(route: Route, agents: AgentStates, obs: Observation, steps: int, dt_s: float,
                       window: tuple[float, float], yellow_stop_decel_mps2: float = 3.0, every: int = 1) -> Obstacles:
    """forecast_obstacles_many of one frame, its agents as given."""
    out = forecast_obstacles_many(route, [obs], np.array([window[0]], float), np.array([window[1]], float),
                                  AgentColumns.of([agents]), steps, dt_s, every, yellow_stop_decel_mps2)
    return Obstacles(*(a[0] for a in out))


# a projection call costs about as much as this many (point, segment) pairs (~25 numpy calls against ~10 ns a pair)
PROJECTION_CALL_PAIRS = 4000


def projection_groups(i0: np.ndarray, i1: np.ndarray, n_points: np.ndarray) -> list[tuple[int, int]]:
    """Runs [a, b) of consecutive frames projected in one pass over their windows' union: a frame joins the run
    while the union's extra (point, segment) pairs cost less than the calls it saves."""
    groups, a, n = [], 0, len(i0)
    while a < n:
        u0, u1, pts, b = int(i0[a]), int(i1[a]), int(n_points[a]), a + 1
        own = pts * (u1 - u0)  # the run's pairs, a call each
        while b < n:
            v0, v1, p = min(u0, int(i0[b])), max(u1, int(i1[b])), int(n_points[b])
            alone = p * int(i1[b] - i0[b])
            if (pts + p) * (v1 - v0) > own + alone + PROJECTION_CALL_PAIRS * (b - a):
                break
            u0, u1, pts, own, b = v0, v1, pts + p, own + alone, b + 1
        groups.append((a, b))
        a = b
    return groups
