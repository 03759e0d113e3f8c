"""cosim.arrays.unique against numpy's own np.unique (the call it stands in for)."""

import numpy as np
import pytest

from cosim.arrays import unique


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
