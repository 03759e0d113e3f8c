"""Batched LQR trajectory tracker (navsim-metrics §2.3; NAVSIM ``BatchLQRTracker``).

Two decoupled one-step LQR problems per simulation step:

* longitudinal: v_{k+N} = v_k + (N dt) a, acceleration held over the horizon;
* lateral (small-angle, Euler, zero-order hold), error state (e_lat, e_psi, delta):
  e_lat' = v e_psi,  e_psi' = v (delta / L - kappa),  delta' = u.

Reference speed and curvature come from two regularised least-squares fits of the reference
*poses* only (:func:`fit_reference_profiles`).

Velocity-fit regulariser (``LQRConfig.velocity_fit``). The unknowns are [v0, a_0 .. a_{M-2}] for
M displacements, penalised by ``jerk_penalty * |R x|^2`` with an (M-2, M) matrix R:

* ``"navsim"`` (default): the matrix NAVSIM actually builds. Its banded-difference helper writes
  the +1 band and then overwrites it with the -1 diagonal, so R x = (-a_0, ..., -a_{M-4},
  a_{M-2} - a_{M-3}): the accelerations themselves are penalised, plus one true difference in the
  last row (spec §2.3 ⚠). NAVSIM's scores are reproduced only with this matrix.
* ``"nuplan"``: the matrix nuPlan's ``tracker_utils.py`` intends, R x = (a_1 - a_0, ...,
  a_{M-2} - a_{M-3}), a penalty on every jerk.

Implementation notes (same numbers as NAVSIM's tracker, to ~1e-13 on the states; written for speed):

* Velocity fit. Each displacement is modelled as dt * v_j * (cos th_j, sin th_j) with a unit
  direction, so the normal equations only involve s_j = the j-th displacement projected on the
  reference heading, and the normal matrix is the same for every trajectory: it is inverted once
  per (T, dt, penalty, matrix) and cached. NAVSIM instead solves the full 2M-row problem with a
  per-trajectory pseudo-inverse, whose rounding differs from the cached operator by ~1e-14.
  That only matters where a fitted speed is compared with the stopping threshold: a plan at
  exactly 0.2 m/s fits to within a few 1e-15 of 0.2, and which side it lands on decides between
  the LQR and the stopping P-controller. Trajectories with any fitted speed within
  ``_THRESHOLD_BAND_MPS`` of ``stopping_velocity_mps`` are therefore refitted by
  :func:`_velocity_fit_full`, which follows NAVSIM's floating-point route operation by
  operation (full design matrix, batched ``einsum`` products in the same layout, ``pinv``), so
  the controller that runs is the one NAVSIM runs (on the same numpy/LAPACK build).
* The longitudinal chain (the LQR gain grouped as NAVSIM groups it, the stopping P-controller,
  the bicycle's acceleration lag and speed update) follows NAVSIM's order too, so the ego speed
  compared with the threshold is bit-identical once the fitted profile is. The lateral chain
  feeds no threshold and is only equal to rounding (~1e-15 rad/s per step).
* Curvature fit. The design matrix is diag(v) @ L0 with the same lower-triangular L0; in the
  curvatures themselves (rather than NAVSIM's [kappa_0, rates]) its normal matrix is tridiagonal and
  solved by elimination in O(n) (:func:`fit_curvature`), equal to NAVSIM's pinv to rounding.
* Lateral LQR. The 10-step products of the sparse 3x3 step matrices are expanded in closed form:
  polynomials in (speed, acceleration) whose coefficients are horizon sums (TrackingReference).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from cosim.arrays import row_product
from cosim.control.state import StateIndex as S
from cosim.vehicle import PACIFICA, wrap_angle

VELOCITY_FITS = ("navsim", "nuplan")

# fitted speeds closer than this to the stopping threshold are refitted along NAVSIM's exact
# floating-point route (the cached-operator fit agrees with it to ~1e-13 m/s)
_THRESHOLD_BAND_MPS = 1e-9


@dataclass(frozen=True)
class LQRConfig:
    q_longitudinal: float = 10.0  # velocity error weight
    r_longitudinal: float = 1.0  # acceleration weight
    q_lateral: tuple[float, float, float] = (1.0, 10.0, 0.0)  # lateral error, heading error, steering angle
    r_lateral: float = 1.0  # steering-rate weight
    tracking_horizon: int = 10  # steps of dt (NAVSIM sets dt = proposal interval, 0.1 s)
    jerk_penalty: float = 1e-4
    curvature_rate_penalty: float = 1e-2
    initial_curvature_penalty: float = 1e-10
    stopping_proportional_gain: float = 0.5
    stopping_velocity_mps: float = 0.2
    wheel_base_m: float = PACIFICA.wheel_base_m
    velocity_fit: str = "navsim"  # jerk-penalty matrix of the velocity fit: "navsim" (as built) or "nuplan" (intended)

    def __post_init__(self) -> None:
        if self.velocity_fit not in VELOCITY_FITS:
            raise ValueError(f"velocity_fit must be one of {VELOCITY_FITS}, got {self.velocity_fit!r}")


@dataclass(frozen=True)
class ReferenceProfiles:
    """Least-squares profiles fitted to T+1 reference poses (T displacements)."""

    velocity_mps: np.ndarray  # (B, T)
    acceleration_mps2: np.ndarray  # (B, T-1)
    curvature_1pm: np.ndarray  # (B, T)
    curvature_rate_1pms: np.ndarray  # (B, T-1)
    dt_s: float


def normalize_angle(a: np.ndarray) -> np.ndarray:
    """atan2(sin a, cos a): NAVSIM's wrap for heading increments and errors (differs from
    :func:`cosim.vehicle.wrap_angle` by rounding only)."""
    return np.arctan2(np.sin(a), np.cos(a))


@lru_cache(maxsize=32)
def _integration_matrix(n: int, dt_s: float) -> np.ndarray:
    """(n, n) L0: row j maps [x0, d_0..d_{n-2}] to dt * (x0 + dt * sum_{i<j} d_i)."""
    m = np.tril(np.full((n, n), dt_s * dt_s))
    m[:, 0] = dt_s
    m.setflags(write=False)
    return m


def jerk_matrix(n: int, kind: str = "navsim") -> np.ndarray:
    """(n-2, n) regulariser R acting on [v0, a_0 .. a_{n-2}] (see the module docstring)."""
    if kind not in VELOCITY_FITS:
        raise ValueError(f"kind must be one of {VELOCITY_FITS}, got {kind!r}")
    m = max(n - 2, 0)
    r = np.zeros((m, n))
    if m == 0:
        return r
    idx = np.arange(m)
    if kind == "nuplan":
        r[idx, idx + 1] = -1.0
        r[idx, idx + 2] = 1.0
    else:
        r[idx, idx + 1] = -1.0
        r[m - 1, n - 1] = 1.0
    return r


@lru_cache(maxsize=32)
def _jerk_gram(n: int, jerk_penalty: float, kind: str) -> np.ndarray:
    """jerk_penalty * R^T R (integer entries before scaling, so exact in any summation order)."""
    r = jerk_matrix(n, kind)
    g = jerk_penalty * (r.T @ r)
    g.setflags(write=False)
    return g


@lru_cache(maxsize=32)
def _velocity_fit_operator(n: int, dt_s: float, jerk_penalty: float, kind: str) -> np.ndarray:
    """(n, n) K with [v0, a_0..a_{n-2}] = K @ s, s = displacements projected on headings."""
    l0 = _integration_matrix(n, dt_s)
    k = np.linalg.pinv(l0.T @ l0 + _jerk_gram(n, jerk_penalty, kind)) @ l0.T
    k.setflags(write=False)
    return k


@lru_cache(maxsize=32)
def _lower_rows_mask(n: int) -> np.ndarray:
    """(2n, n) bool: rows 2j, 2j+1 (x and y of displacement j) use unknowns 0..j."""
    m = np.repeat(np.tril(np.ones((n, n), dtype=bool)), 2, axis=0)
    m.setflags(write=False)
    return m


def _velocity_fit_full(diff_xy: np.ndarray, head: np.ndarray, dt_s: float, jerk_penalty: float, kind: str) -> np.ndarray:
    """[v0, a_0..] (B, n) from the full 2n-row problem, rounding like NAVSIM's fit.

    diff_xy (B, n, 2) displacements, head (B, n) headings at their start. The design matrix has
    rows (cos, sin)_j * [dt, dt^2, ..., dt^2, 0, ...]; the solution is
    pinv(A^T A + w R^T R) A^T y, the products taken as batched einsums over A and its
    transposed view in this order (the grouping, the layout and pinv set the last bits).
    """
    b, n, _ = diff_xy.shape
    unit = np.empty((b, 2 * n))
    unit[:, 0::2] = np.cos(head)
    unit[:, 1::2] = np.sin(head)
    a = np.where(_lower_rows_mask(n), (unit * dt_s**2)[..., None], 0.0)  # (B, 2n, n), C order
    a[..., 0] = unit * dt_s
    a_t = a.transpose(0, 2, 1)
    normal = np.einsum("bij, bjk -> bik", a_t, a) + _jerk_gram(n, jerk_penalty, kind)
    gain = np.einsum("bij, bjk -> bik", np.linalg.pinv(normal), a_t)
    return np.einsum("bij, bj -> bi", gain, diff_xy.reshape(b, -1))


def _integrate(initial: np.ndarray, derivatives: np.ndarray, dt_s: float) -> np.ndarray:
    """(B,), (B, n) -> (B, n+1): initial, initial + dt*d_0, ... (sequential cumulative sum)."""
    out = np.empty((initial.shape[0], derivatives.shape[1] + 1))
    out[:, 0] = 0.0
    np.cumsum(derivatives * dt_s, axis=1, out=out[:, 1:])
    return out + initial[:, None]


# up to this many trajectories the curvature fit runs on Python floats (~30 us a trajectory) rather than on numpy
# arrays (~0.7-1.4 ms whatever the batch, measured in the slow phase): the same operations in the same order, so
# the same bits (tests/control/test_lqr.py)
_FLOAT_FIT_MAX_BATCH = 24


def fit_curvature(velocity: np.ndarray, dtheta: np.ndarray, dt_s: float, cfg: LQRConfig = LQRConfig()) -> np.ndarray:
    """(B, n) fitted speeds and heading increments -> (B, n) curvatures (NAVSIM's curvature fit).

    NAVSIM solves for [kappa_0, kappa-rates] with the design matrix diag(v dt) L0 (L0: kappa_j = kappa_0 + dt *
    sum_{i<j} rate_i), penalising kappa_0^2 by `initial_curvature_penalty` and every rate^2 by
    `curvature_rate_penalty`. Written in the curvatures themselves the problem is the same (the map is
    invertible) and its normal matrix is tridiagonal: diag(a) + w D^T D + p_0 e_0 e_0^T with a_j = v_j^2 dt^2,
    w = penalty / dt^2, D the first difference; right-hand side v_j dtheta_j dt. Solved by elimination in O(n)
    instead of a dense (n, n) solve; equal to rounding (tests/control/test_lqr.py, the NAVSIM vectors).

    The elimination carries each pivot's excess over w (pivot_j = w [j < n-1] + s_j, s_j = a_j + w s_{j-1} / (w
    + s_{j-1})) rather than the pivot itself: a standing plan has a ~ 0, and subtracting w^2 / pivot from 2 w
    would cancel away the digits that carry the data (measured: 7e-9 error against 3e-17 at 2 mm/s)."""
    b, n = velocity.shape
    w = cfg.curvature_rate_penalty / (dt_s * dt_s)
    a = velocity * velocity * (dt_s * dt_s)
    a[:, 0] += cfg.initial_curvature_penalty
    rhs = velocity * dtheta * dt_s
    if b <= _FLOAT_FIT_MAX_BATCH:
        return np.array([_tridiagonal_floats(x, r, w) for x, r in zip(a.tolist(), rhs.tolist())]).reshape(b, n)
    cp = np.empty((b, n))  # w / pivot
    dp = np.empty((b, n))
    sj = a[:, 0]
    m = sj + w if n > 1 else sj
    cp[:, 0] = w / m
    dp[:, 0] = rhs[:, 0] / m
    for j in range(1, n):
        sj = a[:, j] + w * sj / (w + sj)
        m = sj + w if j < n - 1 else sj
        cp[:, j] = w / m
        dp[:, j] = (rhs[:, j] + w * dp[:, j - 1]) / m
    out = np.empty((b, n))
    out[:, -1] = dp[:, -1]
    for j in range(n - 2, -1, -1):
        out[:, j] = dp[:, j] + cp[:, j] * out[:, j + 1]
    return out


def _tridiagonal_floats(a: list, rhs: list, w: float) -> list:
    """fit_curvature's elimination for one trajectory on floats, in its numpy loop's order."""
    n = len(a)
    sj = a[0]
    m = sj + w if n > 1 else sj
    cp, dp = [w / m], [rhs[0] / m]
    for j in range(1, n):
        sj = a[j] + w * sj / (w + sj)
        m = sj + w if j < n - 1 else sj
        cp.append(w / m)
        dp.append((rhs[j] + w * dp[j - 1]) / m)
    out = [0.0] * n
    out[-1] = dp[-1]
    for j in range(n - 2, -1, -1):
        out[j] = dp[j] + cp[j] * out[j + 1]
    return out


def fit_reference_profiles(ref_poses: np.ndarray, dt_s: float, cfg: LQRConfig = LQRConfig()) -> ReferenceProfiles:
    """ref_poses (B, T+1, 3) [x, y, heading] at dt_s spacing -> fitted velocity / curvature profiles."""
    poses = np.asarray(ref_poses, dtype=np.float64)
    if poses.ndim != 3 or poses.shape[1] < 3 or poses.shape[2] != 3:
        raise ValueError(f"ref_poses must be (B, T+1>=3, 3), got {poses.shape}")
    dt_s = float(dt_s)
    diff = np.diff(poses, axis=1)  # (B, T, 3)
    n = diff.shape[1]
    head = poses[:, :-1, 2]

    # (a) initial speed + acceleration profile, jerk-regularised
    s = diff[..., 0] * np.cos(head) + diff[..., 1] * np.sin(head)  # (B, T)
    # each trajectory's bits its own whatever it is batched with (cosim.arrays.row_product)
    sol = row_product(s, _velocity_fit_operator(n, dt_s, float(cfg.jerk_penalty), cfg.velocity_fit).T)
    velocity = _integrate(sol[:, 0], sol[:, 1:], dt_s)  # (B, T)
    near = np.any(np.abs(velocity - cfg.stopping_velocity_mps) <= _THRESHOLD_BAND_MPS, axis=1)
    if near.any():
        sol[near] = _velocity_fit_full(diff[near, :, :2], head[near], dt_s, float(cfg.jerk_penalty), cfg.velocity_fit)
        velocity[near] = _integrate(sol[near, 0], sol[near, 1:], dt_s)
    accel = sol[:, 1:]

    # (b) curvature profile given the fitted speeds: the same least squares in the curvatures themselves
    curvature = fit_curvature(velocity, normalize_angle(diff[..., 2]), dt_s, cfg)
    curv_rate = np.diff(curvature, axis=1) / dt_s
    return ReferenceProfiles(velocity, accel, curvature, curv_rate, dt_s)


def lqr_control(
    states: np.ndarray,
    ref_poses: np.ndarray,
    profiles: ReferenceProfiles,
    k: int,
    cfg: LQRConfig = LQRConfig(),
) -> tuple[np.ndarray, np.ndarray]:
    """Commands for simulation step k.

    states (B, 11) current ego states; ref_poses (B, T+1, 3); profiles from
    :func:`fit_reference_profiles` on the same poses. Returns (accel_cmd (B,) [m/s^2],
    steer_rate_cmd (B,) [rad/s]).
    """
    return TrackingReference(ref_poses, profiles, cfg).control(states, k)


@lru_cache(maxsize=8)
def lateral_sums(n_h: int) -> tuple[float, ...]:
    """The lateral LQR's horizon sums that do not depend on the reference: (S1, S2, GA, GB, GC, HA, HB, HC)
    and the weights (5, n_h) of the reference's curvature sums (see TrackingReference). Integers, exact."""
    m = np.arange(n_h, dtype=np.float64)
    s1 = float(m.sum())
    a = n_h - 1 - m  # steps after m
    t = s1 - m * (m + 1) / 2  # sum of the step indices after m
    b, c = m * a + t, m * t
    w = np.stack([np.ones(n_h), m, a, b, c])
    w.setflags(write=False)
    return (s1, float((m * m).sum()), float(a.sum()), float(b.sum()), float(c.sum()), float((m * a).sum()),
            float((m * b).sum()), float((m * c).sum())), w


@lru_cache(maxsize=16)
def _horizon_windows(t: int, n_h: int) -> tuple[np.ndarray, np.ndarray]:
    """For T reference steps and an n_h-step horizon: the look-ahead index of each step (T,) and the curvature
    indices over each step's horizon (T, n_h), the last one repeated past the end (the same for every plan)."""
    ks = np.arange(t)
    ref_idx = np.minimum(ks + n_h, t - 1)
    win = np.minimum(ks[:, None] + np.arange(n_h)[None, :], ref_idx[:, None])
    ref_idx.setflags(write=False)
    win.setflags(write=False)
    return ref_idx, win


_PRODUCTS_AT_ONCE = 100_000  # up to this many curvature products (~0.8 MB) in one array, then one term at a time


class TrackingReference:
    """What lqr_control needs of the reference at every step k, computed once for the whole horizon (the
    per-step commands then only combine it with the state).

    The lateral problem in closed form. Over the horizon i = 0..n-1 the speed is v_i = v + c i (c = a dt),
    e_psi advances by dt v_i (delta / L - kappa_i) and e_lat by dt v_i e_psi, so the affine map's state and
    input columns are polynomials in (v, c) whose coefficients are sums over the horizon: constants of n
    (:func:`lateral_sums`) and five curvature sums of the reference per step (kappa weighted by 1, i, n-1-i,
    ...), fitted here once. The same numbers as NAVSIM's 10 step products to rounding (~1e-16), in ~25
    operations on (B,) arrays a step instead of ~40 on (B, n) arrays with two cumulative sums."""

    def __init__(self, ref_poses: np.ndarray, profiles: ReferenceProfiles, cfg: LQRConfig = LQRConfig()):
        self.cfg, self.dt = cfg, profiles.dt_s
        n_h = cfg.tracking_horizon
        vel_prof, curv_prof = profiles.velocity_mps, profiles.curvature_1pm
        t = vel_prof.shape[1]
        ref = np.asarray(ref_poses)
        self.x, self.y, self.heading = ref[:, :, 0].T.copy(), ref[:, :, 1].T.copy(), ref[:, :, 2].T.copy()  # (T+1, B)
        self.sin, self.cos = np.sin(self.heading), np.cos(self.heading)
        # reference velocity at the look-ahead; curvature over the horizon padded with the last value
        ref_idx, win = _horizon_windows(t, n_h)
        self.v_ref = vel_prof[:, ref_idx].T.copy()  # (T, B)
        kappa = curv_prof[:, win].transpose(2, 1, 0)  # (n_h, T, B)
        self.sums, w = lateral_sums(n_h)
        # (5, T, B): sum_i kappa_i w_i, accumulated in index order: the products laid out C-contiguous, so the
        # reduction over their outermost axis adds the rows one after the other, elementwise (kappa's own layout,
        # a transposed view, let numpy reduce along memory and changed the bits with the batch); any batch gives
        # the same bits (tests/control/test_simulate.py), in 2 calls instead of 2 a term
        if kappa.size * 5 <= _PRODUCTS_AT_ONCE:
            prods = np.multiply(kappa[:, None], w.T[:, :, None, None], order="C")
            sums = np.add.reduce(prods, axis=0)
        else:  # the same additions one term at a time: the (n_h, 5, T, B) products of a large batch outgrow the caches
            sums = np.multiply(kappa[0][None], w.T[0][:, None, None])
            for i in range(1, n_h):
                sums += np.multiply(kappa[i][None], w.T[i][:, None, None])
        self.k0, self.k1, self.ka, self.kb, self.kc = sums
        b_lon = n_h * self.dt
        self.gain_lon = -1.0 / (b_lon * cfg.q_longitudinal * b_lon + cfg.r_longitudinal) * b_lon * cfg.q_longitudinal
        self.beta2 = n_h * self.dt

    def control(self, states: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
        """(accel_cmd (B,), steer_rate_cmd (B,)) for states (B, 11) at step k."""
        cfg = self.cfg
        # initial errors relative to reference pose k
        dx = states[:, S.X] - self.x[k]
        dy = states[:, S.Y] - self.y[k]
        e_lat = -dx * self.sin[k] + dy * self.cos[k]
        e_psi = wrap_angle(states[:, S.HEADING] - self.heading[k])
        delta = states[:, S.STEERING_ANGLE]
        v = states[:, S.VELOCITY_X]
        v_ref = self.v_ref[k]

        # longitudinal one-step LQR, or P stopping controller; gain grouped as ((-1/(B q B + r)) B) q
        stop = (v_ref <= cfg.stopping_velocity_mps) & (v <= cfg.stopping_velocity_mps)
        accel_lqr = self.gain_lon * (v - v_ref)
        accel = np.where(stop, -cfg.stopping_proportional_gain * (v - v_ref), accel_lqr)
        steer_rate = lateral_command(self, k, e_lat, e_psi, delta, v, accel_lqr)
        return accel, np.where(stop, 0.0, steer_rate)


def lateral_command(tr: TrackingReference, k: int, e_lat, e_psi, delta, v, accel_lqr):
    """The lateral LQR's steering-rate command at step k (arrays (B,) or floats: the same operations, in the
    same order, so the same bits either way; cosim.control.simulate.track_float_steps inlines it on floats)."""
    cfg, dt = tr.cfg, tr.dt
    s1, s2, ga, gb, gc, ha, hb, hc = tr.sums
    L, (q0, q1, q2) = cfg.wheel_base_m, cfg.q_lateral
    c = accel_lqr * dt
    p2, pc, c2 = v * v, v * c, c * c
    lin = cfg.tracking_horizon * v + s1 * c  # sum of v_i
    dl = delta / L
    dt2 = dt * dt
    # e_lat after the horizon with no input: e_lat + sum_i dt v_i e_psi_i
    z0 = e_lat + dt * (e_psi * lin) + dt2 * (dl * (ga * p2 + gb * pc + gc * c2) - (tr.ka[k] * p2 + tr.kb[k] * pc + tr.kc[k] * c2))
    z1 = e_psi + dt * (dl * lin - (tr.k0[k] * v + tr.k1[k] * c))
    z1 = (z1 + np.pi) % (2.0 * np.pi) - np.pi  # wrap_angle
    # the input column: delta after i steps = i dt u
    beta0 = (dt2 * dt / L) * (ha * p2 + hb * pc + hc * c2)
    beta1 = (dt2 / L) * (s1 * v + s2 * c)
    w0, w1 = q0 * beta0, q1 * beta1
    num = w0 * z0 + w1 * z1
    den = w0 * beta0 + w1 * beta1 + (q2 * tr.beta2 * tr.beta2 + cfg.r_lateral)
    if q2 != 0.0:
        num = num + q2 * tr.beta2 * ((delta + np.pi) % (2.0 * np.pi) - np.pi)
    return -num / den
