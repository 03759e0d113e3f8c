"""The Savitzky-Golay operator equals SciPy's savgol_filter (the filter NAVSIM's comfort metrics call)
for every window, order, derivative and length the scorer can meet, odd and even windows alike."""

import numpy as np
import pytest
from scipy.signal import savgol_filter

from cosim.scoring.savgol import savgol_operator

CASES = [(n, w, p, d) for w in (2, 3, 4, 5, 6, 7, 8, 9, 15, 16, 40, 41) for n in (w, w + 1, w + 2, 41)
         if n >= w for p in range(min(w, 4)) for d in range(3)]


@pytest.mark.parametrize("n,window,polyorder,deriv", CASES)
def test_operator_equals_scipy_savgol_filter(n, window, polyorder, deriv):
    delta = 0.1 if deriv else 1.0
    ref = savgol_filter(np.eye(n), window, polyorder, deriv=deriv, delta=delta, axis=-1)
    assert np.abs(savgol_operator(n, window, polyorder, deriv, delta) - ref).max() <= 1e-13 * max(1.0, np.abs(ref).max())


def test_filtering_a_signal_matches_scipy():
    x = np.random.default_rng(0).normal(size=(3, 40)).cumsum(axis=1)
    for w, p, d in ((8, 2, 0), (15, 2, 1), (5, 3, 2), (40, 2, 1)):
        ref = savgol_filter(x, w, p, deriv=d, delta=0.1, axis=-1)
        assert np.allclose(x @ savgol_operator(40, w, p, d, 0.1 if d else 1.0), ref, rtol=0, atol=1e-11)


def test_bad_window_is_refused():
    with pytest.raises(ValueError):
        savgol_operator(5, 3, 3)
    with pytest.raises(ValueError):
        savgol_operator(4, 5, 2)
