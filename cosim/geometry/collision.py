"""Boolean overlap of oriented 2D boxes: numpy broad phase + python-fcl narrow phase.

This is the only module of the project that imports ``fcl``.

A box row is ``(cx, cy, yaw_rad, length_m, width_m)`` (centre, heading, extent along / across the
heading). Boxes are closed sets: boxes that merely touch overlap (this is what fcl reports and what
shapely ``intersects``, used by NAVSIM's STR-tree collision query, reports).

Broad phase (numpy, all pairs): the two bounding circles (radius ½·hypot(length, width)) must
intersect. A vectorised separating-axis margin then settles the pairs that are apart or overlapping by
more than 1e-6 m (exact geometry either way). Narrow phase: ``fcl.collide`` on 3D boxes of height 1 at
z = 0 for the near-contacts that remain; fcl objects are cached per box size and moved with ``setTranslation`` + ``setQuatRotation``
(quaternion order ``(w, x, y, z)``). fcl is used for the boolean answer only: its box-box distance
is unreliable (platform-notes §5). A pure-numpy separating-axis narrow phase (``narrow_phase="sat"``)
gives the same answers and serves as a cross-check.

Not thread-safe: the fcl object cache is module-global.
"""

from __future__ import annotations

from typing import Literal

import fcl
import numpy as np

__all__ = ["boxes_overlap", "boxes_overlap_batch", "pairwise_overlap"]

NarrowPhase = Literal["fcl", "sat"]

_BOX_HEIGHT_M = 1.0
_SETTLE_M = 1e-6  # pairs this close to touching go to fcl
_MAX_CACHED_SIZES = 1024


class _FclBoxCache:
    """Two slots ("a", "b") of CollisionObjects keyed by (length, width), so both boxes of a pair can
    have the same size and still be distinct objects."""

    def __init__(self) -> None:
        self._slots: tuple[dict, dict] = ({}, {})
        self.request = fcl.CollisionRequest(num_max_contacts=1, enable_contact=False)
        self.result = fcl.CollisionResult()

    def get(self, slot: int, length: float, width: float) -> fcl.CollisionObject:
        table = self._slots[slot]
        key = (length, width)
        obj = table.get(key)
        if obj is None:
            if len(table) >= _MAX_CACHED_SIZES:
                table.clear()
            obj = fcl.CollisionObject(fcl.Box(length, width, _BOX_HEIGHT_M), fcl.Transform())
            table[key] = obj
        return obj


_CACHE: _FclBoxCache | None = None


def _cache() -> _FclBoxCache:
    global _CACHE
    if _CACHE is None:
        _CACHE = _FclBoxCache()
    return _CACHE


def _narrow_fcl(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``(K, 5)`` × ``(K, 5)`` box rows -> ``(K,)`` bool via fcl.collide."""
    k = a.shape[0]
    out = np.zeros(k, dtype=bool)
    if k == 0:
        return out
    cache = _cache()
    req, res = cache.request, cache.result
    trans_a = np.zeros((k, 3))
    trans_a[:, :2] = a[:, :2]
    trans_b = np.zeros((k, 3))
    trans_b[:, :2] = b[:, :2]
    quat_a = np.zeros((k, 4))
    quat_a[:, 0], quat_a[:, 3] = np.cos(0.5 * a[:, 2]), np.sin(0.5 * a[:, 2])
    quat_b = np.zeros((k, 4))
    quat_b[:, 0], quat_b[:, 3] = np.cos(0.5 * b[:, 2]), np.sin(0.5 * b[:, 2])
    dims_a = a[:, 3:5].tolist()
    dims_b = b[:, 3:5].tolist()
    for i in range(k):
        oa = cache.get(0, *dims_a[i])
        ob = cache.get(1, *dims_b[i])
        oa.setTranslation(trans_a[i])
        oa.setQuatRotation(quat_a[i])
        ob.setTranslation(trans_b[i])
        ob.setQuatRotation(quat_b[i])
        if fcl.collide(oa, ob, req, res):
            out[i] = True
            res.contacts.clear()  # the python result accumulates contacts; the return value is per call
    res.is_collision = False
    return out


def _narrow_sat(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``(K, 5)`` × ``(K, 5)`` -> ``(K,)`` bool, separating-axis test on the 4 box axes (closed boxes)."""
    return _sat_margin(a, b) <= 0.0


def _narrow_fcl_settled(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """fcl's answer, asked only where it matters: the separating-axis margin settles every pair that is
    clearly apart or clearly overlapping (by more than _SETTLE_M, exact geometry either way); fcl decides
    the near-contacts. Same answers as fcl on every pair, at a fraction of its per-pair cost."""
    margin = _sat_margin(a, b)
    out = margin < -_SETTLE_M
    near = np.flatnonzero(np.abs(margin) <= _SETTLE_M)
    if near.shape[0]:
        out[near] = _narrow_fcl(a[near], b[near])
    return out


def _sat_margin(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``(K,)`` the largest separation of the two boxes' projections over the 4 box axes (m): > 0 apart,
    <= 0 overlapping (closed boxes)."""
    ca, sa = np.cos(a[:, 2]), np.sin(a[:, 2])
    cb, sb = np.cos(b[:, 2]), np.sin(b[:, 2])
    # Axes (K, 4, 2): a's heading, a's left, b's heading, b's left.
    axes = np.stack(
        [np.stack([ca, sa], -1), np.stack([-sa, ca], -1), np.stack([cb, sb], -1), np.stack([-sb, cb], -1)],
        axis=1,
    )
    d = (b[:, :2] - a[:, :2])[:, None, :]

    def half_extent(f: np.ndarray, l: np.ndarray, half_len: np.ndarray, half_wid: np.ndarray) -> np.ndarray:
        return half_len[:, None] * np.abs(np.einsum("kj,kaj->ka", f, axes)) + half_wid[:, None] * np.abs(
            np.einsum("kj,kaj->ka", l, axes)
        )

    ha = half_extent(axes[:, 0], axes[:, 1], 0.5 * a[:, 3], 0.5 * a[:, 4])
    hb = half_extent(axes[:, 2], axes[:, 3], 0.5 * b[:, 3], 0.5 * b[:, 4])
    return (np.abs(np.sum(d * axes, axis=-1)) - (ha + hb)).max(axis=1)


def _usable(rows: np.ndarray) -> np.ndarray:
    """``(..., 5)`` -> ``(...)`` bool: finite row with positive length and width."""
    # Column sum instead of isfinite(rows).all(-1): a reduction over a length-5 axis is ~10x slower.
    # Any NaN or inf (inf - inf included) makes the sum non-finite.
    total = rows[..., 0] + rows[..., 1] + rows[..., 2] + rows[..., 3] + rows[..., 4]
    with np.errstate(invalid="ignore"):
        return np.isfinite(total) & (rows[..., 3] > 0) & (rows[..., 4] > 0)


def pairwise_overlap(a: np.ndarray, b: np.ndarray, narrow_phase: NarrowPhase = "fcl") -> np.ndarray:
    """Overlap of box ``a[...]`` with box ``b[...]`` element-wise.

    Args:
        a, b: box rows broadcastable to a common ``(*S, 5)``.
        narrow_phase: ``"fcl"`` (default) or ``"sat"`` (pure numpy).

    Returns: ``(*S,)`` bool. Rows with non-finite values or non-positive size never overlap.
    """
    a, b = np.broadcast_arrays(np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64))
    if a.shape[-1] != 5:
        raise ValueError(f"box rows must have 5 columns, got shape {a.shape}")
    shape = a.shape[:-1]
    a2, b2 = a.reshape(-1, 5), b.reshape(-1, 5)
    ok = _usable(a2) & _usable(b2)
    ra = 0.5 * np.hypot(a2[:, 3], a2[:, 4])
    rb = 0.5 * np.hypot(b2[:, 3], b2[:, 4])
    d = a2[:, :2] - b2[:, :2]
    with np.errstate(invalid="ignore"):
        cand = ok & (np.einsum("ij,ij->i", d, d) <= (ra + rb) ** 2)
    idx = np.flatnonzero(cand)
    out = np.zeros(a2.shape[0], dtype=bool)
    if idx.shape[0]:
        if narrow_phase == "fcl":
            out[idx] = _narrow_fcl_settled(a2[idx], b2[idx])
        elif narrow_phase == "sat":
            out[idx] = _narrow_sat(a2[idx], b2[idx])
        else:
            raise ValueError(f"unknown narrow_phase {narrow_phase!r}")
    return out.reshape(shape)


def boxes_overlap(
    ego: np.ndarray,
    agents: np.ndarray,
    valid: np.ndarray | None = None,
    narrow_phase: NarrowPhase = "fcl",
) -> np.ndarray:
    """Overlap of the ego box with every agent box at every time step.

    Args:
        ego: ``(T, 5)`` ego box rows.
        agents: ``(T, N, 5)`` agent box rows.
        valid: ``(T, N)`` bool, agent present at t; invalid agents never overlap. ``None`` = all valid.
        narrow_phase: ``"fcl"`` (default) or ``"sat"``.

    Returns: ``(T, N)`` bool.
    """
    ego = np.asarray(ego, dtype=np.float64)
    agents = np.asarray(agents, dtype=np.float64)
    if ego.ndim != 2 or agents.ndim != 3 or agents.shape[0] != ego.shape[0]:
        raise ValueError(f"expected ego (T,5) and agents (T,N,5), got {ego.shape} and {agents.shape}")
    return boxes_overlap_batch(ego[None], agents, valid, narrow_phase)[0]


def boxes_overlap_batch(
    ego: np.ndarray,
    agents: np.ndarray,
    valid: np.ndarray | None = None,
    narrow_phase: NarrowPhase = "fcl",
) -> np.ndarray:
    """:func:`boxes_overlap` for B ego proposals against the same agents.

    Args:
        ego: ``(B, T, 5)``; agents: ``(T, N, 5)``; valid: ``(T, N)`` bool or ``None``.

    Returns: ``(B, T, N)`` bool.
    """
    ego = np.asarray(ego, dtype=np.float64)
    agents = np.asarray(agents, dtype=np.float64)
    if ego.ndim != 3 or agents.ndim != 3 or ego.shape[1] != agents.shape[0] or ego.shape[2] != 5:
        raise ValueError(f"expected ego (B,T,5) and agents (T,N,5), got {ego.shape} and {agents.shape}")
    b, t, n = ego.shape[0], agents.shape[0], agents.shape[1]
    if valid is None:
        valid = np.ones((t, n), dtype=bool)
    valid = np.asarray(valid, dtype=bool)
    if valid.shape != (t, n):
        raise ValueError(f"valid must have shape {(t, n)}, got {valid.shape}")
    out = np.zeros((b, t, n), dtype=bool)
    if out.size == 0:
        return out

    # Broad phase over all (b, t, n): bounding circles of valid agents. NaN anywhere in a position or
    # size makes the comparison False; the remaining unusable rows are dropped on the candidates.
    r_e = 0.5 * np.sqrt(ego[..., 3] * ego[..., 3] + ego[..., 4] * ego[..., 4])  # (B, T)
    r_a = 0.5 * np.sqrt(agents[..., 3] * agents[..., 3] + agents[..., 4] * agents[..., 4])  # (T, N)
    with np.errstate(invalid="ignore"):
        dx = ego[:, :, None, 0] - agents[None, :, :, 0]
        dy = ego[:, :, None, 1] - agents[None, :, :, 1]
        rs = r_e[:, :, None] + r_a[None]
        cand = (dx * dx + dy * dy <= rs * rs) & valid[None]
    bi, ti, ni = np.nonzero(cand)
    if bi.shape[0] == 0:
        return out
    usable = _usable(ego[bi, ti]) & _usable(agents[ti, ni])
    bi, ti, ni = bi[usable], ti[usable], ni[usable]
    a_rows, b_rows = ego[bi, ti], agents[ti, ni]
    if narrow_phase == "fcl":
        hit = _narrow_fcl_settled(a_rows, b_rows)
    elif narrow_phase == "sat":
        hit = _narrow_sat(a_rows, b_rows)
    else:
        raise ValueError(f"unknown narrow_phase {narrow_phase!r}")
    out[bi, ti, ni] = hit
    return out
