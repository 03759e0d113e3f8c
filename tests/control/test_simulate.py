"""Closed-loop tracking (LQR + bicycle, NAVSIM PDMSimulator) and plan resampling."""

import numpy as np
import pytest

from cosim.control import (
    StateIndex as S,
    interpolate_poses,
    make_state,
    make_states,
    plan_to_reference,
    plans_to_reference,
    simulate,
)
from cosim.vehicle import PACIFICA, wrap_angle

DT = 0.1
T = 40
TIME = DT * np.arange(T + 1)


def _straight_ref(speed):
    return np.stack([speed * TIME, np.zeros(T + 1), np.zeros(T + 1)], -1)


def _arc_ref(radius, speed):
    phi = speed * TIME / radius
    return np.stack([radius * np.sin(phi), radius * (1 - np.cos(phi)), wrap_angle(phi)], -1)


def test_shapes_and_initial_state():
    init = make_states([0.0, 1.0], [0.0, 2.0], [0.0, 0.1], [10.0, 5.0], [0.5, -1.0])
    out = simulate(np.stack([_straight_ref(10.0), _straight_ref(5.0)]), init)
    assert out.shape == (2, T + 1, 11)
    np.testing.assert_array_equal(out[:, 0], init)


def test_batch_equals_individual_runs():
    refs = np.stack([_straight_ref(10.0), _arc_ref(40.0, 8.0), np.zeros((T + 1, 3))])
    init = make_states([0.0, 0.0, 0.0], [0.3, -0.2, 0.0], [0.05, 0.0, 0.0], [9.0, 8.0, 6.0])
    batched = simulate(refs, init)
    for b in range(3):
        np.testing.assert_allclose(batched[b], simulate(refs[b : b + 1], init[b : b + 1])[0], atol=1e-12)


def test_straight_tracking():
    out = simulate(_straight_ref(10.0)[None], make_state(0.0, 0.0, 0.0, 10.0))[0]
    assert np.abs(out[:, S.Y]).max() < 0.05
    assert np.abs(out[:, S.VELOCITY_X] - 10.0).max() < 0.2
    assert np.abs(out[:, S.X] - 10.0 * TIME).max() < 0.2


def test_arc_tracking():
    r, v = 40.0, 8.0
    ref = _arc_ref(r, v)[None]

    def radial_error(states):
        return np.hypot(states[:, S.X], states[:, S.Y] - r) - r

    # NAVSIM's initial state has steering angle 0: a transient of ~0.71 m at ~1.6 s (measured)
    err = radial_error(simulate(ref, make_state(0.0, 0.0, 0.0, v))[0])
    assert np.abs(err).max() < 0.85
    assert np.abs(err[-1]) < 0.25  # measured -0.16 m at 4 s
    # starting with the steady-state steering angle: ~0.12 m (measured; no integral action)
    init = make_state(0.0, 0.0, 0.0, v)
    init[S.STEERING_ANGLE] = np.arctan(PACIFICA.wheel_base_m / r)
    out = simulate(ref, init)[0]
    assert np.abs(radial_error(out)).max() < 0.2
    assert np.abs(out[:, S.VELOCITY_X] - v).max() < 0.05


def test_lateral_offset_decays():
    out = simulate(_straight_ref(10.0)[None], make_state(0.0, 0.5, 0.0, 10.0))[0]
    assert abs(out[-1, S.Y]) < abs(out[0, S.Y])
    assert abs(out[-1, S.Y]) < 0.1  # measured -0.015 m
    assert np.abs(out[:, S.Y]).max() <= 0.5 + 1e-9


def test_stop_now_plan_navsim_fact():
    """§2.4: all reference poses at the current position, from 10 m/s: ~10.9 m, peak decel ~ -6.8 m/s^2."""
    out = simulate(np.zeros((1, T + 1, 3)), make_state(0.0, 0.0, 0.0, 10.0))[0]
    assert out[-1, S.X] == pytest.approx(10.9, rel=0.03)  # measured 10.95
    assert out[:, S.ACCELERATION_X].min() == pytest.approx(-6.8, rel=0.03)  # measured -6.85
    assert np.all(np.diff(out[:, S.X]) >= 0.0)


@pytest.mark.parametrize("shape", ["cosine", "min_jerk"])
def test_aggressive_lane_change_overshoot_navsim_fact(shape):
    """§2.4: a 3.5 m lane change in 2 s at 10 m/s overshoots by ~0.95 m.

    The spec does not give the plan's shape; smooth lateral profiles with tangent headings sampled
    at 0.1 s give 0.86 (cosine) and 0.87 (min-jerk) m.
    """
    v, width, dur = 10.0, 3.5, 2.0
    t = DT * np.arange(1, T + 1)
    u = np.clip(t / dur, 0.0, 1.0)
    if shape == "cosine":
        y, dy = width * (1 - np.cos(np.pi * u)) / 2, width * np.pi / (2 * dur) * np.sin(np.pi * u)
    else:
        y, dy = width * (10 * u**3 - 15 * u**4 + 6 * u**5), width / dur * 30 * (u**2 - 2 * u**3 + u**4)
    plan = np.stack([v * t, y, np.arctan2(dy, v)], -1)
    ego = make_state(0.0, 0.0, 0.0, v)
    out = simulate(plan_to_reference(ego, plan, dt_plan_s=DT)[None], ego)[0]
    assert out[:, S.Y].max() - width == pytest.approx(0.95, rel=0.15)


def test_interpolate_heading_across_pi():
    times = np.array([0.0, 1.0])
    poses = np.array([[0.0, 0.0, np.pi - 0.1], [2.0, 4.0, -np.pi + 0.1]])
    out = interpolate_poses(times, poses, np.array([0.25, 0.5, 0.75]))
    np.testing.assert_allclose(out[:, 0], [0.5, 1.0, 1.5])
    np.testing.assert_allclose(out[:, 1], [1.0, 2.0, 3.0])
    np.testing.assert_allclose(wrap_angle(out[:, 2] - np.array([np.pi - 0.05, np.pi, np.pi + 0.05])), 0.0, atol=1e-12)
    assert np.all((out[:, 2] >= -np.pi) & (out[:, 2] < np.pi))


def test_interpolate_batched_and_clipped():
    times = np.array([0.0, 0.5, 1.0])
    poses = np.array([[[0.0, 0.0, 0.0], [1.0, 0.0, 0.2], [2.0, 1.0, 0.4]], [[5.0, 5.0, 1.0], [5.0, 6.0, 1.0], [5.0, 7.0, 1.0]]])
    out = interpolate_poses(times, poses, np.array([-1.0, 0.25, 1.0, 3.0]))
    assert out.shape == (2, 4, 3)
    np.testing.assert_allclose(out[:, 0], poses[:, 0])  # before start: first pose
    np.testing.assert_allclose(out[:, 2], poses[:, -1])
    np.testing.assert_allclose(out[:, 3], poses[:, -1])  # past the end: holds the last pose
    np.testing.assert_allclose(out[0, 1], [0.5, 0.0, 0.1])


def test_plan_to_reference():
    ego = make_state(1.0, 2.0, 0.1, 7.0)
    plan = np.stack([1.0 + np.arange(1, 9) * 3.0, np.full(8, 2.0), np.full(8, 0.3)], -1)  # 8 poses @ 0.5 s
    ref = plan_to_reference(ego, plan, dt_plan_s=0.5)
    assert ref.shape == (T + 1, 3)
    np.testing.assert_allclose(ref[0], [1.0, 2.0, 0.1])
    np.testing.assert_allclose(ref[5::5], plan)
    np.testing.assert_allclose(ref[2], [1.0 + 0.4 * 3.0, 2.0, 0.1 + 0.4 * 0.2])

    # a 2 s plan holds its last pose for the rest of the 4 s horizon
    short = plan_to_reference(ego, plan[:4], dt_plan_s=0.5)
    assert short.shape == (T + 1, 3)
    np.testing.assert_allclose(short[20:], np.broadcast_to(plan[3], (21, 3)))


def _tracking_case(rng, B: int = 24, steer: float = 0.2):
    """B references (curves at 0-14 m/s, six near the 0.2 m/s stopping threshold) and initial states off them
    (offsets, heading errors, steering, yaw rates; six standing or creeping)."""
    t = 0.1 * np.arange(41)
    v = rng.uniform(0.0, 14.0, B)
    v[:6] = rng.uniform(0.0, 0.25, 6)  # around the 0.2 m/s stopping threshold
    hd = rng.uniform(-3, 3, B)[:, None] + rng.uniform(-0.1, 0.1, B)[:, None] * v[:, None] * t
    ref = np.zeros((B, 41, 3))
    ref[:, :, 2] = hd
    ref[:, 1:, 0] = np.cumsum(v[:, None] * 0.1 * np.cos(hd[:, :-1]), 1)
    ref[:, 1:, 1] = np.cumsum(v[:, None] * 0.1 * np.sin(hd[:, :-1]), 1)
    init = make_states(rng.normal(0, 0.5, B), rng.normal(0, 0.5, B), hd[:, 0] + rng.normal(0, 0.05, B),
                       np.maximum(v + rng.normal(0, 1.0, B), 0.0), rng.uniform(-1, 1, B))
    init[:, S.STEERING_ANGLE] = rng.uniform(-steer, steer, B)
    init[:, S.ANGULAR_VELOCITY] = rng.uniform(-0.1, 0.1, B)
    init[:6, S.VELOCITY_X] = rng.uniform(0.0, 0.3, 6)
    return ref, init


@pytest.mark.parametrize("seed", [0, 1])
def test_simulate_is_bit_identical_to_stepping_the_tracker_and_the_bicycle(seed):
    """simulate's fused loop = TrackingReference.control then bicycle.propagate at every step, to the bit,
    for curves, lane offsets, steering and the stopping controller (some proposals standing)."""
    from cosim.control import fit_reference_profiles, propagate
    from cosim.control.lqr import TrackingReference
    from cosim.control.simulate import bicycle_step_s

    ref, init = _tracking_case(np.random.default_rng(seed))
    B = len(ref)
    tr = TrackingReference(ref, fit_reference_profiles(ref, 0.1))
    want = np.empty((B, 41, 11))
    want[:, 0] = init
    for k in range(40):
        acc, sr = tr.control(want[:, k], k)
        want[:, k + 1] = propagate(want[:, k], acc, sr, bicycle_step_s(0.1))
    got = simulate(ref, init)
    np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("seed, steer", [(0, 0.3), (1, 0.3), (2, 1.2)])
def test_small_batches_on_floats_are_the_numpy_loop_to_the_bit(seed, steer):
    """simulate tracks up to FLOAT_LOOP_MAX_BATCH proposals one by one on floats: the numpy loop's bits, for
    curves, offsets, steering (past the steering limit of pi/3 either way where steer=1.2) and the stopping
    controller, so a plan's tracked states never depend on the batch it was simulated in."""
    from cosim.control import fit_reference_profiles
    from cosim.control.lqr import LQRConfig, TrackingReference
    from cosim.control.bicycle import BicycleConfig
    from cosim.control.simulate import FLOAT_LOOP_MAX_BATCH, _track, _track_floats, bicycle_step_s

    ref, init = _tracking_case(np.random.default_rng(10 + seed), steer=steer)
    tr = TrackingReference(ref, fit_reference_profiles(ref, 0.1))
    args = (tr, init, bicycle_step_s(0.1), LQRConfig(), BicycleConfig())
    np.testing.assert_array_equal(_track_floats(*args), _track(*args))
    small = simulate(ref[:FLOAT_LOOP_MAX_BATCH], init[:FLOAT_LOOP_MAX_BATCH])
    np.testing.assert_array_equal(small, simulate(ref, init)[:FLOAT_LOOP_MAX_BATCH])


@pytest.mark.parametrize("at_once", [10**9, 0])  # the products in one array; one term at a time (large batches)
def test_the_reference_curvature_sums_are_index_ordered_and_batch_invariant(monkeypatch, at_once):
    """TrackingReference's five curvature sums: kappa_0 w_0 + kappa_1 w_1 + ... added in index order (NAVSIM's step
    products summed as they come), the same bits for a proposal alone and in a batch."""
    from cosim.control import lqr
    from cosim.control.lqr import LQRConfig, TrackingReference, fit_reference_profiles, lateral_sums

    monkeypatch.setattr(lqr, "_PRODUCTS_AT_ONCE", at_once)

    rng = np.random.default_rng(11)
    x = np.cumsum(rng.uniform(0.5, 1.5, (24, 41)), 1)
    y = np.cumsum(rng.normal(0, 0.3, (24, 41)), 1)
    ref = np.stack([x, y, np.arctan2(np.gradient(y, axis=1), np.gradient(x, axis=1))], -1)
    prof = fit_reference_profiles(ref, 0.1)
    tr = TrackingReference(ref, prof)
    n_h = LQRConfig().tracking_horizon
    t = prof.curvature_1pm.shape[1]
    _, w = lateral_sums(n_h)
    for b in (0, 7, 23):
        for k in (0, 17, t - 1):
            idx = [min(k + i, min(k + n_h, t - 1)) for i in range(n_h)]
            kap = prof.curvature_1pm[b, idx].tolist()
            for j, got in enumerate((tr.k0, tr.k1, tr.ka, tr.kb, tr.kc)):
                want = kap[0] * float(w[j, 0])
                for i in range(1, n_h):
                    want = want + kap[i] * float(w[j, i])
                assert got[k, b] == want, (b, k, j)
    alone = TrackingReference(ref[7:8], fit_reference_profiles(ref[7:8], 0.1))
    for a, b in zip((alone.k0, alone.k1, alone.ka, alone.kb, alone.kc), (tr.k0, tr.k1, tr.ka, tr.kb, tr.kc)):
        assert np.array_equal(a[:, 0], b[:, 7])


def test_many_plans_to_references_at_once_are_each_plans_own_bits():
    """plans_to_reference (the scorer's frames, PDM-Closed's proposals) gives every plan the bits plan_to_reference
    gives it alone: plans of different lengths and spacings, each from its own ego state, some crossing the
    +-pi heading seam (np.unwrap's correcting path) beside others that do not (its plain path)."""
    rng = np.random.default_rng(7)
    egos, plans, dts = [], [], []
    for b in range(30):
        n, dt = (8, 0.5) if b % 3 else (12, 0.5) if b % 2 else (40, 0.1)
        ego = make_state(*rng.uniform(-50, 50, 2), rng.uniform(-np.pi, np.pi), rng.uniform(0, 15))
        yaw = ego[S.HEADING] + np.cumsum(rng.normal(0, 0.4 if b % 4 == 0 else 0.02, n))
        if b % 5 == 0:
            yaw = np.pi - 0.05 + 0.02 * np.arange(n)  # across the seam
        step = rng.uniform(0.0, 6.0) * dt
        xy = ego[:2] + np.cumsum(step * np.stack([np.cos(yaw), np.sin(yaw)], 1), 0)
        egos.append(ego)
        plans.append(np.column_stack([xy, wrap_angle(yaw)]))
        dts.append(dt)
    got = plans_to_reference(np.stack(egos), plans, dts, 4.0, 0.1)
    want = np.stack([plan_to_reference(e, p, d, 4.0, 0.1) for e, p, d in zip(egos, plans, dts)])
    assert got.shape == (30, 41, 3)
    assert got.tobytes() == want.tobytes()
    # and one ego state per plan of a (B, N, 3) batch, as PDM-Closed's frames ask
    same = [b for b in range(30) if dts[b] == 0.5 and len(plans[b]) == 8]
    batch = plan_to_reference(np.stack([egos[b] for b in same]), np.stack([plans[b] for b in same]), 0.5, 4.0, 0.1)
    assert batch.tobytes() == want[same].tobytes()


def test_standing_and_locked_steering_on_floats_are_the_numpy_loops_bits_signed_zeros_included():
    """A standing plan (the stopping controller: no steering command) keeps its steering angle, and one steered
    past the lock is clamped: the float loop gives the numpy loop's bits there, a steering angle of -0.0 (which
    the standing step turns into +0.0) included (compared as bytes: equality of arrays takes -0.0 for 0.0)."""
    from cosim.control import fit_reference_profiles
    from cosim.control.bicycle import BicycleConfig
    from cosim.control.lqr import LQRConfig, TrackingReference
    from cosim.control.simulate import _track, _track_floats, bicycle_step_s

    B = 6
    ref = np.zeros((B, 41, 3))
    ref[3:, :, 0] = 12.0 * 0.1 * np.arange(41)  # three driving on: the last two steered hard into a curve
    ref[4:, :, 1] = 0.02 * (0.1 * np.arange(41) * 12.0) ** 2
    init = make_states(np.zeros(B), np.zeros(B), np.zeros(B), np.array([0.0, 0.0, 0.0, 12.0, 12.0, 12.0]), np.zeros(B))
    init[:, S.STEERING_ANGLE] = [-0.0, 0.0, 0.2, 0.0, 2.0, -2.0]  # beyond the lock (pi/3) either way
    tr = TrackingReference(ref, fit_reference_profiles(ref, 0.1))
    args = (tr, init, bicycle_step_s(0.1), LQRConfig(), BicycleConfig())
    got, want = _track_floats(*args), _track(*args)
    assert got.tobytes() == want.tobytes()
    assert np.signbit(init[0, S.STEERING_ANGLE]) and not np.signbit(want[0, 1:, S.STEERING_ANGLE]).any()
    assert (want[2, 1:, S.STEERING_ANGLE] == 0.2).all()  # standing: the angle kept


def test_one_plans_reference_on_floats_is_the_array_paths_bits():
    """plan_to_reference of one plan (the rollout's, on floats) against the same plan in a batch of one (the array
    path) as bytes: headings across the seam, steps of exactly +-pi (np.unwrap keeps those), signed zeros, a single
    pose, plans shorter and longer than the horizon, other spacings."""
    rng = np.random.default_rng(11)
    cases = []
    for b in range(400):
        n = int(rng.integers(1, 14))
        ego = make_state(*rng.uniform(-80, 80, 2), rng.uniform(-np.pi, np.pi), rng.uniform(0, 15))
        yaw = ego[S.HEADING] + np.cumsum(rng.normal(0, 0.6 if b % 4 == 0 else 0.05, n))
        if b % 5 == 0:
            yaw = np.pi - 0.05 + 0.02 * np.arange(n)  # across the seam
        if b % 7 == 0:
            yaw = np.where(np.arange(n) % 2, np.pi, -np.pi)  # steps of exactly 2 pi and 0
        if b % 9 == 0:
            yaw = np.cumsum(np.full(n, np.pi))  # steps of exactly pi
        if b % 11 == 0:
            yaw = np.full(n, -0.0)
        xy = ego[:2] + np.cumsum(rng.uniform(0, 4) * np.stack([np.cos(yaw), np.sin(yaw)], 1), 0)
        cases.append((ego, np.column_stack([xy, wrap_angle(yaw) if b % 11 else yaw]), (0.5, 0.1, 0.25)[b % 3],
                      (4.0, 6.0, 1.0)[b % 3]))
    for ego, plan, dt, horizon in cases:
        one = plan_to_reference(ego, plan, dt, horizon, 0.1)
        arr = plan_to_reference(ego[None], plan[None], dt, horizon, 0.1)[0]
        assert one.shape == arr.shape == (int(round(horizon / 0.1)) + 1, 3)
        assert one.tobytes() == arr.tobytes(), (plan, dt, horizon)
