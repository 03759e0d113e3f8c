"""Ego state rows in NAVSIM's layout (``pdm_enums.py::StateIndex``), referenced to the rear axle."""

from __future__ import annotations

from enum import IntEnum

import numpy as np

N_STATE = 11


class StateIndex(IntEnum):
    X = 0
    Y = 1
    HEADING = 2
    VELOCITY_X = 3
    VELOCITY_Y = 4
    ACCELERATION_X = 5
    ACCELERATION_Y = 6
    STEERING_ANGLE = 7
    STEERING_RATE = 8
    ANGULAR_VELOCITY = 9
    ANGULAR_ACCELERATION = 10


def make_state(x: float, y: float, heading: float, speed_mps: float, accel_mps2: float = 0.0) -> np.ndarray:
    """One (11,) float64 state: pose, longitudinal speed and acceleration; steering, yaw rate etc. zero.

    This is what NAVSIM builds for the initial simulated state (steering angle 0, yaw rate 0).
    """
    return make_states(float(x), float(y), float(heading), float(speed_mps), float(accel_mps2))[0]


def make_states(x, y, heading, speed_mps, accel_mps2=0.0) -> np.ndarray:
    """Batched variant: arguments broadcast to (B,) -> (B, 11) float64 states."""
    x, y, heading, speed_mps, accel_mps2 = np.broadcast_arrays(
        *(np.atleast_1d(np.asarray(a, dtype=np.float64)) for a in (x, y, heading, speed_mps, accel_mps2))
    )
    out = np.zeros(x.shape + (N_STATE,), dtype=np.float64)
    out[..., StateIndex.X] = x
    out[..., StateIndex.Y] = y
    out[..., StateIndex.HEADING] = heading
    out[..., StateIndex.VELOCITY_X] = speed_mps
    out[..., StateIndex.ACCELERATION_X] = accel_mps2
    return out
