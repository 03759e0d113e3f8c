"""LQR tracker pieces (navsim-metrics §2.3)."""

import numpy as np
import pytest

from cosim.control import LQRConfig, StateIndex as S, fit_reference_profiles, lqr_control, make_state, make_states
from cosim.control.lqr import jerk_matrix
from cosim.vehicle import wrap_angle

DT = 0.1
T = 40


def _straight(speed, heading=0.0, n=T):
    s = speed * DT * np.arange(n + 1)
    return np.stack([s * np.cos(heading), s * np.sin(heading), np.full(n + 1, heading)], -1)


def test_config_defaults():
    c = LQRConfig()
    assert (c.q_longitudinal, c.r_longitudinal, c.q_lateral, c.r_lateral) == (10.0, 1.0, (1.0, 10.0, 0.0), 1.0)
    assert c.tracking_horizon == 10
    assert (c.jerk_penalty, c.curvature_rate_penalty, c.initial_curvature_penalty) == (1e-4, 1e-2, 1e-10)
    assert (c.stopping_proportional_gain, c.stopping_velocity_mps) == (0.5, 0.2)
    assert c.wheel_base_m == 3.089


def test_fit_constant_speed_straight():
    p = fit_reference_profiles(np.stack([_straight(10.0, 0.7), _straight(3.0, -2.0)]), DT)
    assert p.velocity_mps.shape == (2, T) and p.curvature_1pm.shape == (2, T)
    assert p.acceleration_mps2.shape == (2, T - 1) and p.curvature_rate_1pms.shape == (2, T - 1)
    np.testing.assert_allclose(p.velocity_mps, [[10.0] * T, [3.0] * T], atol=1e-8)
    np.testing.assert_allclose(p.curvature_1pm, 0.0, atol=1e-10)


def test_fit_constant_acceleration_exact_with_nuplan_matrix():
    # Euler-consistent poses: displacement j = dt * (v0 + a * j * dt). nuPlan's intended
    # regulariser penalises jerk only, so the zero-jerk profile is an exact fit.
    v0, a = 4.0, 1.5
    v = v0 + a * DT * np.arange(T)
    s = np.concatenate([[0.0], np.cumsum(DT * v)])
    poses = np.stack([s, np.zeros(T + 1), np.zeros(T + 1)], -1)[None]
    p = fit_reference_profiles(poses, DT, LQRConfig(velocity_fit="nuplan"))
    np.testing.assert_allclose(p.velocity_mps[0], v, atol=1e-7)
    np.testing.assert_allclose(p.acceleration_mps2[0], a, atol=1e-6)


def test_fit_constant_acceleration_navsim_fact():
    """NAVSIM's matrix penalises the accelerations themselves, so it is not exact: NAVSIM's own fit
    (commit 0a380a9, run on these poses) starts at 4.0927 m/s with a_0 = 0.927 and ends 0.084 m/s
    below the true 9.85 m/s."""
    v0, a = 4.0, 1.5
    v = v0 + a * DT * np.arange(T)
    s = np.concatenate([[0.0], np.cumsum(DT * v)])
    poses = np.stack([s, np.zeros(T + 1), np.zeros(T + 1)], -1)[None]
    p = fit_reference_profiles(poses, DT)
    np.testing.assert_allclose(p.velocity_mps[0, [0, 1, 2, -1]], [4.0927051, 4.1854102, 4.31352549, 9.86400795], atol=1e-8)
    np.testing.assert_allclose(p.acceleration_mps2[0, :3], [0.92705098, 1.28115295, 1.41640786], atol=1e-8)


def test_velocity_fit_option():
    assert LQRConfig().velocity_fit == "navsim"
    with pytest.raises(ValueError):
        LQRConfig(velocity_fit="banded")


def test_jerk_matrices():
    """§2.3 ⚠: with unknowns [v0, a_0..a_4] NAVSIM's R x = (-a_0, -a_1, -a_2, a_4 - a_3), nuPlan's
    R x = (a_1 - a_0, ..., a_4 - a_3)."""
    x = np.array([100.0, 1.0, 3.0, 7.0, 15.0, 31.0])
    np.testing.assert_array_equal(jerk_matrix(6, "navsim") @ x, [-1.0, -3.0, -7.0, 16.0])
    np.testing.assert_array_equal(jerk_matrix(6, "nuplan") @ x, [2.0, 4.0, 8.0, 16.0])


def test_fit_arc_curvature():
    r, v = 40.0, 8.0
    phi = v * DT * np.arange(T + 1) / r
    poses = np.stack([r * np.sin(phi), r * (1 - np.cos(phi)), wrap_angle(phi)], -1)[None]
    p = fit_reference_profiles(poses, DT)
    # chord projected on the start heading is R sin(dphi): fitted speed R sin(v dt / R) / dt
    np.testing.assert_allclose(p.velocity_mps, r * np.sin(v * DT / r) / DT, rtol=1e-9)
    np.testing.assert_allclose(p.curvature_1pm, 1.0 / r, rtol=1e-3)


def test_longitudinal_lqr_gain_and_zero_lateral_on_reference():
    ref = _straight(10.0)[None]
    p = fit_reference_profiles(ref, DT)
    accel, steer = lqr_control(make_state(0.0, 0.0, 0.0, 12.0)[None], ref, p, 0)
    # a = -(B q (v - v_ref)) / (B^2 q + r), B = 10 * 0.1 s
    assert accel[0] == pytest.approx(-(1.0 * 10.0 * 2.0) / (1.0 * 10.0 + 1.0))
    assert steer[0] == pytest.approx(0.0, abs=1e-12)


def test_lateral_sign():
    ref = np.stack([_straight(10.0)] * 2)
    p = fit_reference_profiles(ref, DT)
    s = make_states([0.0, 0.0], [0.5, -0.5], 0.0, 10.0)
    _, steer = lqr_control(s, ref, p, 0)
    assert steer[0] < 0 < steer[1]  # left of the reference -> steer right, and vice versa
    assert steer[0] == pytest.approx(-steer[1])


def test_stopping_controller():
    ref = np.zeros((1, T + 1, 3))
    p = fit_reference_profiles(ref, DT)
    s = make_state(0.0, 0.0, 0.0, 0.15)[None].copy()
    s[:, S.STEERING_ANGLE] = 0.1
    accel, steer = lqr_control(s, ref, p, 3)
    assert accel[0] == pytest.approx(-0.5 * 0.15, abs=1e-9)
    assert steer[0] == 0.0
    # above the stopping velocity the LQR is used instead
    accel2, _ = lqr_control(make_state(0.0, 0.0, 0.0, 0.3)[None], ref, p, 3)
    assert accel2[0] == pytest.approx(-10.0 * 0.3 / 11.0, abs=1e-9)


# ---- explicit matrix formulation of §2.3, written straight from the equations ----


def _explicit_profiles(poses, dt, cfg):
    d = np.diff(poses, axis=0)
    m = d.shape[0]
    a = np.zeros((2 * m, m))  # unknowns [v0, a_0..a_{m-2}]
    for j in range(m):
        u = np.array([np.cos(poses[j, 2]), np.sin(poses[j, 2])])
        a[2 * j : 2 * j + 2, 0] = dt * u
        a[2 * j : 2 * j + 2, 1 : j + 1] = dt * dt * u[:, None]
    jerk = np.zeros((m - 2, m))
    if cfg.velocity_fit == "nuplan":  # every difference a_{i+1} - a_i
        for i in range(m - 2):
            jerk[i, i + 1], jerk[i, i + 2] = -1.0, 1.0
    else:  # NAVSIM as built: -a_i, and one difference in the last row
        for i in range(m - 2):
            jerk[i, i + 1] = -1.0
        jerk[m - 3, m - 1] = 1.0
    x = np.linalg.pinv(a.T @ a + cfg.jerk_penalty * jerk.T @ jerk) @ a.T @ d[:, :2].reshape(-1)
    v = x[0] + np.concatenate([[0.0], dt * np.cumsum(x[1:])])
    c = np.zeros((m, m))  # unknowns [kappa0, kappadot_0..]
    for i in range(m):
        c[i, 0] = v[i] * dt
        c[i, 1 : i + 1] = v[i] * dt * dt
    q = cfg.curvature_rate_penalty * np.eye(m)
    q[0, 0] = cfg.initial_curvature_penalty
    y = np.linalg.pinv(c.T @ c + q) @ c.T @ wrap_angle(d[:, 2])
    kappa = y[0] + np.concatenate([[0.0], dt * np.cumsum(y[1:])])
    return v, kappa


def _explicit_control(state, poses, v_prof, k_prof, k, dt, cfg):
    n, wb = cfg.tracking_horizon, cfg.wheel_base_m
    ref = poses[k]
    dx, dy = state[S.X] - ref[0], state[S.Y] - ref[1]
    x0 = np.array([-dx * np.sin(ref[2]) + dy * np.cos(ref[2]), wrap_angle(state[S.HEADING] - ref[2]), state[S.STEERING_ANGLE]])
    v = state[S.VELOCITY_X]
    ri = min(k + n, len(v_prof) - 1)
    if v_prof[ri] <= cfg.stopping_velocity_mps and v <= cfg.stopping_velocity_mps:
        return -cfg.stopping_proportional_gain * (v - v_prof[ri]), 0.0
    bl = n * dt
    acc = -(bl * cfg.q_longitudinal * (v - v_prof[ri])) / (bl * bl * cfg.q_longitudinal + cfg.r_longitudinal)
    a_m, b_m, g_m = np.eye(3), np.zeros(3), np.zeros(3)
    for i in range(n):
        vi = v + acc * dt * i
        step = np.array([[1.0, vi * dt, 0.0], [0.0, 1.0, vi * dt / wb], [0.0, 0.0, 1.0]])
        kap = k_prof[min(k + i, ri)]
        a_m, b_m, g_m = step @ a_m, step @ b_m + [0.0, 0.0, dt], step @ g_m + [0.0, -vi * kap * dt, 0.0]
    z = a_m @ x0 + g_m
    z[1:] = wrap_angle(z[1:])
    qm = np.diag(cfg.q_lateral)
    return acc, -(b_m @ qm @ z) / (b_m @ qm @ b_m + cfg.r_lateral)


@pytest.mark.parametrize("velocity_fit", ["navsim", "nuplan"])
def test_matches_explicit_matrix_formulation(velocity_fit):
    rng = np.random.default_rng(7)
    cfg = LQRConfig(velocity_fit=velocity_fit)
    b = 6
    t = DT * np.arange(T + 1)
    v0, acc, kap = rng.uniform(0, 15, b), rng.uniform(-3, 2, b), rng.uniform(-0.05, 0.05, b)
    s = np.maximum.accumulate(np.clip(v0[:, None] * t + 0.5 * acc[:, None] * t**2, 0, None), axis=1)
    th = 3.0 + kap[:, None] * s + rng.normal(0, 0.01, (b, T + 1))  # crosses +-pi for some
    ds = np.gradient(s, axis=1)
    poses = np.stack([np.cumsum(np.cos(th) * ds, 1), np.cumsum(np.sin(th) * ds, 1), wrap_angle(th)], -1)
    poses[0] = poses[0, 0]  # a "stop here" reference
    p = fit_reference_profiles(poses, DT, cfg)
    states = make_states(
        poses[:, 0, 0] + rng.normal(0, 0.5, b), poses[:, 0, 1] + rng.normal(0, 0.5, b),
        poses[:, 0, 2] + rng.normal(0, 0.1, b), v0 + rng.normal(0, 1, b),
    )
    states[:, S.STEERING_ANGLE] = rng.normal(0, 0.1, b)
    states[0, S.VELOCITY_X] = 0.1
    for j in range(b):
        v_e, k_e = _explicit_profiles(poses[j], DT, cfg)
        np.testing.assert_allclose(p.velocity_mps[j], v_e, atol=1e-9)
        np.testing.assert_allclose(p.curvature_1pm[j], k_e, atol=1e-9)
    for k in (0, 7, 29, 30, 35, 39):
        accel, steer = lqr_control(states, poses, p, k, cfg)
        for j in range(b):
            a_e, u_e = _explicit_control(states[j], poses[j], p.velocity_mps[j], p.curvature_1pm[j], k, DT, cfg)
            assert accel[j] == pytest.approx(a_e, abs=1e-9)
            assert steer[j] == pytest.approx(u_e, abs=1e-9)


def _lstsq_curvature(v, dtheta, dt, cfg):
    """NAVSIM's curvature problem in its own unknowns [kappa_0, rates], as one augmented least squares (SVD):
    rows v_j dt kappa_j = dtheta_j, then sqrt(penalty) rows for kappa_0 and every rate."""
    m = len(v)
    c = np.zeros((m, m))
    for i in range(m):
        c[i, 0] = v[i] * dt
        c[i, 1 : i + 1] = v[i] * dt * dt
    pen = np.sqrt(np.r_[cfg.initial_curvature_penalty, np.full(m - 1, cfg.curvature_rate_penalty)])
    y = np.linalg.lstsq(np.vstack([c, np.diag(pen)]), np.r_[dtheta, np.zeros(m)], rcond=None)[0]
    return y[0] + np.concatenate([[0.0], dt * np.cumsum(y[1:])])


@pytest.mark.parametrize("speed_scale", [10.0, 1.0, 0.002])  # driving, crawling, standing with jittery headings
def test_curvature_fit_matches_least_squares(speed_scale):
    """The O(n) elimination solves NAVSIM's least squares to rounding, also for a standing plan whose headings
    jitter (there a plain elimination lost ~8 digits to cancellation: 7e-9 against the exact 3e-17)."""
    from cosim.control.lqr import fit_curvature

    rng = np.random.default_rng(7)
    cfg = LQRConfig()
    v = speed_scale * rng.uniform(0.2, 1.0, (6, T))
    dtheta = rng.normal(0.0, 0.02, (6, T))
    got = fit_curvature(v, dtheta, DT, cfg)
    for i in range(6):
        want = _lstsq_curvature(v[i], dtheta[i], DT, cfg)
        np.testing.assert_allclose(got[i], want, rtol=0, atol=1e-12 * max(1.0, np.abs(want).max()))


def test_curvature_fit_float_and_array_paths_bit_identical(monkeypatch):
    """A few trajectories are eliminated on Python floats, many on arrays: the same bits either way, so a plan
    tracks the same whatever it is batched with."""
    from cosim.control import lqr

    rng = np.random.default_rng(3)
    v = rng.uniform(0.0, 15.0, (5, T))
    v[1] = 1e-3 * rng.random(T)
    dtheta = rng.normal(0.0, 0.05, (5, T))
    floats = lqr.fit_curvature(v, dtheta, DT)
    monkeypatch.setattr(lqr, "_FLOAT_FIT_MAX_BATCH", 0)
    arrays = lqr.fit_curvature(v, dtheta, DT)
    np.testing.assert_array_equal(floats, arrays)


def _references(rng, b=9):
    """b varied references (T+1, 3): curving at different speeds, one standing, one at the stopping threshold's
    speed (its fit takes NAVSIM's exact route), one braking to a stop."""
    out = []
    for i in range(b):
        v = rng.uniform(0.5, 14.0) * np.ones(T)
        if i == 1:
            v[:] = 0.0
        elif i == 2:
            v[:] = 0.2
        elif i == 3:
            v = np.maximum(8.0 - 2.5 * DT * np.arange(T), 0.0)
        head = rng.uniform(-np.pi, np.pi) + np.cumsum(rng.normal(0.0, 0.02, T + 1))
        d = DT * v
        x = np.concatenate([[0.0], np.cumsum(d * np.cos(head[:-1]))]) + rng.uniform(-50, 50)
        y = np.concatenate([[0.0], np.cumsum(d * np.sin(head[:-1]))]) + rng.uniform(-50, 50)
        out.append(np.stack([x, y, wrap_angle(head)], -1))
    return np.stack(out)


def _fields(p):
    return (p.velocity_mps, p.acceleration_mps2, p.curvature_1pm, p.curvature_rate_1pms)


def test_a_reference_fitted_alone_is_its_row_of_a_batch():
    # what the rollout's tracker rests on when it takes the planner's own tracking of its plan
    # (cosim.control.simulate.recent_tracking): a row's profiles do not depend on the batch, bit for bit, NAVSIM's
    # exact route at the stopping threshold included
    from cosim.control import lqr

    refs = _references(np.random.default_rng(12))
    batch = fit_reference_profiles(refs, DT)
    assert np.any(np.abs(batch.velocity_mps[2] - 0.2) <= lqr._THRESHOLD_BAND_MPS)  # the exact route is taken
    for i in range(len(refs)):
        alone = fit_reference_profiles(refs[i:i + 1], DT)
        for a, b in zip(_fields(alone), _fields(batch)):
            np.testing.assert_array_equal(a[0], b[i])
