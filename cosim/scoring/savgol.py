"""Savitzky-Golay filtering as a matrix: ``scipy.signal.savgol_filter(x, window, polyorder, deriv,
delta)`` with its default ``mode='interp'`` equals ``x @ savgol_operator(n, ...)`` along the last axis.

NAVSIM's comfort metrics call SciPy's filter; importing ``scipy.signal`` costs about a second of
every command's start-up, and the filter is linear, so the operator is built here with the same
NumPy steps SciPy takes: least-squares weights at the window's centre (``savgol_coeffs``; an even
window is centred between two samples and its output sits at the later one) for the interior, and a
polynomial fitted over the first / last window, differentiated and evaluated at each edge sample
(``_fit_edges_polyfit``). tests/scoring/test_savgol.py holds it to SciPy to 1e-13.
"""

from __future__ import annotations

from functools import lru_cache
from math import factorial

import numpy as np

__all__ = ["savgol_operator"]


def _polyder(p: np.ndarray, m: int) -> np.ndarray:
    """m-th derivative of the polynomials in the columns of p (highest power first), as np.polyder."""
    n = len(p)
    if m == 0:
        return p
    if n <= m:
        return np.zeros_like(p[:1])
    dp = p[:-m].copy()
    for k in range(m):
        dp *= np.arange(n - k - 1, m - k - 1, -1).reshape(n - m, 1)
    return dp


@lru_cache(maxsize=128)
def savgol_operator(n: int, window: int, polyorder: int, deriv: int = 0, delta: float = 1.0) -> np.ndarray:
    """``(n, n)`` read-only R: filtered = x @ R for signals x of n samples (window <= n)."""
    if not 0 <= polyorder < window <= n:
        raise ValueError(f"Savitzky-Golay needs 0 <= polyorder < window <= n (got {polyorder}, {window}, {n})")
    R = np.zeros((n, n))
    if deriv <= polyorder:
        half, odd = divmod(window, 2)
        pos = half if odd else half - 0.5
        t = np.arange(-pos, window - pos, dtype=float)[::-1]  # convolution order, as savgol_coeffs
        rhs = np.zeros(polyorder + 1)
        rhs[deriv] = factorial(deriv) / delta ** deriv
        w = np.linalg.lstsq(t ** np.arange(polyorder + 1).reshape(-1, 1), rhs, rcond=None)[0]
        out = np.arange(half, n - half)
        R[(out - (window - 1) // 2)[:, None] + np.arange(window), out[:, None]] = w[::-1]
        if half:  # the edges: one polynomial per input sample of the first / last window
            fit = _polyder(np.polyfit(np.arange(window), np.eye(window), polyorder), deriv)
            R[:window, :half] = (np.polyval(fit, np.arange(half).reshape(-1, 1)) / delta ** deriv).T
            R[n - window:, n - half:] = (np.polyval(fit, np.arange(window - half, window).reshape(-1, 1))
                                         / delta ** deriv).T
    R.setflags(write=False)
    return R
