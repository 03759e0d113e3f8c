"""The one-ego controller on floats (cosim.control.single) is bit-identical to the batched tracker."""

import numpy as np
import pytest

from cosim.control import fit_reference_profiles, lqr_control, make_state, plan_to_reference, propagate
from cosim.control.single import SingleTracker


def _plan(rng, st, v, curv, noise):
    t = 0.5 * np.arange(1, 9)
    hd = st[2] + curv * v * t
    xs = st[0] + np.cumsum(v * 0.5 * np.cos(hd))
    ys = st[1] + np.cumsum(v * 0.5 * np.sin(hd))
    return np.stack([xs, ys, hd], 1) + rng.normal(0, noise, (8, 3)) * [1, 1, 0.02]


@pytest.mark.parametrize("chunk", [1, 5])
@pytest.mark.parametrize("case", ["curves", "stopping", "standstill"])
def test_single_tracker_is_bit_identical_to_the_batched_tracker(case, chunk):
    rng = np.random.default_rng({"curves": 0, "stopping": 1, "standstill": 2}[case])
    for _ in range(60):
        v0 = {"curves": rng.uniform(2, 15), "stopping": rng.uniform(0.1, 0.4), "standstill": 0.0}[case]
        st = make_state(rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-3, 3), v0, rng.uniform(-2, 2))
        st[7] = rng.uniform(-0.3, 0.3)  # steering angle
        v = {"curves": rng.uniform(0, 15), "stopping": 0.2, "standstill": rng.uniform(0, 0.4)}[case]
        poses = _plan(rng, st, v, rng.uniform(-0.05, 0.05), 0.2 if case == "curves" else 0.0)
        ref = plan_to_reference(st, poses, 0.5, 4.0, 0.1)[None]
        prof = fit_reference_profiles(ref, 0.1)
        tracker = SingleTracker(ref[0], prof, chunk_steps=chunk)
        a = b = st.copy()
        # in order, but with a step skipped and one repeated (a state it made, asked at another step than the
        # one it computed ahead), and past the reference's end (its last step again, as the rollout asks)
        for k in list(range(0, 13)) + [14, 14, 15, 16] + list(range(16, 43)):
            k = min(k, ref.shape[1] - 2)
            if k % 9 == 8:  # a state it did not make (a nudged copy): read from the array, not its carried floats
                a = a.copy()
                a[:3] += rng.normal(0, 0.3, 3)
                b = a.copy()
            acc, sr = lqr_control(a[None], ref, prof, k)
            a = propagate(a[None], acc, sr, 0.1)[0]
            b = tracker.step(b, k, 0.1)
            np.testing.assert_array_equal(b, a)


def test_the_state_it_returns_is_read_only():
    """The tracker carries the floats of the state it returned on to the next step, so that array must not
    change behind it (a planner writing into its observation's ego state)."""
    st = make_state(0.0, 0.0, 0.0, 5.0, 0.0)
    ref = plan_to_reference(st, _plan(np.random.default_rng(3), st, 5.0, 0.01, 0.0), 0.5, 4.0, 0.1)[None]
    out = SingleTracker(ref[0], fit_reference_profiles(ref, 0.1)).step(st, 0, 0.1)
    with pytest.raises(ValueError):
        out[0] = 1.0
