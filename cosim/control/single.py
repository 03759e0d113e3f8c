"""The controller for one ego: LQR tracker + kinematic bicycle on Python floats.

The closed loop tracks one plan at 10 Hz; numpy's per-call overhead on arrays of one vehicle cost
~0.2 ms a step. :class:`SingleTracker` holds one plan's reference (fitted once per plan by the
batched :func:`~cosim.control.lqr.fit_reference_profiles`, its per-step share by
:class:`~cosim.control.lqr.TrackingReference`) as floats and runs the lateral command
(:func:`~cosim.control.lqr.lateral_command`, the same function on floats) and
:func:`~cosim.control.bicycle.propagate` with the same operations in the same order, so its states are
bit-identical to the batched tracker's (tests/control/test_single.py).
"""

from __future__ import annotations

import math

import numpy as np

from cosim.control.bicycle import BicycleConfig
from cosim.control.lqr import LQRConfig, ReferenceProfiles, TrackingReference, lateral_command
from cosim.control.state import StateIndex as S

_PI = math.pi
_TWO_PI = 2.0 * math.pi


def _wrap(a: float) -> float:
    return (a + _PI) % _TWO_PI - _PI  # cosim.vehicle.wrap_angle on a float


class SingleTracker:
    """One plan's reference (T+1 poses at dt_s) and its fitted profiles, tracked step by step."""

    def __init__(self, ref_poses: np.ndarray, profiles: ReferenceProfiles, lqr: LQRConfig = LQRConfig(),
                 bicycle: BicycleConfig = BicycleConfig()):
        ref = np.asarray(ref_poses, dtype=np.float64).reshape(-1, 3)
        tr = TrackingReference(ref[None], profiles, lqr)  # the reference's share, as the batched tracker has it
        self.ref = ref.tolist()
        self.sin, self.cos, self.v_ref = tr.sin[:, 0].tolist(), tr.cos[:, 0].tolist(), tr.v_ref[:, 0].tolist()
        # floats for lateral_command, which reads them like the batched reference's arrays
        self.k0, self.k1, self.ka, self.kb, self.kc = (a[:, 0].tolist() for a in (tr.k0, tr.k1, tr.ka, tr.kb, tr.kc))
        self.sums, self.beta2, self.gain_lon = tr.sums, tr.beta2, tr.gain_lon
        self.dt = float(profiles.dt_s)
        self.cfg = self.lqr = lqr
        self.bic = bicycle

    def control(self, state: np.ndarray, k: int) -> tuple[float, float]:
        """(accel_cmd, steer_rate_cmd) for step k, as lqr_control computes them."""
        cfg = self.lqr
        x, y, heading, v = float(state[S.X]), float(state[S.Y]), float(state[S.HEADING]), float(state[S.VELOCITY_X])
        delta = float(state[S.STEERING_ANGLE])
        rx, ry, rh = self.ref[k]
        dx, dy = x - rx, y - ry
        e_lat = -dx * self.sin[k] + dy * self.cos[k]
        e_psi = _wrap(heading - rh)
        v_ref = self.v_ref[k]
        stop = v_ref <= cfg.stopping_velocity_mps and v <= cfg.stopping_velocity_mps
        accel_lqr = self.gain_lon * (v - v_ref)
        if stop:
            return -cfg.stopping_proportional_gain * (v - v_ref), 0.0
        return accel_lqr, lateral_command(self, k, e_lat, e_psi, delta, v, accel_lqr)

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
