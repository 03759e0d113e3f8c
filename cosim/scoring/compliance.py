"""Map-compliance metrics: DAC (§4.2), DDC (§5.1 / §4.6), TLC (§5.2) and LK (§5.3).

Every function returns a ``(B,)`` float64 array.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from cosim.arrays import row_product, unique, xy_bounds
from cosim.scoring.config import ScorerConfig
from cosim.scoring.ego_area import EgoArea, EgoGeometry
from cosim.geometry.cells import ragged_arange
from cosim.scoring.scene import SceneBatch, ScoringMap
from cosim.scoring.shapes import boxes_hit_polygons

__all__ = [
    "centerline_distance_m",
    "drivable_area_compliance",
    "driving_direction_compliance",
    "driving_direction_variants",
    "lane_keeping",
    "traffic_light_compliance",
]


def drivable_area_compliance(area: EgoArea) -> np.ndarray:
    """DAC: 0 if any corner is off the drivable layers at any t ∈ [0, 40], else 1."""
    return np.where(area.non_drivable.any(axis=1), 0.0, 1.0)


@lru_cache(maxsize=8)
def _window_matrix(n_t: int, horizon: int) -> np.ndarray:
    """``(T, T)``: column t sums increments j = max(0, t - horizon) .. t."""
    j, t = np.meshgrid(np.arange(n_t), np.arange(n_t), indexing="ij")
    m = ((j <= t) & (j >= t - horizon)).astype(np.float64)
    m.setflags(write=False)
    return m


def driving_direction_compliance(
    geo: EgoGeometry, area: EgoArea, cfg: ScorerConfig, exclude_intersections: bool = True
) -> np.ndarray:
    """DDC in {0, 0.5, 1}: max over 1.1 s windows of centre travel outside on-route lanes.

    ``exclude_intersections=False`` gives the v1.x / v2.0 variant (§4.6).
    """
    return driving_direction_variants(geo, area, cfg)[0 if exclude_intersections else 1]


def driving_direction_variants(geo: EgoGeometry, area: EgoArea, cfg: ScorerConfig) -> tuple[np.ndarray, np.ndarray]:
    """(DDC v2.1+ excluding intersections, DDC v1 / v2.0), each ``(B,)``, sharing one pass."""
    n_b = geo.center.shape[0]
    step = np.zeros(geo.center.shape[:2])
    diff = np.diff(geo.center, axis=1)
    step[:, 1:] = np.hypot(diff[..., 0], diff[..., 1])
    step = np.where(area.oncoming, step, 0.0)
    both = np.concatenate([np.where(area.center_in_intersection, 0.0, step), step])
    worst = row_product(both, _window_matrix(step.shape[1], cfg.ddc_horizon_steps)).max(axis=1)
    ddc = np.where(worst < cfg.ddc_compliance_m, 1.0, np.where(worst < cfg.ddc_violation_m, 0.5, 0.0))
    return ddc[:n_b], ddc[n_b:]


def traffic_light_compliance(geo: EgoGeometry, area: EgoArea, batch: SceneBatch) -> np.ndarray:
    """TLC: 0 if the ego box intersects a red-light polygon of its group at any t (no t = 0 exemption)."""
    n_b, n_t = geo.center.shape[:2]
    per_group = n_b // batch.n_groups
    out = np.ones(n_b)
    red = batch.red_light[:, :n_t]  # (G, T, P)
    if red.shape[1] < n_t:  # frames past the red-light record: no red light
        red = np.concatenate([red, np.zeros((red.shape[0], n_t - red.shape[1], red.shape[2]), bool)], axis=1)
    red_polys = np.flatnonzero(red.any(axis=(0, 1)))
    if red_polys.shape[0] == 0:
        return out
    lo, hi = xy_bounds(geo.corners)
    bb = batch.map.index.bbox[red_polys]
    if not ((bb[:, 0] <= hi[0]) & (bb[:, 2] >= lo[0]) & (bb[:, 1] <= hi[1]) & (bb[:, 3] >= lo[1])).any():
        return out  # no red polygon near the swept footprint
    # Cheap exact hit: a corner strictly inside a red polygon (pairs from the ego-area query).
    cs, cp = area.corner_state, area.corner_poly
    inside = red[cs // n_t // per_group, cs % n_t, cp]
    out[unique(cs[inside] // n_t)] = 0.0
    # Remaining proposals: full box-vs-polygon test against the red polygons of each frame of its group.
    todo = np.flatnonzero(out > 0.0)
    if todo.shape[0] == 0:
        return out
    g_idx, t_idx, p_idx = np.nonzero(red)
    count = np.bincount(g_idx, minlength=red.shape[0])
    g = todo // per_group
    owner, entry = ragged_arange((np.cumsum(count) - count)[g], count[g])
    b, t, p = todo[owner], t_idx[entry], p_idx[entry]
    hit = boxes_hit_polygons(geo.corners[b, t], geo.boxes[b, t], p, batch.map.index)
    out[unique(b[hit])] = 0.0
    return out


def centerline_distance_m(points: np.ndarray, smap: ScoringMap, n_groups: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """``(..., 2)`` points -> (arc length s (...), Euclidean distance to the centerline (...)).

    Same result as :meth:`Polyline.project` (nearest segment, first on ties; shapely ``project``
    / ``distance``), restricted to the segments that can be nearest to any of the points: with the
    points' bounding circle (centre c, radius r) and D = dist(c, line), a segment farther than
    D + 2r from c is farther from every point than the segment nearest to c. With ``n_groups`` G the
    points are G equal consecutive groups (their leading axis split G ways), each with its own circle:
    one rollout's frames lie far apart on the route.
    """
    line = smap.centerline
    pts = np.asarray(points, dtype=np.float64)
    flat = pts.reshape(n_groups, -1, 2)  # (G, M, 2)
    a, d, dd = smap.centerline_segments
    lo, hi = xy_bounds(flat, axis=1)
    c = 0.5 * (lo + hi)  # (G, 2)
    r = 0.5 * np.hypot(hi[:, 0] - lo[:, 0], hi[:, 1] - lo[:, 1])
    cx, cy = c[:, 0:1], c[:, 1:2]
    u = np.minimum(np.maximum(((cx - a[:, 0]) * d[:, 0] + (cy - a[:, 1]) * d[:, 1]) / dd, 0.0), 1.0)
    dist_c = np.hypot(a[:, 0] + u * d[:, 0] - cx, a[:, 1] + u * d[:, 1] - cy)  # (G, K)
    near = dist_c <= dist_c.min(axis=1, keepdims=True) + 2.0 * r[:, None] + 1e-9
    i0 = np.argmax(near, axis=1)
    i1 = near.shape[1] - np.argmax(near[:, ::-1], axis=1)
    seg = i0[:, None] + np.arange(int((i1 - i0).max()))  # (G, W) the candidate segments of each group
    if n_groups == 1:  # one range: slices
        a, d, dd = a[i0[0]:i1[0]][None], d[i0[0]:i1[0]][None], dd[i0[0]:i1[0]][None]
    else:  # shorter ranges padded with their first segment: a repeat of it never wins the (first-on-ties) argmin
        seg = np.where(seg >= i1[:, None], i0[:, None], seg)
        a, d, dd = a[seg], d[seg], dd[seg]  # (G, W, ...)
    rx = flat[:, :, 0:1] - a[:, None, :, 0]  # (G, M, W)
    ry = flat[:, :, 1:2] - a[:, None, :, 1]
    dx, dy = d[:, None, :, 0], d[:, None, :, 1]
    t = np.minimum(np.maximum((rx * dx + ry * dy) / dd[:, None, :], 0.0), 1.0)
    ex = rx - t * dx
    ey = ry - t * dy
    dist2 = ex * ex + ey * ey
    k = np.argmin(dist2, axis=2)  # (G, M)
    g, q = np.arange(flat.shape[0])[:, None], np.arange(flat.shape[1])[None, :]
    s = line.s_m[seg[g, k]] + t[g, q, k] * np.sqrt(dd[g, k])
    return s.reshape(pts.shape[:-1]), np.sqrt(dist2[g, q, k]).reshape(pts.shape[:-1])


def lane_keeping(geo: EgoGeometry, area: EgoArea, centerline_dev_m: np.ndarray, cfg: ScorerConfig) -> np.ndarray:
    """LK in {0, 1}: 0 once 20 consecutive non-intersection samples are > 0.5 m off the centerline.

    Intersection samples are skipped: they neither extend nor reset the run (§5.3).
    """
    skip = area.center_in_intersection
    exceed = (centerline_dev_m > cfg.lk_max_deviation_m) & ~skip
    reset = ~(centerline_dev_m > cfg.lk_max_deviation_m) & ~skip
    n_t = exceed.shape[1]
    count = np.cumsum(exceed, axis=1)
    last_reset = np.maximum.accumulate(np.where(reset, np.arange(n_t), -1), axis=1)
    base = np.where(last_reset >= 0, np.take_along_axis(count, np.maximum(last_reset, 0), axis=1), 0)
    run = count - base
    return np.where((run >= cfg.lk_steps).any(axis=1), 0.0, 1.0)
