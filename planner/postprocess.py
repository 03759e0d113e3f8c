"""Kinematic re-timing of planned paths from the ego's current speed (a closed-loop post-processing step).

Why: the anchor modes regress speed profiles close to their anchors' (a 6-mode WTA decoder learns each
cluster's mean), so in closed loop the first waypoint often asks for a speed far from the ego's own
(measured on highway_merge: 5.5 or 30 m/s candidates at 11 m/s). Tracked literally, alternating modes
demand +-10 m/s^2 and wreck the comfort and consistency terms. Re-timing keeps each candidate's *path*
and its *intent* (the mode's speed profile as a target and its stop point as a hard limit) but makes the
speed start at the ego's speed and follow it with bounded acceleration and jerk, like PDM-Closed's IDM
proposals do. Pure numpy, batched over candidates.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.arrays import unique
from cosim.map.polyline import Polyline


@dataclass(frozen=True)
class RetimeConfig:
    dt_s: float = 0.5            # waypoint spacing of the plans
    sub_dt_s: float = 0.25       # integration step (the output is sampled at 0.5 s)
    tau_s: float = 1.2           # speed-tracking time constant towards the mode's speed profile
    accel_max_mps2: float = 1.8  # SUMO expert's accel; NAVSIM comfort bound is 2.40
    decel_max_mps2: float = 4.0  # comfort braking; NAVSIM comfort bound is -4.05
    jerk_max_mps3: float = 4.0   # NAVSIM lon. jerk bound 4.13
    stop_speed_mps: float = 1.0  # a plan whose last segment is slower than this ends in a stop
    hard_decel_mps2: float = 8.0  # braking allowed to honour a plan's stop point
    creep_m: float = 1.0         # a re-timed plan that advances less than this in its first 4 s stands still


def _arc(paths: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(M,T,2) waypoints -> (M,T+1,2) polyline from the origin and (M,T+1) cumulative arc length."""
    pts = np.concatenate([np.zeros_like(paths[:, :1]), paths], 1)
    seg = np.hypot(*np.diff(pts, axis=1).transpose(2, 0, 1))
    return pts, np.concatenate([np.zeros((len(paths), 1)), np.cumsum(seg, 1)], 1)


def _along(pts: np.ndarray, s_cum: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Points at arc lengths s (M,N) along polylines pts (M,T+1,2); linear extrapolation past the end."""
    M, n1 = s_cum.shape
    out = np.empty(s.shape + (2,))
    for i in range(M):  # M <= 18 candidates; np.interp is per 1-D array
        sc, p = s_cum[i], pts[i]
        keep = np.concatenate([[True], np.diff(sc) > 1e-6])  # drop zero-length segments
        sc, p = sc[keep], p[keep]
        if len(sc) < 2:  # a standing plan: straight ahead
            out[i, :, 0], out[i, :, 1] = s[i], 0.0
            continue
        x = np.interp(s[i], sc, p[:, 0])
        y = np.interp(s[i], sc, p[:, 1])
        over = s[i] > sc[-1]
        if over.any():
            d = p[-1] - p[-2]
            d = d / max(np.hypot(*d), 1e-9)
            x[over] = p[-1, 0] + d[0] * (s[i][over] - sc[-1])
            y[over] = p[-1, 1] + d[1] * (s[i][over] - sc[-1])
        out[i, :, 0], out[i, :, 1] = x, y
    return out


def extend_along(paths: np.ndarray, center: Polyline | None, length_m: float = 200.0, step_m: float = 4.0) -> np.ndarray:
    """(M,T,2) paths -> (M,T+E,2): each continued past its end parallel to the route centre line (its
    lateral offset kept), so a plan re-timed faster than predicted follows the road, not a tangent."""
    paths = np.asarray(paths, float)
    if center is None:
        return paths
    s_e, lat = center.project(paths[:, -1])
    d = step_m * np.arange(1, int(length_m / step_m) + 1)
    poses, nrm = center.interpolate_with_normals(s_e[:, None] + d[None])  # (M,E,3), clamped at the centre line's end
    ext = poses[..., :2] + lat[:, None, None] * nrm
    return np.concatenate([paths, ext], 1)


def forward_start(paths: np.ndarray) -> np.ndarray:
    """(M,T,2) ego-frame plans -> (M,T,2): a mode whose first waypoints lie behind the ego (the network's
    reverse-then-forward artefact) starts at its first waypoint ahead, continued past its end at its last
    segment's step. Why: re-timed literally it drives back first, and the snapping holds that part at the
    ego: a plan that waits 2 s, then goes, chosen again at every frame (measured: t_junction, routes file,
    seed 2000, the ego standing 36 s at the junction; there the going modes it leaves all cut across the
    kerb, so the ego still waits, now with a standing plan)."""
    paths = np.asarray(paths, float)
    ahead = paths[..., 0] > 0.0
    first = np.where(ahead.any(1), ahead.argmax(1), 0)
    if not first.any():
        return paths
    out = paths.copy()
    for i in np.flatnonzero(first):  # M <= 18 modes
        j = int(first[i])
        keep = paths[i, j:]
        step = keep[-1] - keep[-2] if len(keep) >= 2 else np.zeros(2)
        out[i] = np.vstack([keep, keep[-1] + step * np.arange(1, j + 1)[:, None]])
    return out


def retime(paths: np.ndarray, speed_mps: float, accel_mps2: float, cfg: RetimeConfig = RetimeConfig(),
           center: Polyline | None = None) -> np.ndarray:
    """(M,T,2) ego-frame plans -> (M,T,2) the same paths with a feasible speed profile from the ego's state.

    The mode's segment speeds are the target (time constant tau_s), acceleration and jerk are bounded,
    and a plan that ends in a stop is never driven past its last point (braking up to hard_decel_mps2).
    Past a path's end it continues along `center` (the route centre line, ego frame) when given.
    """
    paths = forward_start(paths)
    M, T, _ = paths.shape
    pts, s_cum = _arc(paths)
    v_seg = np.diff(s_cum, axis=1) / cfg.dt_s                           # (M,T) the mode's speeds
    stops = v_seg[:, -1] < cfg.stop_speed_mps
    s_end = s_cum[:, -1]
    if center is not None:
        pts, s_cum = _arc(extend_along(paths, center))
    n_sub = int(round(cfg.dt_s / cfg.sub_dt_s))
    h = cfg.sub_dt_s
    v0 = max(speed_mps, 0.0)
    a0 = min(max(float(accel_mps2), -cfg.decel_max_mps2), cfg.accel_max_mps2)
    lo_a, hi_a, jh, tau, hard = -cfg.decel_max_mps2, cfg.accel_max_mps2, cfg.jerk_max_mps3 * h, cfg.tau_s, cfg.hard_decel_mps2
    # one mode at a time on floats: M <= 18 modes of T * n_sub steps, ~0.1 us an operation against ~0.5 us
    # for a numpy call on the M modes together. Each clip is written as builtin min / max decide it (max(x, lo)
    # keeps x unless lo > x, NaN and signed zeros included) without their calls: 260 -> 79 us for 6 modes
    neg_hard = -hard
    out_s = []
    for targets, stop, end in zip(v_seg.tolist(), stops.tolist(), s_end.tolist()):
        v, a, s = v0, a0, 0.0
        row = []
        for target in targets:
            for _ in range(n_sub):
                x = (target - v) / tau  # a_des = min(max(x, lo_a), hi_a)
                if lo_a > x:
                    x = lo_a
                if hi_a < x:
                    x = hi_a
                lim = a - jh  # a = min(max(a_des, a - jh), a + jh)
                if lim > x:
                    x = lim
                lim = a + jh
                a = lim if lim < x else x
                if stop:  # honour the stop point: brake at least as hard as needed to stop there
                    room = end - s
                    if 0.05 > room:
                        room = 0.05
                    need = -(v * v) / (2.0 * room)
                    if need < a:
                        a = neg_hard if neg_hard > need else need
                v_new = v + a * h
                if 0.0 > v_new:
                    v_new = 0.0
                s = s + 0.5 * (v + v_new) * h
                v = v_new
                if v <= 0.0:
                    a = 0.0
            if stop and end < s:
                s = end
            row.append(s)
        out_s.append(row)
    out_s = np.array(out_s, float).reshape(M, T)
    # go or stand, never creep: a plan that makes less than creep_m in 4 s holds the ego where it is (tracked
    # literally, a creeping plan is collision-free for its 4 s at a time and inches the ego into a queue)
    k4 = min(int(round(4.0 / cfg.dt_s)) - 1, T - 1)
    out_s[out_s[:, k4] < cfg.creep_m] = 0.0
    return _along(pts, s_cum, out_s)


def comfort_stops(speed_mps: float, accel_mps2: float, decels_mps2, n_steps: int, jerk_mps3: float = 2.0,
                  dt_s: float = 0.5, sub_dt_s: float = 0.1) -> np.ndarray:
    """(D, n_steps) distances travelled at dt_s, 2 dt_s, ... while stopping, one row per braking rate in
    decels_mps2 (D,): the deceleration ramps from the ego's acceleration now to the rate at jerk_mps3, then
    holds until standstill.

    Why: the network's modes either keep going or stop short (a stop mode re-timed to honour its stop point
    brakes at up to 8 m/s^2), so when a light turns yellow or red ahead the rules often had only moving modes
    that cross the line and one hard stop to choose from (measured on suites/unseen.toml's nets, seeds
    2012-2023: 389 of 1760 frames failed HC on their longitudinal acceleration, most inside the 5.5 s around
    such a stop)."""
    n_sub = int(round(dt_s / sub_dt_s))
    h, jh = sub_dt_s, jerk_mps3 * sub_dt_s
    out = []
    for d in map(float, decels_mps2):  # D ~ 3 rows of 60 sub-steps, on floats (numpy on (D,1) arrays cost ms)
        v, a, s = max(speed_mps, 0.0), min(accel_mps2, 0.0), 0.0
        neg_d = -d
        row = []
        for k in range(n_steps * n_sub):
            a_new = a - jh  # max(a - jh, -d) as builtin max decides it, without its call (retime)
            if neg_d > a_new:
                a_new = neg_d  # the acceleration is linear over a sub-step: exact but for the stop
            v_new = v + 0.5 * (a + a_new) * h
            s = s + (v * h + (2.0 * a + a_new) * h * h / 6.0 if v_new > 0.0 else 0.5 * v * h)
            v, a = (0.0 if 0.0 > v_new else v_new), a_new
            if (k + 1) % n_sub == 0:
                row.append(s)
            if v == 0.0:  # standing: s stays where it is
                break
        out.append(row + [s] * (n_steps - len(row)))
    return np.array(out, float).reshape(-1, n_steps)


def detour_paths(center: Polyline, offsets_m, speed_mps: float, n_steps: int, dt_s: float = 0.5,
                 min_speed_mps: float = 6.0, shift_s: float = 2.5, min_shift_m: float = 12.0) -> np.ndarray:
    """(D, n_steps, 2) ego-frame paths along `center` that move from the ego's offset to each lateral offset in
    offsets_m (D,) (left +, from the centre line) over max(min_shift_m, shift_s x speed) with a smoothstep, then
    keep it; waypoints spaced for max(speed, min_speed_mps) (re-time them for a feasible speed profile).

    Why: a work zone's cones closing the route's lane left only standing behind them (the rules fail NC for a plan
    that hits a cone): the network's modes and the snapping keep to the route's lane, so the planner waited until
    the run ended (hard suite, lane closure: 5 of 8 runs "not resolved")."""
    s_ego, l0 = center.origin
    v = max(float(speed_mps), min_speed_mps)
    d = v * dt_s * np.arange(1, n_steps + 1)
    u = np.minimum(d / max(min_shift_m, shift_s * v), 1.0)
    w = u * u * (3.0 - 2.0 * u)
    poses, nrm = center.interpolate_with_normals(s_ego + d)
    lat = l0 + (np.asarray(offsets_m, float)[:, None] - l0) * w[None]
    return poses[None, :, :2] + lat[..., None] * nrm[None]


def brake_along(path: np.ndarray, speed_mps: float, decel_mps2: float = 4.0, dt_s: float = 0.5) -> np.ndarray:
    """(T,2) path -> (T,2) waypoints braking to a stop along it at decel_mps2 (the emergency fallback)."""
    T = len(path)
    t = dt_s * np.arange(1, T + 1)
    v0 = max(speed_mps, 0.0)
    tc = np.minimum(t, v0 / decel_mps2)
    s = v0 * tc - 0.5 * decel_mps2 * tc ** 2
    pts, s_cum = _arc(np.asarray(path, float)[None])
    return _along(pts, s_cum, s[None])[0]


@dataclass(frozen=True)
class SnapConfig:
    ramp_s: float = 1.5      # the correction grows linearly to full over this time (the ego starts where it is)
    max_dist_m: float = 2.5  # farther from every on-route centre line: an intended manoeuvre, left alone
    max_slope: float = 0.25  # snap_to_center: at most this many metres sideways per metre of progress
    dt_s: float = 0.5


def snap_to_lanes(paths: np.ndarray, lines: np.ndarray | None, cfg: SnapConfig = SnapConfig()) -> np.ndarray:
    """(M,T,2) ego-frame plans -> (M,T,2) with each waypoint pulled onto the nearest on-route centre line.

    lines (P,K,2): on-route lane centre lines and connectors (ego frame), or None. Why: the network's
    lateral error (0.3-0.5 m at 1 s, one-sided in long curves) accumulates in closed loop into a drift
    off single-lane ramps; the map knows where the lane is.
    """
    if lines is None or not len(lines):
        return paths
    M, T, _ = paths.shape
    a = lines[:, :-1].reshape(-1, 2)
    ab = lines[:, 1:].reshape(-1, 2) - a
    q = paths.reshape(-1, 2)
    aq = q[:, None] - a[None]                                           # (M*T, S, 2)
    t = np.clip((aq * ab[None]).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-9)[None], 0.0, 1.0)
    proj = a[None] + t[..., None] * ab[None]
    d2 = ((q[:, None] - proj) ** 2).sum(-1)
    k = d2.argmin(1)
    near = proj[np.arange(len(q)), k]
    dist = np.sqrt(d2[np.arange(len(q)), k])
    w = np.minimum(1.0, cfg.dt_s * np.arange(1, T + 1) / cfg.ramp_s)[None].repeat(M, 0).reshape(-1)
    w = np.where(dist <= cfg.max_dist_m, w, 0.0)
    return (q + w[:, None] * (near - q)).reshape(M, T, 2)


def snap_to_center(paths: np.ndarray, center: Polyline | None, cfg: SnapConfig = SnapConfig(),
                   off_road=None) -> np.ndarray:
    """(M,T,2) ego-frame plans -> (M,T,2) on the route centre line, starting from the ego's own offset.

    Each waypoint keeps its arc length along `center` (ego frame; never behind the ego or the waypoint
    before it); its lateral offset becomes the ego's current offset l0 fading out with the progress made
    (l0 (1 - w), w = progress / the progress at ramp_s, at most max_slope sideways per metre) instead of
    the network's (which snap_to_lanes keeps a share of: (1 - w(t)) e(t)). Why: the network's lateral
    error grows with the horizon (one-sided in long curves), so keeping part of it in the first 1.5 s of
    every plan still drifts outward on curved single-lane ramps and roundabouts. Waypoints farther than
    max_dist_m from the centre line are an intended manoeuvre (another lane, another branch) and are left
    alone, unless `off_road` ((K,2) ego-frame points -> (K,) bool, asked about the far waypoints only) says
    they lie outside the drivable area: then they are the network's
    error, not a manoeuvre (measured on the highway ramp: modes 3-9 m off the single lane at 3-4 s, every
    one off the road in the rule scoring, so the planner braked for a DAC failure of its own making).
    """
    if center is None:
        return paths
    paths = np.asarray(paths, float)
    M, T, _ = paths.shape
    s_ego, l0 = center.origin
    # only the part of the centre line the plans can reach (a route may pass the same place twice)
    reach = float(_arc(paths)[1][:, -1].max())
    s_q, lat_q = center.project(paths, (0.0, s_ego + reach + 10.0))
    # a forward planner's waypoints only advance: never behind the ego, never back along the plan
    s_q = np.maximum.accumulate(np.maximum(s_q, s_ego), axis=1)
    # the offset fades with the progress made: over the plan's first ramp_s, and by at most max_slope
    # metres sideways per metre ahead (a standing plan is not moved sideways: the tracker would answer
    # a sideways step by rolling backwards; measured in the roundabout, into the car behind)
    prog = s_q - s_ego
    k_ramp = min(max(int(round(cfg.ramp_s / cfg.dt_s)) - 1, 0), T - 1)
    span = np.maximum(np.maximum(prog[:, k_ramp:k_ramp + 1], abs(l0) / cfg.max_slope), 1e-9)
    w = np.minimum(1.0, prog / span)
    poses, nrm = center.interpolate_with_normals(s_q)
    snapped = poses[..., :2] + (l0 * (1.0 - w))[..., None] * nrm
    on = np.abs(lat_q) <= cfg.max_dist_m
    if off_road is not None and not on.all():
        far = ~on
        on[far] = off_road(paths[far])
    return np.where(on[..., None], snapped, paths)


def on_route_lines(feats: dict) -> np.ndarray | None:
    """The on-route lane centre lines and connectors of one frame's features, (P,K,2) or None."""
    pm, at = feats["poly_mask"], feats["poly_attrs"]
    sel = pm & (at[:, 1] > 0.5) & ((at[:, 0] == 0) | (at[:, 0] == 3))
    return feats["polys"][sel].astype(float) if sel.any() else None


def soften_kinks(points: np.ndarray, max_turn_rad: float = 0.2, passes: int = 3) -> np.ndarray:
    """(K,2) evenly spaced centre-line points -> (K,2): each vertex that turns by more than max_turn_rad, and its
    two neighbours, replaced by (previous + 2 x itself + next) / 4, pass by pass. Straights and curves gentler
    than max_turn_rad per spacing are returned bit for bit.

    Why: SUMO's internal lanes turn in kinks (netgenerate's random net: a 1.4 m connector turning 50 degrees; 35 of
    its 273 connectors turn more than 10 degrees per metre, the roundabout's ring too); a plan snapped onto such a
    line asks for a heading step the tracker cannot follow, and the ego left every sharp turn 1.2-1.5 m off the
    line, swinging to the other side after it (DAC). At 2 m spacing and 0.2 rad a 50-degree kink becomes a curve
    that cuts its corner by 0.8 m."""
    p = np.array(points, float)
    for _ in range(passes):
        d = np.diff(p, axis=0)
        ang = np.arctan2(d[:, 1], d[:, 0])
        turn = np.abs((ang[1:] - ang[:-1] + np.pi) % (2 * np.pi) - np.pi)  # (K-2,) at the interior vertices
        k = np.flatnonzero(turn > max_turn_rad) + 1
        if k.shape[0] == 0:
            break
        idx = unique(np.clip(np.concatenate([k - 1, k, k + 1]), 1, len(p) - 2))
        p[idx] = 0.25 * (p[idx - 1] + 2.0 * p[idx] + p[idx + 1])
    return p
