"""Map-compliance metrics: DAC (§4.2), DDC (§5.1 / §4.6), TLC (§5.2) and LK (§5.3).

Every function returns a ``(B,)`` float64 array.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from cosim.scoring.config import ScorerConfig
from cosim.scoring.ego_area import EgoArea, EgoGeometry
from cosim.scoring.scene import ScoringAgents, ScoringMap
from cosim.scoring.shapes import boxes_hit_polygons

__all__ = [
    "centerline_distance_m",
    "drivable_area_compliance",
    "driving_direction_compliance",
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
    step = np.zeros(geo.center.shape[:2])
    step[:, 1:] = np.linalg.norm(np.diff(geo.center, axis=1), axis=-1)
    keep = area.oncoming
    if exclude_intersections:
        keep = keep & ~area.center_in_intersection
    step = np.where(keep, step, 0.0)
    worst = (step @ _window_matrix(step.shape[1], cfg.ddc_horizon_steps)).max(axis=1)
    return np.where(worst < cfg.ddc_compliance_m, 1.0, np.where(worst < cfg.ddc_violation_m, 0.5, 0.0))


def traffic_light_compliance(geo: EgoGeometry, area: EgoArea, agents: ScoringAgents, smap: ScoringMap) -> np.ndarray:
    """TLC: 0 if the ego box intersects a red-light polygon at any t (no t = 0 exemption)."""
    n_b, n_t = geo.center.shape[:2]
    out = np.ones(n_b)
    red = agents.red_light[:n_t]
    if not red.any():
        return out
    # Cheap exact hit: a corner strictly inside a red polygon (pairs from the ego-area query).
    cs, cp = area.corner_state, area.corner_poly
    inside = red[cs % n_t, cp]
    out[np.unique(cs[inside] // n_t)] = 0.0
    # Remaining proposals: full box-vs-polygon test against the red polygons of each frame.
    todo = np.flatnonzero(out > 0.0)
    if todo.shape[0] == 0:
        return out
    t_idx, p_idx = np.nonzero(red)
    b = np.repeat(todo, t_idx.shape[0])
    t = np.tile(t_idx, todo.shape[0])
    p = np.tile(p_idx, todo.shape[0])
    hit = boxes_hit_polygons(geo.corners[b, t], geo.boxes[b, t], p, smap.index)
    out[np.unique(b[hit])] = 0.0
    return out


def centerline_distance_m(points: np.ndarray, smap: ScoringMap) -> tuple[np.ndarray, np.ndarray]:
    """``(..., 2)`` points -> (arc length s (...), distance to the centerline (...)).

    Uses :meth:`Polyline.project` restricted to an arc-length window that provably contains every
    point's nearest segment: with the points' bounding circle (centre c, radius r) and
    D = dist(c, line), no segment farther than D + 2r from c can be nearest to any point.
    """
    line = smap.centerline
    pts = np.asarray(points, dtype=np.float64)
    flat = pts.reshape(-1, 2)
    lo, hi = flat.min(axis=0), flat.max(axis=0)
    c = 0.5 * (lo + hi)
    r = 0.5 * float(np.hypot(*(hi - lo)))
    a = line.points[:-1]
    d = line.points[1:] - a
    dd = np.maximum((d * d).sum(-1), 1e-12)
    u = np.clip(((c - a) * d).sum(-1) / dd, 0.0, 1.0)
    dist_c = np.hypot(*(a + u[:, None] * d - c).T)
    near = np.flatnonzero(dist_c <= dist_c.min() + 2.0 * r + 1e-9)
    s_range = (float(line.s_m[near[0]]), float(line.s_m[near[-1] + 1]))
    s, lat = line.project(flat, s_range_m=s_range)
    return s.reshape(pts.shape[:-1]), np.abs(lat).reshape(pts.shape[:-1])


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
