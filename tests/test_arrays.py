"""cosim.arrays: unique and unwrap against numpy's own np.unique and np.unwrap (the calls they stand in for);
row_product against x @ m; fold, xy_bounds and norm_xy against the reductions they stand in for."""

import math

import numpy as np
import pytest

from cosim.arrays import fold, norm_xy, row_product, unique, unwrap, xy_bounds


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



def _unwrap_cases():
    rng = np.random.default_rng(3)
    pi = math.pi
    yield from (rng.uniform(-4, 4, 13), rng.uniform(-20, 20, (15, 13)), np.cumsum(rng.uniform(-3.5, 3.5, (3, 4, 13)), -1),
                np.cumsum(rng.uniform(-0.3, 0.3, (15, 13)), -1),  # no step to correct (the fast path)
                np.array([0.0, pi, 0.0, -pi, 2 * pi, 0.0]), np.array([0.1, 0.1 + pi, 0.1, 0.1 - pi]),  # steps of exactly pi
                np.array([-0.0, -0.0, 0.1, -0.0]), np.array([0.3, -0.0]),  # negative zeros: np.unwrap adds +0.0 after the first
                np.array([1.0]), np.zeros((4, 0)))
    for _ in range(500):  # sums of multiples of pi, some nudged by 1e-9: the boundary cases
        yield np.cumsum(rng.choice([-pi, pi, 0.0, 2 * pi, -2 * pi, 0.1], 12) + rng.normal(0, 1e-9, 12) * rng.integers(0, 2, 12))


def test_unwrap_is_numpys_bits():
    for c in _unwrap_cases():
        want, got = np.unwrap(c, axis=-1), unwrap(c)
        assert got.shape == want.shape and np.array_equal(got.view(np.int64), want.view(np.int64)), c


def test_unwrap_propagates_nan_as_numpy_does():
    for c in (np.array([0.1, np.nan, 0.2, 0.3]), np.array([[0.1, 0.2, np.nan], [0.0, 0.1, 0.2]])):
        assert np.array_equal(unwrap(c), np.unwrap(c, axis=-1), equal_nan=True)


@pytest.mark.parametrize("shape, axis", [((50, 4), -1), ((50, 4), 1), ((6, 5, 3), 1), ((6, 5, 3), 0), ((9, 1), -1),
                                         ((4, 0), 0), ((3, 7, 2), 2)])
def test_fold_is_the_reduction(shape, axis):
    """Every value, NaN included, and the shape of ufunc.reduce over that axis, for the four exact reductions."""
    rng = np.random.default_rng(len(shape) * 10 + axis)
    a = rng.normal(size=shape)
    a[a > 1.2] = np.nan
    for uf in (np.minimum, np.maximum):
        np.testing.assert_array_equal(fold(uf, a, axis), uf.reduce(a, axis=axis))
    b = a > 0.0
    for uf in (np.logical_and, np.logical_or):
        got = fold(uf, b, axis)
        assert got.dtype == bool
        np.testing.assert_array_equal(got, uf.reduce(b, axis=axis))


def test_fold_of_one_slice_is_a_new_array():
    a = np.array([[1.0], [2.0]])
    got = fold(np.minimum, a)
    got[0] = 5.0
    assert a[0, 0] == 1.0


def test_xy_bounds_are_min_and_max():
    rng = np.random.default_rng(3)
    p = rng.normal(size=(5, 8, 4, 2))
    lo, hi = xy_bounds(p)
    np.testing.assert_array_equal(lo, p.reshape(-1, 2).min(axis=0))
    np.testing.assert_array_equal(hi, p.reshape(-1, 2).max(axis=0))
    for axis in (0, 1, 2):
        lo, hi = xy_bounds(p, axis=axis)
        np.testing.assert_array_equal(lo, p.min(axis=axis))
        np.testing.assert_array_equal(hi, p.max(axis=axis))
    p[1, 2, 3, 0] = np.nan  # NaN propagates as in min / max
    lo, hi = xy_bounds(p)
    assert np.isnan(lo[0]) and np.isnan(hi[0]) and lo[1] == p[..., 1].min()


def test_norm_xy_is_numpys_norm_bit_for_bit():
    rng = np.random.default_rng(11)
    v = rng.normal(size=(300, 7, 2)) * 10.0 ** rng.integers(-6, 6, size=(300, 7, 1))
    v[0, 0] = [0.0, -0.0]
    v[1, 1] = [np.nan, 1.0]
    np.testing.assert_array_equal(norm_xy(v), np.linalg.norm(v, axis=-1))
    assert norm_xy(np.array([3.0, 4.0])) == 5.0


@pytest.mark.parametrize("shape", [(5, 40), (300, 40), (2, 200, 41)])  # below and above the transposed path's rows
def test_row_product_is_the_index_ordered_sum(shape):
    """Each output is 0 + x_0 m_0k + x_1 m_1k + ..., added in index order, on both of row_product's paths."""
    rng = np.random.default_rng(shape[0])
    x = rng.normal(size=shape) * 10.0 ** rng.integers(-6, 6, size=shape)
    m = rng.normal(size=(shape[-1], 33))
    want = np.zeros(shape[:-1] + (33,))
    for j in range(shape[-1]):
        want = want + x[..., j, None] * m[j]
    got = row_product(x, m)
    assert got.shape == want.shape
    np.testing.assert_array_equal(got, want)
