"""The numpy engine's elementwise functions and products (planner.numpy_ops) against numpy's own."""

from __future__ import annotations

import numpy as np
import pytest

from planner.numpy_ops import max_points, mm, normalise, relu


@pytest.mark.parametrize("n", [1, 2, 3, 5, 7, 20])
def test_the_point_maxima_and_relu_are_numpys(n):
    """The halving tree over a polyline's points and the in-place ReLU (against zeros where the array is large)
    give numpy's own max over the axis and maximum with 0, bit for bit, whatever the number of points."""
    rng = np.random.default_rng(n)
    h = rng.standard_normal((64, n, 64)).astype(np.float32)
    assert np.array_equal(max_points(h), h.max(1))
    assert np.array_equal(max_points(h, keepdims=True), h.max(1, keepdims=True))
    for shape in [(3, 5), (1280, 64)]:  # below and above the size that takes the zeros
        x = rng.standard_normal(shape).astype(np.float32)
        assert np.array_equal(relu(x.copy()), np.maximum(x, 0))


def test_stacked_products_and_layer_norm_are_numpys_to_float32_rounding():
    """mm takes a stacked operand's leading axes as one product (the values of numpy's matmul to float32 rounding,
    a non-contiguous operand as it is); normalise is LayerNorm without its scale and shift."""
    rng = np.random.default_rng(0)
    x = rng.standard_normal((64, 20, 64)).astype(np.float32)
    w = rng.standard_normal((64, 32)).astype(np.float32)
    assert mm(x, w).shape == (64, 20, 32)
    assert np.allclose(mm(x, w), x @ w, rtol=1e-5, atol=1e-5)
    view = x[:, ::2]  # not contiguous: numpy's own product
    assert np.array_equal(mm(view, w), view @ w)
    y = 3.0 * x + 1.0
    ref = (y - y.mean(-1, keepdims=True)) / np.sqrt(y.var(-1, keepdims=True) + 1e-5)
    assert np.allclose(normalise(y, 1e-5), ref, rtol=1e-4, atol=1e-5)
