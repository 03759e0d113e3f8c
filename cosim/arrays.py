"""Array helpers the hot paths share.

``unique`` is ``np.unique(a)`` for the plain call (sorted distinct values, flattened). NumPy 2.4 answers
that call from a hash table that is 3-9x slower than sorting on the 200-5,000-element index arrays the
scorer and the planner's checks deduplicate (44 vs 15 us, 1.2 ms vs 0.14 ms), and its first call imports
``numpy.ma`` (35-50 ms of every process's start-up).

``row_product`` is ``x @ m`` with every row's bits its own, whatever it is batched with: BLAS picks its kernel
(gemv for one row, the packing for a transposed operand) and with it the rounding by the batch's shape, so a
trajectory scored with others could differ in the last bits from the same trajectory scored alone. With it
the scoring gives the same bits however a rollout's frames are cut into batches (tests/test_arrays.py,
tests/evaluation/test_rollout_scores.py).

``unwrap`` is ``np.unwrap(p, axis=-1)`` for float arrays: its operations in its order, without the generic set-up
that made it ~60 us on a plan's 13 headings (every plan resampled for tracking unwraps its headings).

``fold`` and ``xy_bounds`` are reductions over a short axis (a box's 4 corners, a point's 2 coordinates, a box row's
5 numbers): NumPy calls its inner loop once per output element there, so ``a.all(axis=-1)`` on (150,000, 4) bools
took 4.3 ms and ``p.min(axis=0)`` on (150,000, 2) points 6.6 ms, against 16 us and 0.16 ms for the same values from
elementwise calls on the axis's slices or from a 1-D reduction of each column (measured). Min, max, and, or are exact:
the same values in any order (NaN propagates through both). ``norm_xy`` is ``np.linalg.norm(v, axis=-1)`` of 2-vectors
for the same reason (its sum of two squares is a reduction over a length-2 axis): the same bits.
"""

from __future__ import annotations

import numpy as np

__all__ = ["fold", "norm_xy", "row_product", "unique", "unwrap", "xy_bounds"]


def unique(a) -> np.ndarray:
    """Sorted distinct values of ``a`` (any shape, flattened); NaNs, if any, are each kept."""
    s = np.sort(np.asarray(a), axis=None)
    if s.size < 2:
        return s
    keep = np.empty(s.shape, bool)
    keep[0] = True
    np.not_equal(s[1:], s[:-1], out=keep[1:])
    return s[keep]


ROW_PRODUCT_TRANSPOSED_ROWS = 256  # from this many rows the product runs on x transposed (below, the copy costs more)


def row_product(x: np.ndarray, m: np.ndarray) -> np.ndarray:
    """``x @ m`` for ``x (..., n)`` and ``m (n, k)``, each output a plain sum over n in index order (einsum):
    independent of the other rows (~10x BLAS's time on 240 rows of 40; a few us on the scorer's batches).

    Many rows (the EP reference's 960 proposals) run on x transposed: einsum's inner loop then runs along the rows
    (one call per (n, k) pair, not per (row, n) pair), the same sums in the same order (-35 % on 960 rows of 40)."""
    x = np.asarray(x)
    rows = x.size // max(x.shape[-1], 1) if x.ndim else 0
    if x.ndim < 2 or rows < ROW_PRODUCT_TRANSPOSED_ROWS:
        return np.einsum("...j,jk->...k", x, m)
    xt = np.ascontiguousarray(x.reshape(rows, x.shape[-1]).T)  # (n, rows)
    return np.einsum("jk,jr->kr", m, xt).T.reshape(*x.shape[:-1], m.shape[1])


_PI, _TWO_PI = np.pi, 2 * np.pi  # np.unwrap's period (2 pi), its half and its discontinuity (pi)


def unwrap(p: np.ndarray) -> np.ndarray:
    """np.unwrap(p, axis=-1) of a float array (the same bits): steps larger than pi corrected by multiples of 2 pi,
    a step of exactly +pi kept, -pi kept."""
    p = np.asarray(p, dtype=np.float64)
    dd = p[..., 1:] - p[..., :-1]
    up = p.copy()
    small = np.abs(dd) < _PI  # steps np.unwrap leaves alone (NaN is not one)
    if small.all():  # nothing to correct (a plan's usual headings): np.unwrap adds a cumsum of zeros
        up[..., 1:] += 0.0
        return up
    ddmod = np.mod(dd + _PI, _TWO_PI) - _PI
    ddmod[(ddmod == -_PI) & (dd > 0)] = _PI
    ph_correct = ddmod - dd
    ph_correct[small] = 0.0
    up[..., 1:] = p[..., 1:] + ph_correct.cumsum(-1)
    return up


def fold(ufunc: np.ufunc, a: np.ndarray, axis: int = -1) -> np.ndarray:
    """``ufunc.reduce(a, axis)`` for a short axis (2-8 entries) as elementwise calls on its slices, for the exact
    reductions (np.minimum, np.maximum, np.logical_and, np.logical_or): the same values, without NumPy's per-output
    inner-loop call."""
    a = np.asarray(a)
    n = a.shape[axis]
    if n == 0:
        return ufunc.reduce(a, axis=axis)
    lead = (slice(None),) * (axis % a.ndim)
    part = [a[lead + (j,)] for j in range(n)]  # views
    if n == 1:
        return ufunc(part[0], part[0])  # x op x is x for these ufuncs; a new array, as reduce gives
    out = ufunc(part[0], part[1])
    for p in part[2:]:
        ufunc(out, p, out=out)
    return out


def xy_bounds(points: np.ndarray, axis: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi) of ``(..., 2)`` points: over every point ((2,) each) or along one leading ``axis`` ((..., 2) each, that
    axis gone). The same values as ``points.min(axis)``, ``points.max(axis)`` (NaN propagates), from each coordinate's
    own reduction."""
    p = np.asarray(points)
    if axis is None:
        flat = p.reshape(-1, 2)
        x, y = flat[:, 0], flat[:, 1]
        return np.array([x.min(), y.min()]), np.array([x.max(), y.max()])
    x, y = p[..., 0], p[..., 1]
    return np.stack([x.min(axis=axis), y.min(axis=axis)], -1), np.stack([x.max(axis=axis), y.max(axis=axis)], -1)


def norm_xy(v: np.ndarray) -> np.ndarray:
    """``(..., 2)`` -> ``(...)`` Euclidean lengths: np.linalg.norm(v, axis=-1)'s bits (the square root of x^2 + y^2, the
    reduction's own sum of two terms), without its per-vector reduction."""
    v = np.asarray(v, dtype=np.float64)
    x, y = v[..., 0], v[..., 1]
    return np.sqrt(x * x + y * y)
