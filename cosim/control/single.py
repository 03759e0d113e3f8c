"""The controller for one ego: LQR tracker + kinematic bicycle on Python floats.

The closed loop tracks one plan at 10 Hz; numpy's per-call overhead on arrays of one vehicle cost
~0.2 ms a step. :class:`SingleTracker` holds one plan's reference (fitted once per plan by the
batched :func:`~cosim.control.lqr.fit_reference_profiles`) as floats and runs
:func:`~cosim.control.lqr.lqr_control` and :func:`~cosim.control.bicycle.propagate` with the same
operations in the same order — numpy's 8-way pairwise summation of the horizon sums included — so
its states are bit-identical to the batched tracker's (tests/control/test_single.py).
"""

from __future__ import annotations

import math

import numpy as np

from cosim.control.bicycle import BicycleConfig
from cosim.control.lqr import LQRConfig, ReferenceProfiles
from cosim.control.state import StateIndex as S

_PI = math.pi
_TWO_PI = 2.0 * math.pi


def _wrap(a: float) -> float:
    return (a + _PI) % _TWO_PI - _PI  # cosim.vehicle.wrap_angle on a float


def _np_sum(xs: list[float]) -> float:
    """numpy's float64 sum of a short contiguous array: 8 partial sums for n >= 8, then the rest."""
    n = len(xs)
    if n < 8:
        r = -0.0
        for x in xs:
            r += x
        return r
    r = xs[:8]
    i = 8
    while i + 8 <= n:
        r = [r[j] + xs[i + j] for j in range(8)]
        i += 8
    res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]))
    for x in xs[i:]:
        res += x
    return res


class SingleTracker:
    """One plan's reference (T+1 poses at dt_s) and its fitted profiles, tracked step by step."""

    def __init__(self, ref_poses: np.ndarray, profiles: ReferenceProfiles, lqr: LQRConfig = LQRConfig(),
                 bicycle: BicycleConfig = BicycleConfig()):
        self.ref = np.asarray(ref_poses, dtype=np.float64).reshape(-1, 3).tolist()
        self.vel = profiles.velocity_mps[0].tolist()
        self.curv = profiles.curvature_1pm[0].tolist()
        self.dt = float(profiles.dt_s)
        self.lqr, self.bic = lqr, bicycle
        n_h = lqr.tracking_horizon
        b_lon = n_h * self.dt
        self.gain_lon = -1.0 / (b_lon * lqr.q_longitudinal * b_lon + lqr.r_longitudinal) * b_lon * lqr.q_longitudinal
        # the input column of the lateral affine map does not depend on the state: db1_i = b_i * i dt
        self.steps_dt = [i * self.dt for i in range(n_h)]

    def control(self, state: np.ndarray, k: int) -> tuple[float, float]:
        """(accel_cmd, steer_rate_cmd) for step k, as lqr_control computes them."""
        cfg, dt, n_h = self.lqr, self.dt, self.lqr.tracking_horizon
        x, y, heading, v = float(state[S.X]), float(state[S.Y]), float(state[S.HEADING]), float(state[S.VELOCITY_X])
        delta = float(state[S.STEERING_ANGLE])
        rx, ry, rh = self.ref[k]
        dx, dy = x - rx, y - ry
        sin_r, cos_r = math.sin(rh), math.cos(rh)
        e_lat = -dx * sin_r + dy * cos_r
        e_psi = _wrap(heading - rh)
        t = len(self.vel)
        ref_idx = min(k + n_h, t - 1)
        v_ref = self.vel[ref_idx]
        n_avail = ref_idx - k
        kappa = self.curv[k:k + n_h] if n_avail >= n_h else self.curv[k:ref_idx] + [self.curv[ref_idx]] * (n_h - n_avail)

        stop = v_ref <= cfg.stopping_velocity_mps and v <= cfg.stopping_velocity_mps
        accel_lqr = self.gain_lon * (v - v_ref)
        accel = -cfg.stopping_proportional_gain * (v - v_ref) if stop else accel_lqr
        if stop:
            return accel, 0.0

        adt = accel_lqr * dt
        L = cfg.wheel_base_m
        a_i, b_i, dpsi = [], [], []
        for i in range(n_h):
            vi = v + adt * i
            ai = vi * dt
            bi = ai / L
            a_i.append(ai)
            b_i.append(bi)
            dpsi.append(bi * delta - vi * kappa[i] * dt)
        psi_before = [0.0] * n_h
        acc = 0.0
        for i in range(1, n_h):  # np.cumsum, then + e_psi
            acc += dpsi[i - 1]
            psi_before[i] = acc
        psi_before = [p + e_psi for p in psi_before]
        z0 = e_lat + _np_sum([a * p for a, p in zip(a_i, psi_before)])
        z1 = _wrap(psi_before[-1] + dpsi[-1])
        z2 = _wrap(delta)
        db1 = [b * s for b, s in zip(b_i, self.steps_dt)]
        beta1_before = [0.0] * n_h
        acc = 0.0
        for i in range(1, n_h):
            acc += db1[i - 1]
            beta1_before[i] = acc
        beta0 = _np_sum([a * b for a, b in zip(a_i, beta1_before)])
        beta1 = beta1_before[-1] + db1[-1]
        beta2 = n_h * dt
        q0, q1, q2 = cfg.q_lateral
        num = q0 * beta0 * z0 + q1 * beta1 * z1 + q2 * beta2 * z2
        den = q0 * beta0 * beta0 + q1 * beta1 * beta1 + q2 * beta2 * beta2 + cfg.r_lateral
        return accel, -num / den

    def propagate(self, state: np.ndarray, accel_cmd: float, steer_rate_cmd: float, dt_s: float) -> np.ndarray:
        """One bicycle step, as cosim.control.bicycle.propagate computes it."""
        c = self.bic
        v, theta, delta = float(state[S.VELOCITY_X]), float(state[S.HEADING]), float(state[S.STEERING_ANGLE])
        a_old = float(state[S.ACCELERATION_X])
        accel = a_old + dt_s / (dt_s + c.accel_time_constant_s) * (accel_cmd - a_old)
        delta_ideal = delta + dt_s * steer_rate_cmd
        delta_lag = delta + dt_s / (dt_s + c.steering_angle_time_constant_s) * (delta_ideal - delta)
        steer_rate = (delta_lag - delta) / dt_s
        out = np.empty(11)
        out[S.X] = float(state[S.X]) + v * math.cos(theta) * dt_s
        out[S.Y] = float(state[S.Y]) + v * math.sin(theta) * dt_s
        out[S.HEADING] = _wrap(theta + v * float(np.tan(delta)) / c.wheel_base_m * dt_s)  # np.tan: libm's differs
        v_new = v + accel * dt_s
        out[S.VELOCITY_X] = v_new
        out[S.VELOCITY_Y] = 0.0
        delta_new = min(max(delta + steer_rate * dt_s, -c.max_steering_angle_rad), c.max_steering_angle_rad)
        out[S.STEERING_ANGLE] = delta_new
        omega = v_new * float(np.tan(delta_new)) / c.wheel_base_m
        out[S.ANGULAR_VELOCITY] = omega
        out[S.ACCELERATION_X] = accel
        out[S.ACCELERATION_Y] = 0.0
        out[S.ANGULAR_ACCELERATION] = (omega - float(state[S.ANGULAR_VELOCITY])) / dt_s
        out[S.STEERING_RATE] = steer_rate
        return out

    def step(self, state: np.ndarray, k: int, dt_s: float) -> np.ndarray:
        a, u = self.control(state, k)
        return self.propagate(state, a, u, dt_s)
