"""cosim.arrays: unique against numpy's own np.unique (the call it stands in for); row_product against x @ m."""

import numpy as np
import pytest

from cosim.arrays import row_product, unique


@pytest.mark.parametrize("n, high", [(0, 1), (1, 5), (2, 1), (7, 3), (300, 40), (5000, 100000)])
def test_equals_numpy_unique(n, high):
    a = np.random.default_rng(n).integers(-high, high, n)
    got = unique(a)
    assert got.dtype == a.dtype
    np.testing.assert_array_equal(got, np.unique(a))


def test_flattens_and_keeps_float_values():
    a = np.array([[3.5, -1.0, 3.5], [0.0, -0.0, 2.25]])
    np.testing.assert_array_equal(unique(a), np.unique(a))
    np.testing.assert_array_equal(unique([4, 4, 1]), [1, 4])


@pytest.mark.parametrize("n, k", [(40, 40), (41, 82)])  # the velocity fit's and the yaw filters' operators
def test_row_product_is_the_matmul_and_each_row_its_own(n, k):
    """x @ m to rounding, and a row's bits are the same whatever it is batched with (one row alone, any slice)."""
    rng = np.random.default_rng(k)
    x, m = rng.normal(size=(70, n)), rng.normal(size=(n, k))
    full = row_product(x, m)
    np.testing.assert_allclose(full, x @ m, rtol=1e-12, atol=1e-12)
    for i0, i1 in ((0, 1), (5, 6), (3, 5), (0, 17), (20, 70)):
        np.testing.assert_array_equal(row_product(x[i0:i1], m), full[i0:i1])
    np.testing.assert_array_equal(row_product(x[7], m), full[7])  # a single signal (n,)

