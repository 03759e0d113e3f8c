"""Tracked ego simulation (NAVSIM ``PDMSimulator.simulate_proposals``) and plan resampling.

``plan_to_reference`` reproduces ``transform_trajectory`` + ``get_trajectory_as_array``
(navsim-metrics §1 steps 2-3) for poses already in the world frame.
"""

from __future__ import annotations

import numpy as np

from cosim.control.bicycle import BicycleConfig, propagate
from cosim.control.lqr import LQRConfig, TrackingReference, fit_reference_profiles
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
    step_s = bicycle_step_s(dt_s)
    out = np.empty((b, t1, N_STATE))
    out[:, 0] = init
    for k in range(t1 - 1):
        accel, steer_rate = tracking.control(out[:, k], k)
        out[:, k + 1] = propagate(out[:, k], accel, steer_rate, step_s, bicycle)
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
    vals[..., 2] = np.unwrap(poses[..., 2], axis=-1)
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
    Also accepts plan_poses (B, N, 3) -> (B, T+1, 3).
    """
    plan = np.asarray(plan_poses, dtype=np.float64)
    ego = np.asarray(ego_state, dtype=np.float64)
    n = plan.shape[-2]
    start = np.broadcast_to(ego[[S.X, S.Y, S.HEADING]], plan.shape[:-2] + (1, 3))
    poses = np.concatenate([start, plan], axis=-2)
    times = dt_plan_s * np.arange(n + 1)
    n_out = int(round(horizon_s / dt_s))
    return interpolate_poses(times, poses, dt_s * np.arange(n_out + 1))
