"""Comfort metrics: C (v1.1, §4.5), HC (v2, §5.4) and EC (two-frame extended comfort, §5.5).

Signals are derived as NAVSIM derives them, with ``scipy.signal.savgol_filter`` (default
``mode='interp'``, even windows as SciPy handles them). Savitzky-Golay filtering is linear, so each
(n, window, polyorder, deriv, delta) filter is one cached matrix (cosim.scoring.savgol, built with
SciPy's own steps without importing SciPy); a batch of signals is then filtered with one matrix
product. The result equals calling ``savgol_filter`` per signal up to floating-point summation
order (~1e-14), before the 8-decimal rounding NAVSIM applies.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from cosim.arrays import row_product
from cosim.control.state import StateIndex as S
from cosim.scoring.config import ScorerConfig
from cosim.scoring.savgol import savgol_operator

__all__ = ["CHECK_NAMES", "comfort_checks", "comfort_signals", "comfort_v1", "extended_comfort", "history_comfort",
           "history_comfort_groups"]

CHECK_NAMES = ("lon_accel", "lat_accel", "jerk", "lon_jerk", "yaw_accel", "yaw_rate")


def _sg_operator(n: int, window: int, polyorder: int, deriv: int, delta: float) -> np.ndarray:
    """``(n, n)`` R with ``savgol_filter(x, ...) == x @ R`` along the last axis."""
    return savgol_operator(n, min(window, n), polyorder, deriv, delta)


def _sg(x: np.ndarray, window: int, polyorder: int, deriv: int = 0, delta: float = 1.0) -> np.ndarray:
    n = x.shape[-1]
    return row_product(x, _sg_operator(n, min(window, n), polyorder, deriv, float(delta) if deriv else 1.0))


@lru_cache(maxsize=64)
def _delta_s(n: int, dt_s: float) -> float:
    """NAVSIM ``_approximate_derivatives``: mean spacing of ``arange(n) * dt``."""
    return float(np.diff(np.arange(n, dtype=np.float64) * dt_s).mean())


def _phase_unwrap(h: np.ndarray) -> np.ndarray:
    """nuPlan ``_phase_unwrap``: subtract 2π·cumsum(round(Δh / 2π))."""
    adj = np.zeros_like(h)
    adj[..., 1:] = np.cumsum(np.round(np.diff(h, axis=-1) / (2.0 * np.pi)), axis=-1)
    return h - 2.0 * np.pi * adj


@lru_cache(maxsize=32)
def _yaw_operator(n: int, window: int, polyorder_rate: int, polyorder_accel: int, delta: float) -> np.ndarray:
    """``(n, 2n)``: [first derivative | second derivative] operators side by side."""
    r = np.concatenate(
        [
            _sg_operator(n, min(window, n), polyorder_rate, 1, delta),
            _sg_operator(n, min(window, n), polyorder_accel, 2, delta),
        ],
        axis=1,
    )
    r.setflags(write=False)
    return r


def _yaw_signals(states: np.ndarray, cfg: ScorerConfig, accel_polyorder: int) -> tuple[np.ndarray, np.ndarray]:
    """(yaw rate, yaw acceleration) ``(B, n)`` each, rounded; windows 5 regardless of n."""
    n = states.shape[1]
    op = _yaw_operator(n, cfg.sg_yaw_window, cfg.sg_polyorder, accel_polyorder, _delta_s(n, cfg.dt_s))
    y = np.round(row_product(_phase_unwrap(states[..., S.HEADING]), op), cfg.comfort_round_decimals)
    return y[:, :n], y[:, n:]


def _bounds(cfg: ScorerConfig) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) ``(6, 1, 1)`` strict bounds in :data:`CHECK_NAMES` order."""
    hi = np.array(
        [
            cfg.comfort_max_lon_accel_mps2,
            cfg.comfort_max_abs_lat_accel_mps2,
            cfg.comfort_max_abs_jerk_mps3,
            cfg.comfort_max_abs_lon_jerk_mps3,
            cfg.comfort_max_abs_yaw_accel_radps2,
            cfg.comfort_max_abs_yaw_rate_radps,
        ]
    )
    lo = -hi
    lo[0] = cfg.comfort_min_lon_accel_mps2
    return lo[:, None, None], hi[:, None, None]


def comfort_signals(states: np.ndarray, cfg: ScorerConfig, version: str = "v2") -> np.ndarray:
    """The six rounded comfort signals ``(6, B, n)`` in :data:`CHECK_NAMES` order.

    ``version="v1"``: rear-axle accelerations, acc smoothing and jerk derivative windows = n.
    ``version="v2"``: box-centre lon acceleration a_x + d·(ω² + α) (lat unchanged), windows 8 and
    min(15, n). Jerk magnitude is hypot(rear-axle ax, ay) in both; the jerks differentiate the
    8-sample smoothed (rounded) accelerations. Samples are assumed 0.1 s apart.
    """
    b, n = states.shape[:2]
    dec = cfg.comfort_round_decimals
    delta = _delta_s(n, cfg.dt_s)
    po = cfg.sg_polyorder
    ax, ay = states[..., S.ACCELERATION_X], states[..., S.ACCELERATION_Y]
    mag = np.hypot(ax, ay)
    if version == "v1":
        acc = np.round(_sg(np.concatenate([ax, ay]), n, po), dec)
        smooth = np.round(_sg(np.concatenate([mag, ax]), cfg.sg_accel_window, po), dec)
        jerks = np.round(_sg(smooth, n, po, 1, delta), dec)
    elif version == "v2":
        d = cfg.ego_rear_axle_to_center_m
        lon = ax + d * (states[..., S.ANGULAR_VELOCITY] ** 2 + states[..., S.ANGULAR_ACCELERATION])
        sm = np.round(_sg(np.concatenate([lon, ay, mag]), cfg.sg_accel_window, po), dec)
        acc = sm[: 2 * b]
        jerks = np.round(_sg(np.concatenate([sm[2 * b :], sm[:b]]), cfg.sg_v2_jerk_window, po, 1, delta), dec)
    else:
        raise ValueError(f"unknown comfort version {version!r}")
    yaw_rate, yaw_acc = _yaw_signals(states, cfg, cfg.sg_yaw_accel_polyorder)
    return np.stack([acc[:b], acc[b:], jerks[:b], jerks[b:], yaw_acc, yaw_rate])


def comfort_checks(states: np.ndarray, cfg: ScorerConfig, version: str = "v2") -> np.ndarray:
    """The six nuPlan comfort checks ``(B, 6)`` bool (:data:`CHECK_NAMES` order): every sample
    strictly inside its bounds (see :func:`comfort_signals`)."""
    sig = comfort_signals(states, cfg, version)
    lo, hi = _bounds(cfg)
    return ((sig > lo) & (sig < hi)).all(axis=-1).T


def comfort_v1(states: np.ndarray, cfg: ScorerConfig) -> np.ndarray:
    """C (v1.1): ``(B, 41, 11)`` -> ``(B,)`` 1.0 iff all six checks pass."""
    return comfort_checks(states, cfg, "v1").all(axis=1).astype(np.float64)


def history_comfort(states: np.ndarray, history: np.ndarray | None, cfg: ScorerConfig) -> np.ndarray:
    """HC (v2): comfort of ``history (H, 11)`` (oldest first, 0.1 s apart, ending before t = 0)
    followed by the simulated ``states (B, 41, 11)``; 1 for every proposal when history is None."""
    b = states.shape[0]
    if history is None:
        return np.ones(b)
    hist = np.broadcast_to(np.asarray(history, dtype=np.float64), (b,) + np.shape(history))
    padded = np.concatenate([hist, states], axis=1)
    return comfort_checks(padded, cfg, "v2").all(axis=1).astype(np.float64)


def history_comfort_groups(states: np.ndarray, histories: list, cfg: ScorerConfig) -> np.ndarray:
    """HC of G equal consecutive groups of proposals ``states (G·B, 41, 11)``, group g after
    ``histories[g]`` (None: 1); the groups with equally long histories in one pass."""
    n_b = states.shape[0]
    per_group = n_b // len(histories)
    out = np.ones(n_b)
    by_len: dict[int, list[int]] = {}
    for g, h in enumerate(histories):
        if h is not None:
            by_len.setdefault(len(h), []).append(g)
    for gs in by_len.values():
        rows = (np.array(gs)[:, None] * per_group + np.arange(per_group)).ravel()
        hist = np.repeat(np.stack([np.asarray(histories[g], dtype=np.float64) for g in gs]), per_group, axis=0)
        out[rows] = comfort_checks(np.concatenate([hist, states[rows]], axis=1), cfg, "v2").all(axis=1)
    return out


def _ec_features(states: np.ndarray, cfg: ScorerConfig) -> np.ndarray:
    """``(B, n, 11)`` -> ``(4, B, n)``: acc magnitude, jerk, yaw rate, yaw acceleration."""
    n = states.shape[1]
    dec = cfg.comfort_round_decimals
    mag = np.hypot(states[..., S.ACCELERATION_X], states[..., S.ACCELERATION_Y])
    acc = np.round(_sg(mag, cfg.sg_accel_window, cfg.sg_polyorder), dec)
    jerk = np.round(_sg(acc, cfg.sg_v2_jerk_window, cfg.sg_polyorder, 1, _delta_s(n, cfg.dt_s)), dec)
    rate, yacc = _yaw_signals(states, cfg, cfg.ec_yaw_accel_polyorder)
    return np.stack([acc, jerk, rate, yacc])


def extended_comfort(
    states_now: np.ndarray, states_prev: np.ndarray, offset_steps: int, cfg: ScorerConfig
) -> np.ndarray:
    """EC: ``(B, 41, 11)`` current and previous-frame simulations, frames ``offset_steps`` apart
    (5 for 0.5 s) -> ``(B,)`` 1.0 iff all RMS feature differences over the overlap are <= limits.

    The overlap is now[: 41 - k] vs prev[k :] (same absolute times; features per trajectory).
    """
    k = int(offset_steps)
    if not 0 < k < states_now.shape[1]:
        raise ValueError(f"offset_steps must be in 1..{states_now.shape[1] - 1}, got {k}")
    f_now = _ec_features(states_now[:, :-k], cfg)
    f_prev = _ec_features(states_prev[:, k:], cfg)
    rms = np.sqrt(np.mean((f_now - f_prev) ** 2, axis=-1))  # (4, B)
    lim = np.array(
        [
            cfg.ec_max_rms_accel_mps2,
            cfg.ec_max_rms_jerk_mps3,
            cfg.ec_max_rms_yaw_rate_radps,
            cfg.ec_max_rms_yaw_accel_radps2,
        ]
    )
    return (rms <= lim[:, None]).all(axis=0).astype(np.float64)
