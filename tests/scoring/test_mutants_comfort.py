"""Comfort limits and EC details a user relies on, with expected values worked out by hand (§4.5, §5.5).

Hand rules used below (NAVSIM calls scipy's Savitzky-Golay filter, 0.1 s samples):
* an odd-window polyorder-2 fit reproduces a quadratic exactly; the v1 jerk is the slope of the
  least-squares quadratic over the whole 41 samples;
* the 5-point second-derivative filter (polyorder 2 or 3, symmetric window) has coefficients
  (2, -1, -2, -1, 2) / (7 dt²); at the first two samples of a signal (``interp`` edges) polyorder 3
  gives the exact second derivative of a cubic through the first 5 samples, polyorder 2 the constant
  second derivative of the quadratic fit, which for a cubic equals the exact value at the 3rd sample.
"""

import numpy as np
import pytest

from cosim.control.state import StateIndex as S
from cosim.scoring import ScorerConfig
from cosim.scoring.comfort import CHECK_NAMES, comfort_checks, comfort_v1, extended_comfort

CFG = ScorerConfig()
T = 0.1 * np.arange(41)


def _checks(states: np.ndarray, version: str) -> dict[str, bool]:
    return dict(zip(CHECK_NAMES, comfort_checks(states[None], CFG, version)[0].tolist()))


# ------------------------------------------------------------------- (a) lon jerk limit 4.13 m/s³
def _parabolic_accel(peak_jerk: float) -> np.ndarray:
    """a_x(t) = c (t - 2)² - 2c with c = peak/4 over 0..4 s: jerk 2c (t - 2), |jerk| = peak at both ends;
    a_x stays in [-peak/2, peak/2] (inside -4.05 < a < 2.40 for peak < 4.8)."""
    c = peak_jerk / 4.0
    st = np.zeros((41, 11))
    st[:, S.ACCELERATION_X] = c * (T - 2.0) ** 2 - 2.0 * c
    return st


@pytest.mark.parametrize("peak, lon_jerk_ok", [(3.9, True), (4.3, False)])
def test_longitudinal_jerk_limit_is_4_13(peak, lon_jerk_ok):
    # v1 jerk = slope of the quadratic fit of the 8-sample smoothed a_x. The even window's half-sample
    # shift moves that slope by at most 2.5 % (2c·2.05 at t = 4 instead of 2c·2): 3.9 -> <= 4.0 < 4.13,
    # 4.3 -> in [4.19, 4.41], between NAVSIM's 4.13 and any looser limit such as 5.0.
    st = _parabolic_accel(peak)
    checks = _checks(st, "v1")
    assert checks.pop("lon_jerk") is lon_jerk_ok
    assert all(checks.values()), checks  # accelerations, jerk magnitude (8.37), yaw: all fine
    assert comfort_v1(st[None], CFG)[0] == float(lon_jerk_ok)


# --------------------------------------------------------------- (b) yaw acceleration limit 1.93
def _yaw_ramp(alpha: float) -> np.ndarray:
    """Heading of a turn-in: yaw rate 0 until t = 1.0 s, rising at alpha rad/s² to 0.4·alpha at
    t = 1.4 s, then constant."""
    u = (T - 1.0) / 0.1
    h = np.where(u <= 0, 0.0, np.where(u <= 4, 0.5 * u**2, 8.0 + 4.0 * (u - 4))) * alpha * 0.01
    st = np.zeros((41, 11))
    st[:, S.HEADING] = h
    return st


@pytest.mark.parametrize("alpha, yaw_accel_ok", [(1.8, True), (2.2, False)])
def test_yaw_acceleration_limit_is_1_93(alpha, yaw_accel_ok):
    # By hand with (2,-1,-2,-1,2)/7: around the ramp the filtered yaw acceleration is
    # alpha·(1/7, 1/2, 6/7, 1, 6/7, 1/2, 1/7), 0 elsewhere: its peak is exactly alpha (at t = 1.2 s).
    # The yaw rate peaks at 0.4·alpha <= 0.88 < 0.95.
    st = _yaw_ramp(alpha)
    for version in ("v1", "v2"):
        checks = _checks(st, version)
        assert checks.pop("yaw_accel") is yaw_accel_ok, version
        assert all(checks.values()), (version, checks)
    assert comfort_v1(st[None], CFG)[0] == float(yaw_accel_ok)


# ------------------------------------------------------------------- (c) EC overlap alignment
def test_ec_sticking_to_the_previous_plan_is_comfortable_even_in_a_slalom():
    # The previous frame (0.5 s earlier) planned exactly the motion the current frame plans: a slalom
    # (heading 0.1 sin 4t, a_x = sin 2t). Over the overlap now[0:36] and prev[5:41] are the same states,
    # so every feature difference is 0 and EC = 1. Comparing samples one step apart instead would see
    # about 0.1 s x the yaw jerk (0.1·0.1·4³ = 0.64 rad/s² amplitude) >> 0.1.
    n = 46
    t = 0.1 * np.arange(n)
    traj = np.zeros((n, 11))
    traj[:, S.HEADING] = 0.1 * np.sin(4.0 * t)
    traj[:, S.ACCELERATION_X] = np.sin(2.0 * t)
    now, prev = traj[5:46], traj[0:41]
    assert extended_comfort(now[None], prev[None], 5, CFG)[0] == 1.0
    # and the other way round: the previous plan is the same slalom but 0.1 s off in phase -> EC 0
    off = traj[1:42]
    assert extended_comfort(now[None], off[None], 5, CFG)[0] == 0.0


# ------------------------------------------------------ (d) EC yaw acceleration uses polyorder 2
def test_ec_yaw_acceleration_uses_savgol_polyorder_2():
    # The current plan's heading differs from the previous plan's over the overlap by a small easing
    # d(t) = c (0.4 - t)³ for t < 0.4 s (0 after; C² at 0.4). With c = 0.25, by hand (module docstring):
    #   polyorder 2: d'' at samples 0..5 = c·(1.2, 1.2, 1.2, 0.6286, 0.2143, 0.0286), 0 after
    #                -> RMS over the 36 overlap samples = c·sqrt(4.7618/36) = 0.0909 <= 0.1 -> EC 1;
    #   polyorder 3 (HC's): samples 0, 1 become 2.4c, 1.8c -> RMS = c·sqrt(10.8818/36) = 0.137 -> EC 0.
    # Yaw rate RMS difference ~0.02, accelerations identical.
    c = 0.25
    prev = np.zeros((41, 11))
    now = np.zeros((41, 11))
    t = T[:36]
    now[:36, S.HEADING] = np.where(t < 0.4, c * (0.4 - t) ** 3, 0.0)
    assert extended_comfort(now[None], prev[None], 5, CFG)[0] == 1.0
    assert extended_comfort(now[None], prev[None], 5, ScorerConfig(ec_yaw_accel_polyorder=3))[0] == 0.0
