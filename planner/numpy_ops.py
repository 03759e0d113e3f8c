"""The numpy engine's elementwise functions and products (planner.numpy_net), float32 throughout.

Each is torch's function to float32 rounding, written for numpy's costs at batch 1: a call costs ~0.5-1 us whatever
its size, a pass over a (1280, 64) array ~15-40 us, and some of numpy's paths are slower than others that compute
the same (a maximum against a scalar, a reduction over a short last axis, a stacked matmul)."""

from __future__ import annotations

import numpy as np

F32 = np.float32

__all__ = ["F32", "mm", "normalise", "relu", "max_points", "sigmoid", "silu", "softplus"]


def softplus(x):  # torch's: beta 1, linear above 20
    return np.where(x > 20.0, x, np.log1p(np.exp(np.minimum(x, 20.0)))).astype(F32, copy=False)


def sigmoid(x):  # the tanh form: no overflow for large |x|
    if not isinstance(x, np.ndarray) or x.ndim == 0:
        return (F32(0.5) * (F32(1.0) + np.tanh(F32(0.5) * x))).astype(F32)
    y = x * F32(0.5)  # the same operations in place: two temporaries fewer
    np.tanh(y, out=y)
    y += F32(1.0)
    y *= F32(0.5)
    return y.astype(F32, copy=False)


_ZEROS = np.zeros(0, F32)


def relu(h):
    """max(h, 0) in place. A large array against zeros of its shape: numpy's maximum against a scalar runs a loop
    ~4x slower (1280 x 64 float32: 68 against 15 us; the same values)."""
    global _ZEROS
    if h.size < 4096:
        return np.maximum(h, 0, out=h)
    if _ZEROS.size < h.size:
        _ZEROS = np.zeros(h.size, F32)
        _ZEROS.flags.writeable = False  # shared by every call: read only
    return np.maximum(h, _ZEROS[:h.size].reshape(h.shape), out=h)


def max_points(h, keepdims: bool = False):
    """h.max(1) of (P, n, d) as a halving tree of elementwise maxima: the same values (a maximum is exact) in about
    half the time of numpy's reduction over the middle axis ((64, 20, 64) float32: 79 against 42 us)."""
    while h.shape[1] > 1:
        half = h.shape[1] // 2
        m = np.maximum(h[:, :half], h[:, half:2 * half])
        if h.shape[1] % 2:
            np.maximum(m[:, :1], h[:, 2 * half:], out=m[:, :1])
        h = m
    return h if keepdims else h[:, 0]


def silu(x):
    return x * sigmoid(x)


def mm(x, w):
    """x (..., k) @ w (k, ...), x's leading axes taken as one: numpy's matmul runs one BLAS call per leading index of
    a stacked operand (the point encoder's 64 polylines x (20, 64) @ (64, 64): 221 us; as one (1280, 64) product: 92
    us; the same to float32 rounding)."""
    if x.ndim > 2 and x.flags.c_contiguous:
        return (x.reshape(-1, x.shape[-1]) @ w).reshape(*x.shape[:-1], *w.shape[1:])
    return x @ w


_MEAN_W: dict = {}


def normalise(x, eps: float):
    """LayerNorm without its scale and shift, over the last axis (biased variance, as torch). The mean and the
    variance as products with a (n,) vector of 1/n: BLAS's dot instead of numpy's reduction over a short last
    axis, and five passes over x instead of nine ((1280, 64) float32: 231 against 142 us; the same to float32
    rounding, ~5e-7 on unit outputs)."""
    n = x.shape[-1]
    w = _MEAN_W.get(n)
    if w is None:
        w = _MEAN_W[n] = np.full(n, 1.0 / n, F32)
    c = x - mm(x, w)[..., None]
    var = mm(c * c, w)
    var += F32(eps)
    c /= np.sqrt(var)[..., None]
    return c
