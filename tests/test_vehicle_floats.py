"""The world's per-step angle conversions on floats give numpy's bits (the recorded ego pose, and so every score,
must not depend on which of the two a path takes)."""

import math

import numpy as np

from cosim.vehicle import sumo_angle_to_yaw, sumo_angle_to_yaw_float, yaw_to_sumo_angle, yaw_to_sumo_angle_float

RNG = np.random.default_rng(7)
EDGE_DEG = [0.0, -0.0, 90.0, 180.0, 270.0, 360.0, -90.0, 720.0, 1e-300, -1e-300, 89.99999999999999, 90.00000000000001]
EDGE_RAD = [0.0, -0.0, math.pi, -math.pi, math.pi / 2, -math.pi / 2, 2 * math.pi, 1e-300, -1e-300, 3.141592653589793]


def _bits(a) -> np.ndarray:
    return np.asarray(a, np.float64).view(np.int64)


def test_sumo_angle_to_yaw_on_floats_is_numpys_bits():
    angles = np.concatenate([RNG.uniform(-720.0, 720.0, 50_000), np.arange(-720.0, 720.5, 0.5), EDGE_DEG])
    got = [sumo_angle_to_yaw_float(a) for a in angles.tolist()]
    assert np.array_equal(_bits(got), _bits(sumo_angle_to_yaw(angles)))


def test_yaw_to_sumo_angle_on_floats_is_numpys_bits():
    yaws = np.concatenate([RNG.uniform(-10.0, 10.0, 50_000), np.arange(-7.0, 7.0, 1e-3), EDGE_RAD])
    got = [yaw_to_sumo_angle_float(y) for y in yaws.tolist()]
    assert np.array_equal(_bits(got), _bits(yaw_to_sumo_angle(yaws)))


def test_maths_cos_and_sin_are_numpys_bits_on_yaws():
    """The world turns SUMO's front bumpers into box centres and the tracker steps one ego on Python floats with
    math.cos / math.sin; numpy's arrays must round the same (they do on this platform's libm: were it ever
    otherwise, this fails rather than the rollouts quietly changing)."""
    yaws = np.concatenate([RNG.uniform(-math.pi, math.pi, 200_000), np.linspace(-math.pi, math.pi, 20_001), EDGE_RAD])
    for n in (1, 3, 8, 22, len(yaws)):  # numpy's short and long loops
        y = yaws[:n]
        assert np.array_equal(_bits([math.cos(v) for v in y.tolist()]), _bits(np.cos(y))), n
        assert np.array_equal(_bits([math.sin(v) for v in y.tolist()]), _bits(np.sin(y))), n
