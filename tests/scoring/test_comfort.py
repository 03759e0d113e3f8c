"""C (§4.5), HC (§5.4) and EC (§5.5)."""

import numpy as np
import pytest
from scipy.signal import savgol_filter
from scoring_helpers import const_states

from cosim.control.state import StateIndex as S
from cosim.scoring import ScorerConfig
from cosim.scoring.comfort import comfort_checks, comfort_signals, comfort_v1, extended_comfort, history_comfort

CFG = ScorerConfig()


@pytest.mark.parametrize(
    "accel, expected",
    [(-5.0, 0.0), (-4.1, 0.0), (-1.0, 1.0), (-4.0, 1.0), (2.3, 1.0), (2.5, 0.0), (3.0, 0.0)],
)
def test_constant_longitudinal_acceleration_bounds(accel, expected):
    # A constant signal survives Savitzky-Golay smoothing exactly; bounds are -4.05 < a < 2.40.
    # 25 m/s start so the ego never stops (no jerk from a stop).
    st = const_states(0.0, 0.0, 25.0, accel=accel)
    assert comfort_v1(st[None], CFG)[0] == expected
    # v2 signals of the same states (no yaw: box-centre acceleration = rear-axle acceleration)
    assert comfort_checks(st[None], CFG, "v2")[0].all() == bool(expected)


def test_lateral_acceleration_and_yaw_rate_bounds():
    st = const_states(0.0, 0.0, 10.0)
    st[:, S.ACCELERATION_Y] = 5.0  # |a_lat| < 4.89 fails
    checks = comfort_checks(st[None], CFG, "v1")[0]
    assert not checks[1] and checks[[0, 2, 3, 4, 5]].all()
    st = const_states(0.0, 0.0, 10.0)
    st[:, S.HEADING] = 1.0 * np.arange(41) * 0.1  # 1.0 rad/s > 0.95
    checks = comfort_checks(st[None], CFG, "v1")[0]
    assert not checks[5] and checks[4]
    st[:, S.HEADING] = 0.9 * np.arange(41) * 0.1  # 0.9 rad/s passes; wraps through ±π unwrap fine
    st[:, S.HEADING] = (st[:, S.HEADING] + np.pi) % (2 * np.pi) - np.pi
    assert comfort_checks(st[None], CFG, "v1")[0].all()


def test_history_comfort_uses_history():
    hard = const_states(0.0, 0.0, 25.0, accel=-5.0)
    soft = const_states(0.0, 0.0, 25.0, accel=-1.0)
    history_soft = soft[:14].copy()
    history_hard = hard[:14].copy()
    assert history_comfort(hard[None], None, CFG)[0] == 1.0  # no history: HC = 1 (NAVSIM)
    assert history_comfort(soft[None], history_soft, CFG)[0] == 1.0
    assert history_comfort(hard[None], history_soft, CFG)[0] == 0.0
    assert history_comfort(soft[None], history_hard, CFG)[0] == 0.0  # the human's past can fail HC


def _navsim_style_signals(states: np.ndarray, version: str) -> np.ndarray:
    """Direct per-signal savgol_filter calls following NAVSIM's pdm_comfort_metrics structure."""
    n = states.shape[1]
    dt = float(np.diff(np.arange(n) * 0.1).mean())
    r = lambda x: np.round(x, 8)  # noqa: E731
    ax, ay = states[..., S.ACCELERATION_X], states[..., S.ACCELERATION_Y]
    if version == "v2":
        ax_c = ax + 1.461 * (states[..., S.ANGULAR_VELOCITY] ** 2 + states[..., S.ANGULAR_ACCELERATION])
        lon = r(savgol_filter(ax_c, 8, 2, axis=-1))
        lat = r(savgol_filter(ay, 8, 2, axis=-1))
        jerk_win, lon_jerk_in = min(15, n), ax_c
    else:
        lon = r(savgol_filter(ax, n, 2, axis=-1))
        lat = r(savgol_filter(ay, n, 2, axis=-1))
        jerk_win, lon_jerk_in = n, ax
    mag = r(savgol_filter(np.hypot(ax, ay), 8, 2, axis=-1))
    jerk = r(savgol_filter(mag, jerk_win, 2, deriv=1, delta=dt, axis=-1))
    lon_jerk = r(savgol_filter(r(savgol_filter(lon_jerk_in, 8, 2, axis=-1)), jerk_win, 2, deriv=1, delta=dt, axis=-1))
    h = states[..., S.HEADING]
    h = h - 2 * np.pi * np.concatenate([np.zeros((h.shape[0], 1)), np.cumsum(np.round(np.diff(h) / (2 * np.pi)), 1)], 1)
    yaw_rate = r(savgol_filter(h, 5, 2, deriv=1, delta=dt, axis=-1))
    yaw_acc = r(savgol_filter(h, 5, 3, deriv=2, delta=dt, axis=-1))
    return np.stack([lon, lat, jerk, lon_jerk, yaw_acc, yaw_rate])


@pytest.mark.parametrize("version, n", [("v1", 41), ("v2", 41), ("v2", 55)])
def test_cached_savgol_operators_match_direct_calls(version, n):
    rng = np.random.default_rng(1)
    t = 0.1 * np.arange(n)
    st = np.zeros((3, n, 11))
    for b in range(3):
        st[b, :, S.ACCELERATION_X] = rng.normal() * np.sin(t * rng.uniform(0.5, 3)) + rng.normal(size=n) * 0.3
        st[b, :, S.ACCELERATION_Y] = rng.normal(size=n) * 0.2
        st[b, :, S.HEADING] = np.cumsum(rng.normal(size=n) * 0.05) + 3.0
        st[b, :, S.ANGULAR_VELOCITY] = rng.normal(size=n) * 0.2
        st[b, :, S.ANGULAR_ACCELERATION] = rng.normal(size=n) * 0.5
    np.testing.assert_allclose(comfort_signals(st, CFG, version), _navsim_style_signals(st, version), atol=2e-8)


# ----------------------------------------------------------------------------------------- EC
def _smooth_long(n=46, seed=0):
    rng = np.random.default_rng(seed)
    t = 0.1 * np.arange(n)
    st = np.zeros((n, 11))
    st[:, S.ACCELERATION_X] = 1.0 * np.sin(0.8 * t) + rng.normal(size=n) * 0.05
    st[:, S.HEADING] = 0.1 * np.sin(0.5 * t)
    return st


def test_ec_identical_overlap_is_comfortable():
    # The previous frame's trajectory is the same motion 0.5 s earlier: prev[5:] == now[:-5].
    traj = _smooth_long()
    now, prev = traj[5:46], traj[0:41]
    assert extended_comfort(now[None], prev[None], 5, CFG)[0] == 1.0


def test_ec_diverging_plans_fail():
    traj = _smooth_long()
    now, prev = traj[5:46].copy(), traj[0:41].copy()
    now[:, S.ACCELERATION_X] += 1.0  # RMS of the acceleration-magnitude difference ~1 > 0.7
    assert extended_comfort(now[None], prev[None], 5, CFG)[0] == 0.0
    now = traj[5:46].copy()
    now[:, S.HEADING] += 0.15 * np.arange(41) * 0.1  # yaw-rate RMS difference 0.15 > 0.1
    assert extended_comfort(now[None], prev[None], 5, CFG)[0] == 0.0
