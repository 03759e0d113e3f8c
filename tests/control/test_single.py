"""The one-ego controller on floats (cosim.control.single) is bit-identical to the batched tracker."""

import numpy as np
import pytest

from cosim.control import fit_reference_profiles, lqr_control, make_state, plan_to_reference, propagate
from cosim.control.lqr import TrackingReference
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


def _proposals(rng, n=9):
    st = make_state(rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-3, 3), rng.uniform(2, 12), 0.5)
    plans = [_plan(rng, st, rng.uniform(0, 14), rng.uniform(-0.05, 0.05), 0.1) for _ in range(n)]
    plans[1][:] = plans[1][0]  # a standing plan
    return st, np.stack([plan_to_reference(st, p, 0.5, 4.0, 0.1) for p in plans])


def test_a_plan_the_planner_tracked_is_tracked_with_its_share(monkeypatch):
    # the rollout's tracker of a plan the planner had just tracked among its proposals (simulate, a small batch)
    # takes that proposal's share and fits nothing; its states are the batch's, bit for bit
    from cosim.control import simulate as sim_fn
    import cosim.control.single as single
    import sys

    sim = sys.modules["cosim.control.simulate"]
    monkeypatch.setattr(sim, "_RECENT", sim.deque(maxlen=4))
    fits = []
    real = single.fit_reference_profiles
    monkeypatch.setattr(single, "fit_reference_profiles", lambda r, d, c: fits.append(r.shape[0]) or real(r, d, c))
    st, refs = _proposals(np.random.default_rng(21))
    states = sim_fn(refs, st, 0.1)
    h = sys.modules["cosim.control.simulate"].bicycle_step_s(0.1)  # the bicycle step simulate takes (NAVSIM's)
    for j in range(len(refs)):
        found = SingleTracker.for_plan(refs[j], 0.1, chunk_steps=5)
        a = st
        for k in range(refs.shape[1] - 1):
            a = found.step(a, k, h)
            np.testing.assert_array_equal(a, states[j, k + 1])
    for j in range(len(refs)):  # at the rollout's step, as the tracker fitted on its own
        found = SingleTracker.for_plan(refs[j], 0.1, chunk_steps=5)
        own = SingleTracker(refs[j], real(refs[j:j + 1], 0.1))
        a = b = st
        for k in range(refs.shape[1] - 1):
            a, b = found.step(a, k, 0.1), own.step(b, k, 0.1)
            np.testing.assert_array_equal(a, b)
    assert fits == []
    # another reference (one bit off), another step, another config, a large batch (not kept): fitted
    from cosim.control import LQRConfig

    off = refs[3].copy()
    off[9, 1] = np.nextafter(off[9, 1], np.inf)
    SingleTracker.for_plan(off, 0.1)
    SingleTracker.for_plan(refs[3], 0.05)
    SingleTracker.for_plan(refs[3], 0.1, LQRConfig(jerk_penalty=1e-3))
    sim._RECENT.clear()
    sim_fn(np.concatenate([refs] * 2), st, 0.1)
    SingleTracker.for_plan(refs[3], 0.1)
    assert fits == [1, 1, 1, 1]


def test_a_plan_tracked_alone_has_its_share_in_a_batch():
    # the share a batch prepares for a proposal (cosim.control.lqr.TrackingReference) is the one it would have alone
    st, refs = _proposals(np.random.default_rng(22))
    batch = TrackingReference(refs, fit_reference_profiles(refs, 0.1))
    names = ("x", "y", "heading", "sin", "cos", "v_ref", "k0", "k1", "ka", "kb", "kc")
    for j in range(len(refs)):
        alone = TrackingReference(refs[j:j + 1], fit_reference_profiles(refs[j:j + 1], 0.1))
        for n in names:
            np.testing.assert_array_equal(getattr(alone, n)[:, 0], getattr(batch, n)[:, j])
