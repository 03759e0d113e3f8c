"""Tracked ego simulation (NAVSIM ``PDMSimulator.simulate_proposals``) and plan resampling.

``plan_to_reference`` reproduces ``transform_trajectory`` + ``get_trajectory_as_array``
(navsim-metrics §1 steps 2-3) for poses already in the world frame.
"""

from __future__ import annotations

import math
import operator
from collections import deque
from itertools import chain

import numpy as np

from cosim.arrays import unwrap
from cosim.control.bicycle import BicycleConfig
from cosim.control.lqr import LQRConfig, TrackingReference, fit_reference_profiles, lateral_command
from cosim.control.state import N_STATE
from cosim.control.state import StateIndex as S
from cosim.vehicle import wrap_angle


def simulate(
    ref_poses: np.ndarray,
    initial_states: np.ndarray,
    dt_s: float = 0.1,
    lqr: LQRConfig = LQRConfig(),
    bicycle: BicycleConfig = BicycleConfig(),
) -> np.ndarray:
    """Track B reference pose sequences with LQR + kinematic bicycle.

    ref_poses (B, T+1, 3) rear-axle [x, y, heading] at dt_s spacing, index 0 = now;
    initial_states (B, 11) or (11,) (broadcast). Returns states (B, T+1, 11), states[:, 0] = initial.
    The tracker runs at dt_s, the bicycle at :func:`bicycle_step_s` (dt_s), as in NAVSIM.
    """
    ref = np.asarray(ref_poses, dtype=np.float64)
    b, t1, _ = ref.shape
    init = np.broadcast_to(np.asarray(initial_states, dtype=np.float64), (b, N_STATE))
    profiles = fit_reference_profiles(ref, dt_s, lqr)
    tracking = TrackingReference(ref, profiles, lqr)  # the reference's share of every step, once
    if 1 < b <= _RECENT_BATCH_MAX:
        _RECENT.append((float(dt_s), lqr, {r.tobytes(): i for i, r in enumerate(ref)}, tracking))
    track = _track_floats if b <= FLOAT_LOOP_MAX_BATCH else _track
    return track(tracking, init, bicycle_step_s(dt_s), lqr, bicycle)


# The last few small batches' tracking shares, each proposal by its reference's bytes. The rollout tracks the plan
# its planner chose among proposals it had just tracked from the same state (PDM-Closed's and MomADv2's rules score
# plans as executed, cosim.scoring.executed): its controller finds that proposal's share here (SingleTracker.for_plan)
# instead of fitting and preparing it again (0.35 of 0.60 ms a plan, PDM-Closed on the junction). A proposal's fit
# and share are its own whatever it is batched with (tests/control), so they are the same bits. The EP reference's
# hundreds of proposals a call are never asked again and are not kept.
_RECENT_BATCH_MAX = 16
_RECENT: deque = deque(maxlen=4)  # (dt_s, lqr, {reference bytes: proposal}, TrackingReference)


def recent_tracking(ref_poses: np.ndarray, dt_s: float, lqr: LQRConfig) -> tuple[TrackingReference, int] | None:
    """(tracking share, proposal) of a reference (T+1, 3) among the last small batches simulate tracked at dt_s
    with lqr, or None. The share is the batch's: read only."""
    key = np.asarray(ref_poses, dtype=np.float64).tobytes()
    for d, c, rows, tracking in tuple(_RECENT):
        j = rows.get(key)
        if j is not None and d == dt_s and c == lqr:
            return tracking, j
    return None


# up to this many proposals, each is tracked on Python floats (~2.2 us a step) rather than all on numpy
# arrays (~50 us a step whatever the batch): the same bits either way (tests/control/test_simulate.py)
FLOAT_LOOP_MAX_BATCH = 16


def _track_floats(tr: TrackingReference, init: np.ndarray, h: float, lqr: LQRConfig, bic: BicycleConfig) -> np.ndarray:
    """_track's operations in _track's order, one proposal at a time on floats (track_float_steps)."""
    b, t1 = init.shape[0], tr.x.shape[0]
    consts = float_constants(tr, h, lqr, bic)
    cols = [a.T.tolist() for a in (tr.x, tr.y, tr.heading, tr.sin, tr.cos, tr.v_ref, tr.k0, tr.k1, tr.ka, tr.kb, tr.kc)]
    out = np.empty((b, t1, N_STATE))
    out[:, 0] = init
    steps = range(t1 - 1)
    rows = []  # every proposal's rows, into the array at once (half the time of a list of tuples per proposal)
    for i, st in enumerate(init.tolist()):
        rows += track_float_steps(consts, [c[i] for c in cols], float_state(st), steps)
    if t1 > 1:
        out[:, 1:] = np.fromiter(chain.from_iterable(rows), float, b * (t1 - 1) * N_STATE).reshape(b, t1 - 1, N_STATE)
    return out


def float_constants(tr: TrackingReference, h: float, lqr: LQRConfig, bic: BicycleConfig) -> tuple:
    """The scalars track_float_steps reads, grouped as _track / lateral_command group them."""
    dt = tr.dt
    L, (q0, q1, q2), beta2 = lqr.wheel_base_m, lqr.q_lateral, tr.beta2
    dt2 = dt * dt
    return (dt, lqr.stopping_velocity_mps, lqr.stopping_proportional_gain, tr.gain_lon, L, q0, q1, q2, beta2,
            *tr.sums, float(lqr.tracking_horizon), dt2, dt2 * dt / L, dt2 / L, q2 * beta2 * beta2 + lqr.r_lateral,
            h, h / (h + bic.accel_time_constant_s), h / (h + bic.steering_angle_time_constant_s),
            bic.wheel_base_m, bic.max_steering_angle_rad)


# the float loop's share of a state row, by plain ints: IntEnum members as indices cost 3.3-5.4 against 1.5-3.7 us a call
_FLOAT_STATE_COLUMNS = operator.itemgetter(*(int(c) for c in (
    S.X, S.Y, S.HEADING, S.VELOCITY_X, S.ACCELERATION_X, S.STEERING_ANGLE, S.ANGULAR_VELOCITY)))


def float_state(st) -> list:
    """[x, y, heading, v, a, delta, omega, tan(delta)] of a state row (a list of 11 floats): what the float loop
    carries from step to step."""
    x, y, heading, v, a, delta, omega = _FLOAT_STATE_COLUMNS(st)
    return [x, y, heading, v, a, delta, omega, float(np.tan(delta))]


def track_float_steps(consts: tuple, ref: list, fs: list, ks) -> list[tuple]:
    """TrackingReference.control, then bicycle.propagate, for one proposal on Python floats, at the reference
    steps ks in turn: the state rows (11 floats each, StateIndex order). ref: the proposal's 11 per-step lists
    (x, y, heading, sin, cos, v_ref, k0, k1, ka, kb, kc); fs: float_state, advanced in place.

    _track's operations in _track's order, so the same bits (tests/control/test_simulate.py, test_single.py);
    np.tan on a float because libm's tan rounds differently from numpy's (math.cos and math.sin round as
    numpy's here)."""
    (dt, stop_v, kp, gain_lon, L, q0, q1, q2, beta2, s1, s2, ga, gb, gc, ha, hb, hc, n_h, dt2, c_b0, c_b1, den_c,
     h, lag_a, lag_d, wb, dmax) = consts
    rx, ry, rh, rs, rc, vref, k0, k1, ka, kb, kc = ref
    x, y, th, v, a_old, delta, omega, tan_d = fs
    pi, two_pi, ndmax = math.pi, 2.0 * math.pi, -dmax
    cos, sin, tan = math.cos, math.sin, np.tan
    rows = []
    for k in ks:
        dx = x - rx[k]
        dy = y - ry[k]
        e_lat = -dx * rs[k] + dy * rc[k]
        e_psi = (th - rh[k] + pi) % two_pi - pi
        v_ref = vref[k]
        accel_lqr = gain_lon * (v - v_ref)
        if v_ref <= stop_v and v <= stop_v:
            accel_cmd, steer_cmd = -kp * (v - v_ref), 0.0
        else:
            accel_cmd = accel_lqr
            c = accel_lqr * dt
            p2, pc, c2 = v * v, v * c, c * c
            lin = n_h * v + s1 * c
            dl = delta / L
            z0 = e_lat + dt * (e_psi * lin) + dt2 * (dl * (ga * p2 + gb * pc + gc * c2) - (ka[k] * p2 + kb[k] * pc + kc[k] * c2))
            z1 = e_psi + dt * (dl * lin - (k0[k] * v + k1[k] * c))
            z1 = (z1 + pi) % two_pi - pi
            beta0 = c_b0 * (ha * p2 + hb * pc + hc * c2)
            beta1 = c_b1 * (s1 * v + s2 * c)
            w0, w1 = q0 * beta0, q1 * beta1
            num = w0 * z0 + w1 * z1
            den = w0 * beta0 + w1 * beta1 + den_c
            if q2 != 0.0:
                num = num + q2 * beta2 * ((delta + pi) % two_pi - pi)
            steer_cmd = -num / den
        accel = a_old + lag_a * (accel_cmd - a_old)
        delta_lag = delta + lag_d * (delta + h * steer_cmd - delta)
        steer_rate = (delta_lag - delta) / h
        x = x + v * cos(th) * h
        y = y + v * sin(th) * h
        th = (th + v * tan_d / wb * h + pi) % two_pi - pi
        v = v + accel * h
        delta = delta + steer_rate * h  # np.minimum(np.maximum(., -dmax), dmax), NaN kept as there
        if delta > dmax:
            delta = dmax
        elif delta < ndmax:
            delta = ndmax
        tan_d = float(tan(delta))
        om = v * tan_d / wb
        rows.append((x, y, th, v, 0.0, accel, 0.0, delta, steer_rate, om, (om - omega) / h))
        a_old, omega = accel, om
    fs[:] = x, y, th, v, a_old, delta, omega, tan_d
    return rows


def _track(tr: TrackingReference, init: np.ndarray, h: float, lqr: LQRConfig, bic: BicycleConfig) -> np.ndarray:
    """TrackingReference.control, then bicycle.propagate, at every step: the same operations in the same
    order (so the same bits, tests/control/test_simulate.py), fused into one loop over the state's columns.

    Why: the step is ~100 numpy calls on arrays of a few proposals, so its cost is per call, not per element;
    the separate functions' (B, 11) row indexing, wrappers and per-step row writes were a quarter of it."""
    b, t1 = init.shape[0], tr.x.shape[0]
    stop_v, kp, gain_lon = lqr.stopping_velocity_mps, lqr.stopping_proportional_gain, tr.gain_lon
    lag_a = h / (h + bic.accel_time_constant_s)  # bicycle.propagate's lag factors, grouped as there
    lag_d = h / (h + bic.steering_angle_time_constant_s)
    wb, dmax = bic.wheel_base_m, bic.max_steering_angle_rad
    pi, two_pi = np.pi, 2.0 * np.pi  # wrap_angle: (a + pi) % 2pi - pi
    where = np.where
    x, y, th, v = (init[:, c].copy() for c in (S.X, S.Y, S.HEADING, S.VELOCITY_X))
    a_old, delta, omega = (init[:, c].copy() for c in (S.ACCELERATION_X, S.STEERING_ANGLE, S.ANGULAR_VELOCITY))
    cols = {c: [] for c in (S.X, S.Y, S.HEADING, S.VELOCITY_X, S.ACCELERATION_X, S.STEERING_ANGLE, S.STEERING_RATE,
                            S.ANGULAR_VELOCITY, S.ANGULAR_ACCELERATION)}
    for k in range(t1 - 1):
        # --- TrackingReference.control
        dx = x - tr.x[k]
        dy = y - tr.y[k]
        e_lat = -dx * tr.sin[k] + dy * tr.cos[k]
        e_psi = (th - tr.heading[k] + pi) % two_pi - pi
        v_ref = tr.v_ref[k]
        stop = (v_ref <= stop_v) & (v <= stop_v)
        any_stop = stop.any()
        accel_lqr = gain_lon * (v - v_ref)
        accel_cmd = where(stop, -kp * (v - v_ref), accel_lqr) if any_stop else accel_lqr
        steer_cmd = lateral_command(tr, k, e_lat, e_psi, delta, v, accel_lqr)
        if any_stop:
            steer_cmd = where(stop, 0.0, steer_cmd)
        # --- bicycle.propagate
        accel = a_old + lag_a * (accel_cmd - a_old)
        delta_lag = delta + lag_d * (delta + h * steer_cmd - delta)
        steer_rate = (delta_lag - delta) / h
        x = x + v * np.cos(th) * h
        y = y + v * np.sin(th) * h
        th = (th + v * np.tan(delta) / wb * h + pi) % two_pi - pi
        v = v + accel * h
        delta = np.minimum(np.maximum(delta + steer_rate * h, -dmax), dmax)
        om = v * np.tan(delta) / wb
        for c, val in ((S.X, x), (S.Y, y), (S.HEADING, th), (S.VELOCITY_X, v), (S.ACCELERATION_X, accel),
                       (S.STEERING_ANGLE, delta), (S.STEERING_RATE, steer_rate), (S.ANGULAR_VELOCITY, om),
                       (S.ANGULAR_ACCELERATION, (om - omega) / h)):
            cols[c].append(val)
        a_old, omega = accel, om
    out = np.zeros((b, t1, N_STATE))  # VELOCITY_Y and ACCELERATION_Y stay 0, as the bicycle sets them
    out[:, 0] = init
    if t1 > 1:
        for c, seq in cols.items():
            out[:, 1:, c] = np.stack(seq, axis=1)
    return out


def bicycle_step_s(dt_s: float) -> float:
    """The step NAVSIM's PDMSimulator hands the bicycle model for a proposal interval dt_s.

    The tracker is discretised with dt_s itself, but the bicycle gets the difference of two
    microsecond time points (interval -> whole microseconds, truncated), read back as
    ``time_us * 1e-6``: 0.1 s becomes 0.09999999999999999 s, one ulp short, which moves the
    integrated states in the last bits.
    """
    return int(dt_s * 1_000_000) * 1e-6


def interpolate_poses(times_s: np.ndarray, poses: np.ndarray, query_s: np.ndarray) -> np.ndarray:
    """Resample poses in time.

    times_s (N,) increasing; poses (..., N, 3) [x, y, heading]; query_s (Q,).
    x, y linear; heading unwrapped along time, interpolated linearly, re-wrapped to [-pi, pi).
    Query times are clipped to [times_s[0], times_s[-1]] (a short plan holds its last pose).
    Returns (..., Q, 3).
    """
    times = np.asarray(times_s, dtype=np.float64)
    poses = np.asarray(poses, dtype=np.float64)
    q = np.minimum(np.maximum(np.asarray(query_s, dtype=np.float64), times[0]), times[-1])
    if times.shape[0] == 1:
        return np.repeat(poses[..., :1, :], q.shape[0], axis=-2)
    hi = np.minimum(np.maximum(np.searchsorted(times, q, side="right"), 1), times.shape[0] - 1)
    lo = hi - 1
    w = ((q - times[lo]) / (times[hi] - times[lo]))[:, None]
    vals = poses.copy()
    vals[..., 2] = unwrap(poses[..., 2])
    out = vals[..., lo, :] * (1.0 - w) + vals[..., hi, :] * w
    out[..., 2] = wrap_angle(out[..., 2])
    return out


def plan_to_reference(
    ego_state: np.ndarray,
    plan_poses: np.ndarray,
    dt_plan_s: float = 0.5,
    horizon_s: float = 4.0,
    dt_s: float = 0.1,
) -> np.ndarray:
    """Planned world-frame rear-axle poses (N, 3) at t = dt_plan_s * (1..N) -> reference (T+1, 3).

    The current ego pose is prepended at t = 0 and the sequence is resampled at
    0, dt_s, ..., horizon_s (T = horizon_s / dt_s); times past the plan's end hold its last pose.
    Also accepts plan_poses (B, N, 3) -> (B, T+1, 3), from one ego_state (11,) or one each (B, 11).
    """
    plan = np.asarray(plan_poses, dtype=np.float64)
    ego = np.asarray(ego_state, dtype=np.float64)
    n = plan.shape[-2]
    if plan.ndim == 2 and ego.ndim == 1:  # one plan (the rollout's, once a frame): on floats
        return _reference_floats(ego, plan, dt_plan_s, horizon_s, dt_s)
    start = np.broadcast_to(ego[..., None, [S.X, S.Y, S.HEADING]], plan.shape[:-2] + (1, 3))
    poses = np.concatenate([start, plan], axis=-2)
    times = dt_plan_s * np.arange(n + 1)
    n_out = int(round(horizon_s / dt_s))
    return interpolate_poses(times, poses, dt_s * np.arange(n_out + 1))


def _reference_floats(ego: np.ndarray, plan: np.ndarray, dt_plan_s: float, horizon_s: float, dt_s: float) -> np.ndarray:
    """plan_to_reference of one plan (N, 3) from one ego state (11,): interpolate_poses' operations in its order on
    Python floats (unwrap's included: its cumulative sum from the first correction; the signed zero of its +0.0 does
    not survive the final wrap), so the same bits (tests/control/test_simulate.py): 111 -> 60 us a plan, measured."""
    rows = [(float(ego[S.X]), float(ego[S.Y]), float(ego[S.HEADING]))] + [tuple(r) for r in plan.tolist()]
    n_out = int(round(horizon_s / dt_s))
    if len(rows) == 1:
        return np.array(rows * (n_out + 1))
    pi, two_pi = math.pi, 2.0 * math.pi
    xs, ys, hs = (list(c) for c in zip(*rows))
    dd = [b - a for a, b in zip(hs, hs[1:])]
    if not all(abs(d) < pi for d in dd):  # unwrap: each step's correction to a multiple of 2 pi, their running sum
        corr = []
        for d in dd:
            if abs(d) < pi:
                corr.append(0.0)
                continue
            m = (d + pi) % two_pi - pi
            if m == -pi and d > 0:
                m = pi
            corr.append(m - d)
        acc = corr[0]
        hs[1] = hs[1] + acc
        for i in range(1, len(corr)):
            acc = acc + corr[i]
            hs[i + 1] = hs[i + 1] + acc
    times = [dt_plan_s * i for i in range(len(rows))]
    t_first, t_last, last = times[0], times[-1], len(times) - 1
    out = []
    hi = 1  # searchsorted(times, q, "right") clipped to [1, last], advanced as q grows
    for k in range(n_out + 1):
        q = dt_s * k
        if q < t_first:
            q = t_first
        elif q > t_last:
            q = t_last
        while hi < last and times[hi] <= q:
            hi += 1
        lo = hi - 1
        t_lo = times[lo]
        w = (q - t_lo) / (times[hi] - t_lo)
        u = 1.0 - w
        h = hs[lo] * u + hs[hi] * w
        out.append((xs[lo] * u + xs[hi] * w, ys[lo] * u + ys[hi] * w, (h + pi) % two_pi - pi))
    return np.array(out)


def plans_to_reference(ego_states: np.ndarray, plans: list, dts_s: list, horizon_s: float = 4.0,
                       dt_s: float = 0.1) -> np.ndarray:
    """plan_to_reference of B plans, each from its own ego state (B, 11) at its own spacing, in one call per
    (pose count, spacing) instead of one per plan: (B, T+1, 3), row b the bits of plan_to_reference(ego_states[b],
    plans[b], dts_s[b]) (every operation is row by row; tests/control/test_simulate.py)."""
    ego = np.asarray(ego_states, dtype=np.float64)
    n_out = int(round(horizon_s / dt_s))
    out = np.empty((len(plans), n_out + 1, 3))
    groups: dict[tuple, list[int]] = {}
    for b, (p, d) in enumerate(zip(plans, dts_s)):
        groups.setdefault((np.shape(p), float(d)), []).append(b)
    for (_, d), rows in groups.items():
        out[rows] = plan_to_reference(ego[rows], np.stack([plans[b] for b in rows]), d, horizon_s, dt_s)
    return out
