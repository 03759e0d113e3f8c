"""Kinematic bicycle model (navsim-metrics §2.4); expected values from the model equations."""

import numpy as np
import pytest

from cosim.control import BicycleConfig, StateIndex as S, make_state, make_states, propagate
from cosim.vehicle import PACIFICA

DT = 0.1
L = PACIFICA.wheel_base_m


def test_config_defaults():
    cfg = BicycleConfig()
    assert cfg.max_steering_angle_rad == pytest.approx(np.pi / 3)
    assert cfg.accel_time_constant_s == 0.2
    assert cfg.steering_angle_time_constant_s == 0.05
    assert cfg.wheel_base_m == 3.089


def test_straight_constant_speed_moves_v_dt_per_step():
    heading = 0.3
    s = make_states([0.0, 5.0], [0.0, -2.0], heading, [10.0, 4.0])
    zeros = np.zeros(2)
    for n in range(1, 6):
        s = propagate(s, zeros, zeros, DT)
        np.testing.assert_allclose(s[:, S.X], [n * 1.0 * np.cos(heading), 5.0 + n * 0.4 * np.cos(heading)], atol=1e-12)
        np.testing.assert_allclose(s[:, S.Y], [n * 1.0 * np.sin(heading), -2.0 + n * 0.4 * np.sin(heading)], atol=1e-12)
    np.testing.assert_allclose(s[:, S.VELOCITY_X], [10.0, 4.0])
    np.testing.assert_allclose(s[:, S.HEADING], heading)


def test_constant_steering_gives_kinematic_yaw_rate():
    v, delta = 8.0, 0.2
    s = make_state(0.0, 0.0, 0.0, v)[None].copy()
    s[:, S.STEERING_ANGLE] = delta
    yaw_rate = v * np.tan(delta) / L
    for n in range(1, 4):
        s = propagate(s, np.zeros(1), np.zeros(1), DT)
        assert s[0, S.STEERING_ANGLE] == pytest.approx(delta)  # zero steering-rate command holds the angle
        assert s[0, S.ANGULAR_VELOCITY] == pytest.approx(yaw_rate)
        assert s[0, S.HEADING] == pytest.approx(n * DT * yaw_rate)
    # Euler uses the old heading: after the first step y is still 0, then grows with sin(heading)
    assert s[0, S.Y] == pytest.approx(v * DT * (np.sin(DT * yaw_rate) + np.sin(2 * DT * yaw_rate)))


def test_first_order_lags_one_step():
    v0 = 5.0
    s = make_state(0.0, 0.0, 0.0, v0)[None]
    out = propagate(s, np.array([2.0]), np.array([1.0]), DT)[0]
    a_lag = 2.0 * DT / (DT + 0.2)  # 0.6667
    delta_lag = (DT * 1.0) * DT / (DT + 0.05)  # 0.0667
    assert out[S.ACCELERATION_X] == pytest.approx(a_lag)
    assert out[S.VELOCITY_X] == pytest.approx(v0 + DT * a_lag)
    assert out[S.STEERING_ANGLE] == pytest.approx(delta_lag)
    assert out[S.STEERING_RATE] == pytest.approx(delta_lag / DT)
    assert out[S.HEADING] == 0.0  # old steering angle (0) drives the heading this step
    assert out[S.X] == pytest.approx(v0 * DT)  # old speed drives the position
    yaw_rate = (v0 + DT * a_lag) * np.tan(delta_lag) / L
    assert out[S.ANGULAR_VELOCITY] == pytest.approx(yaw_rate)
    assert out[S.ANGULAR_ACCELERATION] == pytest.approx(yaw_rate / DT)
    assert out[S.VELOCITY_Y] == 0.0 and out[S.ACCELERATION_Y] == 0.0

    # lag from a non-zero starting acceleration
    s2 = make_state(0.0, 0.0, 0.0, v0, accel_mps2=-3.0)[None]
    out2 = propagate(s2, np.array([1.0]), np.zeros(1), DT)[0]
    assert out2[S.ACCELERATION_X] == pytest.approx(-3.0 + (1.0 + 3.0) / 3.0)


def test_steering_clipped_at_60_degrees():
    s = make_states([0.0, 0.0], [0.0, 0.0], 0.0, 5.0)
    s[:, S.STEERING_ANGLE] = [1.0, -1.0]
    out = propagate(s, np.zeros(2), np.array([10.0, -10.0]), DT)
    np.testing.assert_allclose(out[:, S.STEERING_ANGLE], [np.pi / 3, -np.pi / 3])
    # the reported steering rate is the lagged, unclipped one
    np.testing.assert_allclose(out[:, S.STEERING_RATE], [(2.0 / 3.0) / DT, -(2.0 / 3.0) / DT])


def test_heading_wraps():
    s = make_state(0.0, 0.0, np.pi - 0.01, 10.0)[None].copy()
    s[:, S.STEERING_ANGLE] = 0.3
    out = propagate(s, np.zeros(1), np.zeros(1), DT)
    expected = np.pi - 0.01 + DT * 10.0 * np.tan(0.3) / L - 2 * np.pi
    assert out[0, S.HEADING] == pytest.approx(expected)
    assert -np.pi <= out[0, S.HEADING] < np.pi
