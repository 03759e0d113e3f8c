"""Ego footprint over time and the per-timestep "ego area" flags (navsim-metrics §3).

One :meth:`PolygonIndex.query` call answers the per-state map questions: the 4 box corners (DAC,
multiple lanes, TLC containment) and the box centre (on-route lanes, intersections for DDC / LK; only
its on-route lane and intersection polygons are kept), all against all polygons. The rear-axle
intersection test of TTC is only needed at collision events (:func:`rear_axle_in_intersection`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.arrays import fold
from cosim.control.state import StateIndex as S
from cosim.scoring.config import ScorerConfig
from cosim.scoring.scene import ScoringMap

__all__ = ["EgoArea", "EgoGeometry", "compute_ego_area", "ego_geometry", "rear_axle_in_intersection"]


@dataclass(frozen=True, eq=False)
class EgoGeometry:
    """Footprint of B simulated proposals over T samples.

    Attributes:
        states: ``(B, T, 11)`` rear-axle states (StateIndex layout).
        boxes: ``(B, T, 5)`` box rows (cx, cy, yaw, length, width) at the box centre.
        corners: ``(B, T, 4, 2)`` FL, RL, RR, FR.
        center: ``(B, T, 2)`` box centre; rear_axle: ``(B, T, 2)``.
        speed_mps: ``(B, T)`` hypot(vx, vy) at the rear axle.
    """

    states: np.ndarray
    boxes: np.ndarray
    corners: np.ndarray
    center: np.ndarray
    rear_axle: np.ndarray
    speed_mps: np.ndarray


def ego_geometry(states: np.ndarray, cfg: ScorerConfig) -> EgoGeometry:
    """``(B, T, 11)`` states -> :class:`EgoGeometry` (box centre 1.461 m ahead of the rear axle)."""
    states = np.asarray(states, dtype=np.float64)
    if states.ndim != 3 or states.shape[2] != 11:
        raise ValueError(f"states must be (B, T, 11), got {states.shape}")
    yaw = states[..., S.HEADING]
    rear = states[..., [S.X, S.Y]]
    u = np.stack([np.cos(yaw), np.sin(yaw)], axis=-1)  # heading (B, T, 2)
    v = np.stack([-u[..., 1], u[..., 0]], axis=-1)  # left
    center = rear + cfg.ego_rear_axle_to_center_m * u
    boxes = np.empty(states.shape[:2] + (5,))
    boxes[..., :2] = center
    boxes[..., 2] = yaw
    boxes[..., 3] = cfg.ego_length_m
    boxes[..., 4] = cfg.ego_width_m
    # FL, RL, RR, FR (cosim.geometry.boxes order): (centre ± L/2 u) ± W/2 v, the front and rear middles once each
    # (the same bits as centre + sign * L/2 u + sign * W/2 v; four broadcasts over the corners cost twice as much)
    hl = 0.5 * cfg.ego_length_m * u
    hw = 0.5 * cfg.ego_width_m * v
    front, back = center + hl, center - hl
    corners = np.empty(states.shape[:2] + (4, 2))
    np.add(front, hw, out=corners[..., 0, :])
    np.add(back, hw, out=corners[..., 1, :])
    np.subtract(back, hw, out=corners[..., 2, :])
    np.subtract(front, hw, out=corners[..., 3, :])
    speed = np.hypot(states[..., S.VELOCITY_X], states[..., S.VELOCITY_Y])
    return EgoGeometry(states, boxes, corners, center, rear, speed)


@dataclass(frozen=True, eq=False)
class EgoArea:
    """Per-(proposal, time) flags, all ``(B, T)`` bool.

    Attributes:
        non_drivable: some corner in no ROADBLOCK / INTERSECTION / CARPARK_AREA polygon.
        multiple_lanes: > 1 lane polygon holds a corner and none holds all 4.
        oncoming: centre in no on-route LANE / LANE_CONNECTOR polygon (incl. off any lane).
        center_in_intersection: centre strictly inside an INTERSECTION (DDC v2.1+, LK).
        corner_state, corner_poly: ``(K,)`` sparse pairs (flat state index b*T+t, polygon) for
            polygons that strictly contain at least one corner of that state (reused by TLC).
    """

    non_drivable: np.ndarray
    multiple_lanes: np.ndarray
    oncoming: np.ndarray
    center_in_intersection: np.ndarray
    corner_state: np.ndarray
    corner_poly: np.ndarray


def compute_ego_area(geo: EgoGeometry, smap: ScoringMap, chunk_states: int | None = None) -> EgoArea:
    """Flags of every (proposal, time) from one point query of the corners and centres.

    chunk_states: at most this many (proposal, time) states per query (whole proposals; None: one query). The
    query's cost is per point, but past a few thousand states its temporaries outgrow the caches."""
    b, t = geo.center.shape[:2]
    if chunk_states is not None and b * t > chunk_states:
        per = max(1, chunk_states // t)
        parts = [compute_ego_area(_rows(geo, i, i + per), smap) for i in range(0, b, per)]
        cat = np.concatenate
        return EgoArea(*(cat([getattr(p, f) for p in parts]) for f in
                         ("non_drivable", "multiple_lanes", "oncoming", "center_in_intersection")),
                       corner_state=cat([p.corner_state + i * per * t for i, p in enumerate(parts)]),
                       corner_poly=cat([p.corner_poly for p in parts]))
    n_state = b * t
    # one query for the 4 corners and the centre of every state (point 5s + k; k = 4: the centre)
    pts = np.concatenate([geo.corners.reshape(n_state, 4, 2), geo.center.reshape(n_state, 1, 2)], axis=1)
    q_pt, q_poly = smap.index.query(pts.reshape(-1, 2))
    q_state, slot = np.divmod(q_pt, 5)
    corner = slot < 4
    c_state, c_poly = q_state.compress(corner), q_poly.compress(corner)  # compress: a quarter of a[mask]'s time
    c_pt = 4 * c_state + slot.compress(corner)

    # NON_DRIVABLE: union coverage of each corner by the DAC layers.
    sel = smap.drivable_mask[c_poly]
    covered = np.zeros(n_state * 4, dtype=bool)
    covered[c_pt.compress(sel)] = True
    non_drivable = ~fold(np.logical_and, covered.reshape(n_state, 4))

    # MULTIPLE_LANES: count corners per (state, lane polygon).
    sel = smap.lane_mask[c_poly]
    multiple = np.zeros(n_state, dtype=bool)
    if sel.any():
        # more than one lane where the state's lowest and highest lane ids differ (the pairs come by state); only
        # those states need the corners counted per lane (a sort, on a few per cent of the pairs)
        l_state, l_poly = c_state.compress(sel), c_poly.compress(sel)
        first = np.flatnonzero(np.concatenate([[True], l_state[1:] != l_state[:-1]]))
        mixed = np.zeros(n_state, dtype=bool)
        mixed[l_state[first[np.minimum.reduceat(l_poly, first) != np.maximum.reduceat(l_poly, first)]]] = True
        sub = mixed[l_state]
        if sub.any():
            key = l_state[sub] * smap.n_polygons + l_poly[sub]
            uniq, counts = np.unique(key, return_counts=True)
            full = np.zeros(n_state, dtype=bool)
            full[uniq[counts == 4] // smap.n_polygons] = True
            multiple = mixed & ~full

    # Centre: ONCOMING (no on-route lane) and intersections (DDC v2.1+, LK).
    centre = ~corner
    centre &= smap.center_query_mask[q_poly]
    o_pt, o_poly = q_state.compress(centre), q_poly.compress(centre)
    inter = smap.intersection_mask[o_poly]
    on_route = np.zeros(n_state, dtype=bool)
    on_route[o_pt[~inter]] = True
    c_inter = np.zeros(n_state, dtype=bool)
    c_inter[o_pt[inter]] = True

    shape = (b, t)
    return EgoArea(
        non_drivable=non_drivable.reshape(shape),
        multiple_lanes=multiple.reshape(shape),
        oncoming=~on_route.reshape(shape),
        center_in_intersection=c_inter.reshape(shape),
        corner_state=c_state,
        corner_poly=c_poly,
    )


def _rows(geo: EgoGeometry, i0: int, i1: int) -> EgoGeometry:
    """Proposals i0 .. i1 - 1 of a footprint."""
    return EgoGeometry(geo.states[i0:i1], geo.boxes[i0:i1], geo.corners[i0:i1], geo.center[i0:i1],
                       geo.rear_axle[i0:i1], geo.speed_mps[i0:i1])


def rear_axle_in_intersection(geo: EgoGeometry, smap: ScoringMap, b: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``(K,)`` bool: rear axle of proposal ``b[k]`` at step ``t[k]`` strictly inside an INTERSECTION."""
    out = np.zeros(b.shape[0], dtype=bool)
    if b.shape[0]:
        out[smap.index.query(geo.rear_axle[b, t], smap.intersection_mask)[0]] = True
    return out
