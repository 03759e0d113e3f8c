"""Closed-set intersection tests the scorer needs beyond box-box overlap (numpy, no shapely).

* :func:`segment_hits_box`: a segment against an oriented box (NC "front bumper" test, §4.1).
* :func:`boxes_hit_polygons`: an oriented box against an arbitrary map polygon of a
  :class:`~cosim.geometry.polygons.PolygonIndex` (TLC, §5.2).

Both follow shapely ``intersects`` (closed sets: touching counts). Predicates are plain floating
point (not robust), which differs from shapely only for exactly degenerate configurations.
All functions are vectorised over K pairs.
"""

from __future__ import annotations

import numpy as np

from cosim.arrays import fold
from cosim.geometry.polygons import PolygonIndex

__all__ = ["boxes_hit_polygons", "points_in_polygon_pairs", "segment_hits_box", "segments_intersect"]


def _to_box_frame(pts: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """``(K, ..., 2)`` world points -> box-local (along, left) coordinates of ``boxes (K, 5)``."""
    shape = (boxes.shape[0],) + (1,) * (pts.ndim - 2)
    c = np.cos(boxes[:, 2]).reshape(shape)
    s = np.sin(boxes[:, 2]).reshape(shape)
    dx = pts[..., 0] - boxes[:, 0].reshape(shape)
    dy = pts[..., 1] - boxes[:, 1].reshape(shape)
    return np.stack([c * dx + s * dy, -s * dx + c * dy], axis=-1)


def segment_hits_box(a: np.ndarray, b: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """Closed segment ``a -> b`` vs closed oriented box, pairwise.

    Args: a, b ``(K, 2)`` segment ends; boxes ``(K, 5)`` rows (cx, cy, yaw, length, width).
    Returns: ``(K,)`` bool. Slab (Liang-Barsky) clipping in the box frame.
    """
    pa = _to_box_frame(a[:, None, :], boxes)[:, 0]
    pb = _to_box_frame(b[:, None, :], boxes)[:, 0]
    half = 0.5 * boxes[:, 3:5]
    d = pb - pa
    lo = np.zeros(a.shape[0])
    hi = np.ones(a.shape[0])
    ok = np.ones(a.shape[0], dtype=bool)
    with np.errstate(divide="ignore", invalid="ignore"):
        for k in range(2):
            flat = d[:, k] == 0.0
            ok &= ~flat | (np.abs(pa[:, k]) <= half[:, k])
            t0 = (-half[:, k] - pa[:, k]) / d[:, k]
            t1 = (half[:, k] - pa[:, k]) / d[:, k]
            lo = np.where(flat, lo, np.maximum(lo, np.minimum(t0, t1)))
            hi = np.where(flat, hi, np.minimum(hi, np.maximum(t0, t1)))
    return ok & (lo <= hi)


def _orient(ax, ay, bx, by, cx, cy):
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


def _on_segment(ax, ay, bx, by, cx, cy):
    """c within the bounding box of segment a-b (call only where c is collinear)."""
    in_x = (np.minimum(ax, bx) <= cx) & (cx <= np.maximum(ax, bx))
    return in_x & (np.minimum(ay, by) <= cy) & (cy <= np.maximum(ay, by))


def segments_intersect(p1: np.ndarray, p2: np.ndarray, q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """Closed segments p1-p2 and q1-q2 share a point; arrays ``(..., 2)`` broadcast -> ``(...)`` bool."""
    p1x, p1y, p2x, p2y = p1[..., 0], p1[..., 1], p2[..., 0], p2[..., 1]
    q1x, q1y, q2x, q2y = q1[..., 0], q1[..., 1], q2[..., 0], q2[..., 1]
    d1 = _orient(q1x, q1y, q2x, q2y, p1x, p1y)
    d2 = _orient(q1x, q1y, q2x, q2y, p2x, p2y)
    d3 = _orient(p1x, p1y, p2x, p2y, q1x, q1y)
    d4 = _orient(p1x, p1y, p2x, p2y, q2x, q2y)
    proper = (((d1 > 0) & (d2 < 0)) | ((d1 < 0) & (d2 > 0))) & (((d3 > 0) & (d4 < 0)) | ((d3 < 0) & (d4 > 0)))
    touch = (
        ((d1 == 0) & _on_segment(q1x, q1y, q2x, q2y, p1x, p1y))
        | ((d2 == 0) & _on_segment(q1x, q1y, q2x, q2y, p2x, p2y))
        | ((d3 == 0) & _on_segment(p1x, p1y, p2x, p2y, q1x, q1y))
        | ((d4 == 0) & _on_segment(p1x, p1y, p2x, p2y, q2x, q2y))
    )
    return proper | touch


def _ragged(index: PolygonIndex, poly: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Edges of polygons ``poly (K,)`` -> (pair (M,), edge (M,), first edge position per pair (K,))."""
    n_e = index.offsets[poly + 1] - index.offsets[poly]
    pair = np.repeat(np.arange(poly.shape[0]), n_e)
    first = np.cumsum(n_e) - n_e
    edge = np.arange(pair.shape[0]) - np.repeat(first, n_e) + np.repeat(index.offsets[poly], n_e)
    return pair, edge, first


def points_in_polygon_pairs(pts: np.ndarray, poly: np.ndarray, index: PolygonIndex) -> np.ndarray:
    """Point ``pts[k] (K, 2)`` inside polygon ``poly[k]`` of ``index`` (even-odd crossing rule).

    Points exactly on an edge may go either way; callers pair this with an inclusive edge test.
    """
    out = np.zeros(poly.shape[0], dtype=bool)
    if poly.shape[0] == 0:
        return out
    pair, e, first = _ragged(index, poly)
    if pair.shape[0] == 0:
        return out
    px, py = pts[pair, 0], pts[pair, 1]
    y0, y1 = index.edge_y0[e], index.edge_y1[e]
    straddle = (y0 > py) != (y1 > py)
    with np.errstate(divide="ignore", invalid="ignore"):
        cross = straddle & (px < index.edge_dx[e] * (py - y0) / index.edge_dy[e] + index.edge_x0[e])
    has = np.diff(np.append(first, pair.shape[0])) > 0
    out[has] = np.bitwise_xor.reduceat(cross, first[has])
    return out


def boxes_hit_polygons(corners: np.ndarray, boxes: np.ndarray, poly: np.ndarray, index: PolygonIndex) -> np.ndarray:
    """Closed oriented box vs closed map polygon, pairwise (shapely ``intersects``).

    Args:
        corners: ``(K, 4, 2)`` box corners (any ring order); boxes: ``(K, 5)`` the same boxes as rows.
        poly: ``(K,)`` polygon ids of ``index``.
    Returns: ``(K,)`` bool: some box edge meets some polygon edge, or a polygon vertex lies in the
    box, or a box corner lies in the polygon.
    """
    k = poly.shape[0]
    out = np.zeros(k, dtype=bool)
    if k == 0:
        return out
    # Broad phase: axis-aligned bounding boxes.
    b = index.bbox[poly]
    cmin, cmax = fold(np.minimum, corners, axis=1), fold(np.maximum, corners, axis=1)
    cand = (cmin[:, 0] <= b[:, 2]) & (cmax[:, 0] >= b[:, 0]) & (cmin[:, 1] <= b[:, 3]) & (cmax[:, 1] >= b[:, 1])
    ci = np.flatnonzero(cand)
    if ci.shape[0] == 0:
        return out
    pair, e, first = _ragged(index, poly[ci])
    hit = np.zeros(ci.shape[0], dtype=bool)
    if pair.shape[0]:
        # (M, 4): every polygon edge against the 4 box edges.
        c = corners[ci][pair]  # (M, 4, 2)
        c_next = np.roll(c, -1, axis=1)
        q1 = np.stack([index.edge_x0[e], index.edge_y0[e]], -1)[:, None, :]
        q2 = np.stack([index.edge_x1[e], index.edge_y1[e]], -1)[:, None, :]
        edge_hit = segments_intersect(c, c_next, q1, q2).any(axis=1)
        # Polygon vertex (edge start) inside the closed box.
        local = _to_box_frame(q1, boxes[ci][pair])[:, 0]
        half = 0.5 * boxes[ci][pair][:, 3:5]
        vert_in = (np.abs(local[:, 0]) <= half[:, 0]) & (np.abs(local[:, 1]) <= half[:, 1])
        any_hit = edge_hit | vert_in
        has = np.diff(np.append(first, pair.shape[0])) > 0
        hit[has] = np.logical_or.reduceat(any_hit, first[has])
    rest = np.flatnonzero(~hit)
    if rest.shape[0]:
        # Box entirely inside the polygon: one corner strictly inside suffices.
        hit[rest] = points_in_polygon_pairs(corners[ci[rest], 0], poly[ci[rest]], index)
    out[ci] = hit
    return out
