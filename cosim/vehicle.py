"""Ego vehicle geometry: the Chrysler Pacifica of nuPlan/NAVSIM (navsim-metrics §2.2).

The ego state everywhere in this package is referenced to the **rear axle**; SUMO wants the
front-bumper centre, the scorer wants the box centre. These helpers are the only conversions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class VehicleParameters:
    width_m: float = 2.297
    front_length_m: float = 4.049  # rear axle -> front bumper
    rear_length_m: float = 1.127  # rear axle -> rear bumper
    wheel_base_m: float = 3.089
    height_m: float = 1.777

    @property
    def length_m(self) -> float:
        return self.front_length_m + self.rear_length_m

    @property
    def rear_axle_to_center_m(self) -> float:
        return self.length_m / 2.0 - self.rear_length_m


PACIFICA = VehicleParameters()


def rear_axle_to_center(xy: np.ndarray, yaw_rad: np.ndarray, params: VehicleParameters = PACIFICA) -> np.ndarray:
    """(..., 2) rear-axle positions -> (..., 2) box centres."""
    d = params.rear_axle_to_center_m
    return xy + d * np.stack([np.cos(yaw_rad), np.sin(yaw_rad)], axis=-1)


def rear_axle_to_front(xy: np.ndarray, yaw_rad: np.ndarray, params: VehicleParameters = PACIFICA) -> np.ndarray:
    """(..., 2) rear-axle positions -> (..., 2) front-bumper centres (SUMO's vehicle position)."""
    d = params.front_length_m
    return xy + d * np.stack([np.cos(yaw_rad), np.sin(yaw_rad)], axis=-1)


def front_to_rear_axle(xy: np.ndarray, yaw_rad: np.ndarray, params: VehicleParameters = PACIFICA) -> np.ndarray:
    """(..., 2) front-bumper centres -> (..., 2) rear-axle positions."""
    d = params.front_length_m
    return xy - d * np.stack([np.cos(yaw_rad), np.sin(yaw_rad)], axis=-1)


def sumo_angle_to_yaw(angle_deg: np.ndarray) -> np.ndarray:
    """SUMO angle (degrees clockwise from north) -> yaw (radians counter-clockwise from east), wrapped."""
    return wrap_angle(np.radians(90.0 - np.asarray(angle_deg, dtype=float)))


def yaw_to_sumo_angle(yaw_rad: np.ndarray) -> np.ndarray:
    return np.mod(90.0 - np.degrees(yaw_rad), 360.0)


_TWO_PI = 2.0 * math.pi


def sumo_angle_to_yaw_float(angle_deg: float) -> float:
    """sumo_angle_to_yaw of one float, on floats: numpy's operations in its order (radians as x * (pi / 180), the
    remainder with the divisor's sign), so the same bits (tests/test_vehicle_floats.py) at a tenth of the cost
    of numpy on a scalar (the world converts the ego's angle every step)."""
    return (math.radians(90.0 - angle_deg) + math.pi) % _TWO_PI - math.pi


def yaw_to_sumo_angle_float(yaw_rad: float) -> float:
    """yaw_to_sumo_angle of one float, on floats (the same bits, as sumo_angle_to_yaw_float)."""
    return (90.0 - math.degrees(yaw_rad)) % 360.0


def wrap_angle(a: np.ndarray) -> np.ndarray:
    """Wrap to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi
