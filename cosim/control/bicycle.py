"""Batched kinematic bicycle model, rear-axle reference (navsim-metrics §2.4).

Mirrors NAVSIM's ``BatchKinematicBicycleModel.propagate_state``: first-order lags on the
acceleration and steering commands, then one explicit Euler step using the *old* speed,
heading and steering angle for the pose derivatives.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.control.state import StateIndex as S
from cosim.vehicle import PACIFICA, wrap_angle


@dataclass(frozen=True)
class BicycleConfig:
    max_steering_angle_rad: float = np.pi / 3
    accel_time_constant_s: float = 0.2
    steering_angle_time_constant_s: float = 0.05
    wheel_base_m: float = PACIFICA.wheel_base_m


def propagate(
    states: np.ndarray,
    accel_cmd: np.ndarray,
    steer_rate_cmd: np.ndarray,
    dt_s: float,
    cfg: BicycleConfig = BicycleConfig(),
) -> np.ndarray:
    """One step. states (B, 11), accel_cmd (B,) [m/s^2], steer_rate_cmd (B,) [rad/s] -> (B, 11)."""
    states = np.asarray(states, dtype=np.float64)
    v = states[:, S.VELOCITY_X]
    theta = states[:, S.HEADING]
    delta = states[:, S.STEERING_ANGLE]
    a_old = states[:, S.ACCELERATION_X]

    # 1. command lags
    accel = a_old + dt_s / (dt_s + cfg.accel_time_constant_s) * (np.asarray(accel_cmd) - a_old)
    delta_ideal = delta + dt_s * np.asarray(steer_rate_cmd)
    delta_lag = delta + dt_s / (dt_s + cfg.steering_angle_time_constant_s) * (delta_ideal - delta)
    steer_rate = (delta_lag - delta) / dt_s

    # 2.-3. Euler step with old v, heading, steering angle; x + (rate) * dt as NAVSIM rounds it
    out = np.empty_like(states)
    out[:, S.X] = states[:, S.X] + v * np.cos(theta) * dt_s
    out[:, S.Y] = states[:, S.Y] + v * np.sin(theta) * dt_s
    out[:, S.HEADING] = wrap_angle(theta + v * np.tan(delta) / cfg.wheel_base_m * dt_s)
    v_new = v + accel * dt_s
    out[:, S.VELOCITY_X] = v_new
    out[:, S.VELOCITY_Y] = 0.0
    delta_new = np.minimum(np.maximum(delta + steer_rate * dt_s, -cfg.max_steering_angle_rad), cfg.max_steering_angle_rad)
    out[:, S.STEERING_ANGLE] = delta_new

    # 4. outputs
    omega = v_new * np.tan(delta_new) / cfg.wheel_base_m
    out[:, S.ANGULAR_VELOCITY] = omega
    out[:, S.ACCELERATION_X] = accel
    out[:, S.ACCELERATION_Y] = 0.0
    out[:, S.ANGULAR_ACCELERATION] = (omega - states[:, S.ANGULAR_VELOCITY]) / dt_s
    out[:, S.STEERING_RATE] = steer_rate
    return out
