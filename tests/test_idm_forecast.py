"""PDM-Closed's obstacle forecast for many frames at once (cosim.planners.forecast) is each frame's alone, bit for
bit: projections restricted to each point's own window in one pass over the windows' union, frames without agents
or lights, red and stoppable yellow stop lines, a route passing the same place twice (where the window decides
which pass a point projects onto)."""

from types import SimpleNamespace

import numpy as np

from cosim.map.polyline import Polyline
from cosim.planners import forecast
from cosim.planners.forecast import AgentColumns, forecast_obstacles, forecast_obstacles_many, projection_groups
from cosim.types import AgentStates, AgentType, MapPolylines, Observation, PolylineKind, TLState
from cosim.vehicle import PACIFICA


def _looping_line() -> Polyline:
    """A winding centre line that comes back past its own start (a loop), with short and long segments."""
    t = np.linspace(0.0, 2.2 * np.pi, 120)
    return Polyline.from_points(np.stack([60.0 * np.sin(t) + 0.8 * t * t, 40.0 * (1.0 - np.cos(t))], 1))


def test_projection_in_windows_is_project_of_each_window():
    line = _looping_line()
    rng = np.random.default_rng(4)
    n = 600
    s0 = rng.uniform(0, line.length_m, n)
    xy = line.interpolate(s0)[:, :2] + rng.normal(0, 3.0, (n, 2)) * rng.choice([0.0, 1.0, 8.0], (n, 1))
    lo = s0 - rng.uniform(0, 30, n)
    hi = s0 + rng.uniform(0.5, 120, n)
    at_vertex = rng.random(n) < 0.2  # windows starting or ending exactly at a vertex (searchsorted's sides)
    lo[at_vertex] = line.s_m[rng.integers(0, len(line.s_m) - 2, at_vertex.sum())]
    i0, i1 = line.windows(lo, hi)
    assert (i1 - i0).min() >= 1 and (i1 - i0).max() > 5 * (i1 - i0).min()
    s, lat = line.project_in_windows(xy, i0, i1)
    for p in range(n):
        assert (line.window((lo[p], hi[p]))) == (i0[p], i1[p])
        want = line.project(xy[p], (lo[p], hi[p]))
        assert (s[p], lat[p]) == (float(want[0]), float(want[1])), p
    # the loop: some points were nearer a part of the line outside their window than any part inside
    free = line.project(xy)[0]
    assert (np.abs(free - s) > 50.0).any()


def _frame(line, rng, s_ego, n_agents, light):
    """An observation at arc length s_ego, n_agents agents around the route, and a connector starting 30 m ahead
    whose light is `light` (None: no connector)."""
    pose = line.interpolate(np.array([s_ego]))[0]
    ego = np.zeros(11)
    ego[:4] = pose[0], pose[1], pose[2], rng.uniform(0, 20)
    s = s_ego + rng.uniform(-30, 120, n_agents)
    p = line.interpolate(s)
    xy = p[:, :2] + rng.normal(0, 4.0, (n_agents, 2))
    agents = AgentStates(np.arange(n_agents), xy, p[:, 2] + rng.normal(0, 0.3, n_agents), rng.uniform(0, 15, n_agents),
                         np.zeros(n_agents), rng.uniform(3, 12, n_agents), rng.uniform(1.5, 2.6, n_agents),
                         np.full(n_agents, int(AgentType.CAR), np.int8))
    if light is None:
        mp = MapPolylines(np.zeros((0, 2, 2)), np.zeros(0, np.int8), np.zeros(0, int), np.zeros(0), np.zeros(0, bool),
                          np.zeros(0, np.int8), ())
    else:  # two on-route connectors with that light, one off-route red one (never a stop line)
        pts = np.stack([line.interpolate(np.array([s_ego + d, s_ego + d + 10.0]))[:, :2] for d in (30.0, 45.0, 60.0)])
        mp = MapPolylines(pts, np.full(3, PolylineKind.CONNECTOR_CENTER, np.int8), np.zeros(3, int), np.full(3, 13.9),
                          np.array([True, True, False]), np.array([light, light, TLState.RED], np.int8), ())
    return Observation(0, -1, 0.0, ego, ego[None], agents, mp, (), s_ego, 0)


def _one_frame(line, obs, steps, dt, window, every, decel=3.0):
    """One frame's forecast written out: constant-velocity boxes, stop lines of red connectors and of yellow ones the
    ego can stop before at decel, projected within the window; (s, lat, half_long, half_lat, v_long) (T, N)."""
    a = obs.agents
    t = np.arange(0, steps + 1, every) * dt
    xy = a.xy_m[None] + t[:, None, None] * (a.speed_mps[:, None] * np.stack([np.cos(a.yaw_rad), np.sin(a.yaw_rad)], 1))[None]
    mp = obs.map
    conn = (mp.kind == PolylineKind.CONNECTOR_CENTER) & mp.on_route
    stop = conn & (mp.tl_state == TLState.RED)
    for p in np.flatnonzero(conn & (mp.tl_state == TLState.YELLOW)):
        room = line.project(mp.points_m[p, 0], window)[0] - (obs.route_progress_m + PACIFICA.front_length_m)
        v = max(float(obs.ego_state[3]), 0.0)
        stop[p] = room > v * v / (2.0 * decel)
    n_s = int(stop.sum())
    xy = np.concatenate([xy, np.broadcast_to(mp.points_m[stop, 0], (len(t), n_s, 2))], 1)
    yaw = np.concatenate([a.yaw_rad, np.zeros(n_s)])
    length, width = np.concatenate([a.length_m, np.full(n_s, 0.2)]), np.concatenate([a.width_m, np.full(n_s, 0.2)])
    speed = np.concatenate([a.speed_mps, np.zeros(n_s)])
    s, lat = line.project(xy, window)
    d = yaw - line.interpolate(s)[..., 2]
    c, sn = np.abs(np.cos(d)), np.abs(np.sin(d))
    return s, lat, 0.5 * (length * c + width * sn), 0.5 * (length * sn + width * c), speed * np.cos(d), n_s


def test_many_frames_are_each_frame_alone():
    line = _looping_line()
    route = SimpleNamespace(centerline=line)
    rng = np.random.default_rng(8)
    lights = [None, TLState.RED, TLState.YELLOW, TLState.GREEN]
    obs = [_frame(line, rng, s, int(rng.choice([0, 1, 7, 20])), lights[int(rng.integers(0, 4))])
           for s in np.concatenate([[2.0], np.sort(rng.uniform(0, line.length_m - 10, 40)), [line.length_m - 1.0]])]
    lo = np.array([max(o.route_progress_m - 20.0, 0.0) for o in obs])
    hi = np.array([o.route_progress_m + rng.uniform(40, 180) for o in obs])
    steps, every = 40, 2
    many = forecast_obstacles_many(route, obs, lo, hi, AgentColumns.of([o.agents for o in obs]), steps, 0.1, every)
    n_max = many[0].shape[2]
    counts, yellow_stops = [], []
    for f, o in enumerate(obs):
        *want, n_s = _one_frame(line, o, steps, 0.1, (lo[f], hi[f]), every)
        one = forecast_obstacles(route, o.agents, o, steps, 0.1, (lo[f], hi[f]), every=every)
        k = one.s_m.shape[1]
        counts.append(k)
        if TLState.YELLOW in o.map.tl_state:
            yellow_stops.append(n_s)
        for got, single, w, fill in zip(many, (one.s_m, one.lat_m, one.half_long_m, one.half_lat_m, one.v_long_mps),
                                        want, (0.0, np.inf, 0.0, 0.0, 0.0)):
            assert single.tobytes() == w.tobytes(), f
            assert got[f, :, :k].tobytes() == w.tobytes(), f
            assert (got[f, :, k:] == fill).all()
    assert n_max == max(counts) and min(counts) == 0
    assert min(yellow_stops) < 2 and max(yellow_stops) > 0  # yellow lights the ego could and could not stop for
    # the frames were projected in runs, some of several frames, not all in one
    i0, i1 = line.windows(lo, hi)
    runs = projection_groups(i0, i1, 21 * np.array(counts))
    assert 1 < len(runs) < len(obs) and max(b - a for a, b in runs) > 1


def test_the_reach_filter_of_many_frames_is_each_frames():
    line = _looping_line()
    rng = np.random.default_rng(2)
    frames = [_frame(line, rng, s, n, None) for s, n in ((5.0, 12), (80.0, 0), (150.0, 30), (300.0, 3))]
    lo = np.array([o.route_progress_m for o in frames]) - 10.0
    hi = lo + 90.0
    cols = AgentColumns.of([o.agents for o in frames])
    keep = forecast.may_reach(line, *line.windows(lo, hi), cols, 4.0, 2.0)
    alone = [forecast.may_reach(line, *line.windows(lo[f:f + 1], hi[f:f + 1]), AgentColumns.of([o.agents]), 4.0, 2.0)
             for f, o in enumerate(frames)]
    assert keep.tolist() == np.concatenate(alone).tolist()
    # each agent's path box against its frame's window vertices' bounding box, written out
    for f, o in enumerate(frames):
        i0, i1 = line.window((lo[f], hi[f]))
        box_lo, box_hi = line.points[i0:i1 + 1].min(0), line.points[i0:i1 + 1].max(0)
        a = o.agents
        end = a.xy_m + 4.0 * a.speed_mps[:, None] * np.stack([np.cos(a.yaw_rad), np.sin(a.yaw_rad)], 1)
        m = 2.0 + 0.5 * (a.length_m + a.width_m) + 1.0
        want = ((np.minimum(a.xy_m, end) <= box_hi + m[:, None]) & (np.maximum(a.xy_m, end) >= box_lo - m[:, None])).all(1)
        assert alone[f].tolist() == want.tolist()
    assert 0 < keep.sum() < len(keep)
