"""Grid-indexed exact point-in-polygon index (pure numpy, no shapely).

The scorer's per-timestep ego-area flags (navsim-metrics §3) need, for every ego corner / centre,
*which* map polygons contain it (drivable-area union, multiple lanes, on-route lanes). The index
hashes each polygon's bounding box into a uniform grid of ``cell_m`` cells (sparse: only occupied
cells are stored) and, at query time, runs an even-odd crossing-number test of every point against
only the polygons registered in its cell, vectorised over all (candidate pair × edge) rows at once.

Semantics match ``shapely`` ``contains`` (as used by NAVSIM's ``shapely.vectorized.contains``):
a point is reported only if it is *strictly* inside; a point within ``boundary_eps_m`` of any edge
of a polygon is outside that polygon. Polygons may be non-convex, closed (last vertex == first) or
open; holes are not supported (SUMO lane/junction shapes have none). Self-intersecting rings follow
the even-odd rule.

Everything is immutable after :meth:`PolygonIndex.build`: the arrays are flagged read-only.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

__all__ = ["Membership", "PolygonIndex"]


def _readonly(a: np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(a)
    a.setflags(write=False)
    return a


def _ragged_arange(starts: np.ndarray, counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Concatenation of ``arange(starts[i], starts[i] + counts[i])``.

    Returns ``(owner (M,), values (M,))`` with ``M = counts.sum()``; ``owner`` is the segment index i.
    """
    total = int(counts.sum())
    owner = np.repeat(np.arange(counts.shape[0]), counts)
    seg_first = np.cumsum(counts) - counts  # position of each segment's first element
    values = np.arange(total) + np.repeat(starts - seg_first, counts)
    return owner, values


@dataclass(frozen=True, eq=False)
class Membership:
    """Sparse (point, polygon) containment result, sorted by point then polygon.

    Attributes:
        point_idx: ``(K,)`` int64, index into the queried points.
        poly_idx: ``(K,)`` int64, index of a polygon that strictly contains that point.
        n_points: Q, number of queried points.
        n_polygons: P, number of polygons in the index.
    """

    point_idx: np.ndarray
    poly_idx: np.ndarray
    n_points: int
    n_polygons: int

    def _select(self, poly_mask: np.ndarray | None) -> np.ndarray:
        if poly_mask is None:
            return self.point_idx
        poly_mask = np.asarray(poly_mask, dtype=bool)
        if poly_mask.shape != (self.n_polygons,):
            raise ValueError(f"poly_mask must have shape ({self.n_polygons},), got {poly_mask.shape}")
        return self.point_idx[poly_mask[self.poly_idx]]

    def any(self, poly_mask: np.ndarray | None = None) -> np.ndarray:
        """``(Q,)`` bool: point lies in at least one polygon (of ``poly_mask`` ``(P,)`` bool, if given)."""
        out = np.zeros(self.n_points, dtype=bool)
        out[self._select(poly_mask)] = True
        return out

    def count(self, poly_mask: np.ndarray | None = None) -> np.ndarray:
        """``(Q,)`` int64: number of (masked) polygons containing each point."""
        return np.bincount(self._select(poly_mask), minlength=self.n_points).astype(np.int64)

    def point_offsets(self) -> np.ndarray:
        """``(Q+1,)`` CSR offsets: pairs of point q are ``[offsets[q], offsets[q+1])``."""
        return np.concatenate([[0], np.cumsum(np.bincount(self.point_idx, minlength=self.n_points))])

    def polygons_of(self, q: int) -> np.ndarray:
        """Sorted polygon ids containing point ``q``."""
        lo, hi = np.searchsorted(self.point_idx, [q, q + 1])
        return self.poly_idx[lo:hi]

    def dense(self) -> np.ndarray:
        """``(Q, P)`` bool matrix (only for small Q·P)."""
        out = np.zeros((self.n_points, self.n_polygons), dtype=bool)
        out[self.point_idx, self.poly_idx] = True
        return out


@dataclass(frozen=True, eq=False)
class PolygonIndex:
    """Immutable grid index over P polygons with E edges in total.

    Attributes (all read-only numpy arrays):
        cell_m: grid cell size in metres.
        boundary_eps_m: points closer than this to an edge count as outside that polygon.
        origin: ``(2,)`` lower-left corner of the grid (min over all polygon vertices).
        n_cols, n_rows: grid extent in cells; cell key = ``row * n_cols + col``.
        vertices: ``(E, 2)`` all ring vertices (open rings, closing vertex dropped), concatenated.
        offsets: ``(P+1,)`` polygon i owns vertices / edges ``[offsets[i], offsets[i+1])``.
        edge_x0, edge_y0, edge_x1, edge_y1, edge_dx, edge_dy, edge_len2: ``(E,)`` edge i runs from
            vertex i to the next vertex of the same ring (wrapping).
        bbox: ``(P, 4)`` (xmin, ymin, xmax, ymax); +inf/-inf for empty polygons.
        cell_keys: ``(C,)`` int64 sorted keys of occupied cells.
        cell_offsets: ``(C+1,)`` CSR offsets into ``cell_polys``.
        cell_polys: ``(M,)`` int64 polygon ids per cell, ascending within a cell.
    """

    cell_m: float
    boundary_eps_m: float
    origin: np.ndarray
    n_cols: int
    n_rows: int
    vertices: np.ndarray
    offsets: np.ndarray
    edge_x0: np.ndarray
    edge_y0: np.ndarray
    edge_x1: np.ndarray
    edge_y1: np.ndarray
    edge_dx: np.ndarray
    edge_dy: np.ndarray
    edge_len2: np.ndarray
    bbox: np.ndarray
    cell_keys: np.ndarray
    cell_offsets: np.ndarray
    cell_polys: np.ndarray

    # ------------------------------------------------------------------ build
    @classmethod
    def build(
        cls,
        polygons: Sequence[np.ndarray],
        cell_m: float = 20.0,
        boundary_eps_m: float = 1e-9,
    ) -> "PolygonIndex":
        """Build the index.

        Args:
            polygons: P arrays of shape ``(Ni, 2)``; closed (last == first) or open rings, any
                orientation, convex or not. Rings with fewer than 3 distinct vertices contain nothing.
            cell_m: grid cell size (m).
            boundary_eps_m: boundary tolerance (m), see class docstring.
        """
        if not cell_m > 0:
            raise ValueError("cell_m must be > 0")
        rings = []
        for i, poly in enumerate(polygons):
            v = np.asarray(poly, dtype=np.float64).reshape(-1, 2)
            if not np.all(np.isfinite(v)):
                raise ValueError(f"polygon {i} has non-finite coordinates")
            if v.shape[0] >= 2 and np.array_equal(v[0], v[-1]):
                v = v[:-1]
            rings.append(v)
        n_poly = len(rings)
        counts = np.array([r.shape[0] for r in rings], dtype=np.int64)
        offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        verts = np.concatenate(rings, axis=0) if n_poly and offsets[-1] else np.zeros((0, 2))

        # Edge i: vertex i -> next vertex of the same ring (last wraps to the first).
        nxt = np.arange(1, verts.shape[0] + 1, dtype=np.int64)
        nonempty = counts > 0
        nxt[offsets[1:][nonempty] - 1] = offsets[:-1][nonempty]
        x0, y0 = verts[:, 0].copy(), verts[:, 1].copy()
        x1, y1 = verts[nxt, 0], verts[nxt, 1]
        dx, dy = x1 - x0, y1 - y0
        len2 = dx * dx + dy * dy

        bbox = np.empty((n_poly, 4))
        bbox[:, :2], bbox[:, 2:] = np.inf, -np.inf
        if verts.shape[0]:
            starts = offsets[:-1][nonempty]
            bbox[nonempty, 0] = np.minimum.reduceat(x0, starts)
            bbox[nonempty, 1] = np.minimum.reduceat(y0, starts)
            bbox[nonempty, 2] = np.maximum.reduceat(x0, starts)
            bbox[nonempty, 3] = np.maximum.reduceat(y0, starts)
            origin = verts.min(axis=0)
            extent = verts.max(axis=0) - origin
        else:
            origin = np.zeros(2)
            extent = np.zeros(2)
        n_cols = int(np.floor(extent[0] / cell_m)) + 1
        n_rows = int(np.floor(extent[1] / cell_m)) + 1

        # Register each polygon in every cell its bounding box touches.
        ids = np.flatnonzero(nonempty)
        c0 = np.floor((bbox[ids, 0] - origin[0]) / cell_m).astype(np.int64)
        r0 = np.floor((bbox[ids, 1] - origin[1]) / cell_m).astype(np.int64)
        c1 = np.minimum(np.floor((bbox[ids, 2] - origin[0]) / cell_m).astype(np.int64), n_cols - 1)
        r1 = np.minimum(np.floor((bbox[ids, 3] - origin[1]) / cell_m).astype(np.int64), n_rows - 1)
        ncx, ncy = c1 - c0 + 1, r1 - r0 + 1
        owner, local = _ragged_arange(np.zeros_like(ncx), ncx * ncy)
        keys = (r0[owner] + local // ncx[owner]) * n_cols + (c0[owner] + local % ncx[owner])
        entry_poly = ids[owner]
        order = np.lexsort((entry_poly, keys))
        keys, entry_poly = keys[order], entry_poly[order]
        cell_keys, first = np.unique(keys, return_index=True)
        cell_offsets = np.concatenate([first, [keys.shape[0]]]).astype(np.int64)

        return cls(
            cell_m=float(cell_m),
            boundary_eps_m=float(boundary_eps_m),
            origin=_readonly(origin.astype(np.float64)),
            n_cols=n_cols,
            n_rows=n_rows,
            vertices=_readonly(verts),
            offsets=_readonly(offsets),
            edge_x0=_readonly(x0),
            edge_y0=_readonly(y0),
            edge_x1=_readonly(x1),
            edge_y1=_readonly(y1),
            edge_dx=_readonly(dx),
            edge_dy=_readonly(dy),
            edge_len2=_readonly(len2),
            bbox=_readonly(bbox),
            cell_keys=_readonly(cell_keys.astype(np.int64)),
            cell_offsets=_readonly(cell_offsets),
            cell_polys=_readonly(entry_poly.astype(np.int64)),
        )

    # ------------------------------------------------------------ accessors
    @property
    def n_polygons(self) -> int:
        return self.offsets.shape[0] - 1

    def __len__(self) -> int:
        return self.n_polygons

    def polygon(self, i: int) -> np.ndarray:
        """``(Ni, 2)`` open ring of polygon ``i`` (closing vertex dropped)."""
        return self.vertices[self.offsets[i] : self.offsets[i + 1]]

    # ---------------------------------------------------------------- query
    def _cell_slots(self, keys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Keys ``(n,)`` -> CSR ``(start (n,), count (n,))`` into ``cell_polys`` (count 0 if empty)."""
        slot = np.searchsorted(self.cell_keys, keys)
        slot_c = np.minimum(slot, self.cell_keys.shape[0] - 1)
        hit = (slot < self.cell_keys.shape[0]) & (self.cell_keys[slot_c] == keys)
        start = self.cell_offsets[slot_c]
        count = np.where(hit, self.cell_offsets[slot_c + 1] - start, 0)
        return start, count

    def _candidates(self, pts: np.ndarray, poly_mask: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
        """``(Q, 2)`` -> candidate pairs ``(pt (K,), poly (K,))`` whose bbox strictly contains the point."""
        empty = np.zeros(0, dtype=np.int64)
        if self.cell_keys.shape[0] == 0 or pts.shape[0] == 0:
            return empty, empty
        with np.errstate(invalid="ignore"):
            col = np.floor((pts[:, 0] - self.origin[0]) / self.cell_m)
            row = np.floor((pts[:, 1] - self.origin[1]) / self.cell_m)
            ok = (col >= 0) & (col < self.n_cols) & (row >= 0) & (row < self.n_rows)  # NaN -> False
        q_ok = np.flatnonzero(ok)
        keys = row[q_ok].astype(np.int64) * self.n_cols + col[q_ok].astype(np.int64)
        start, count = self._cell_slots(keys)
        owner, slots = _ragged_arange(start, count)
        cand_pt = q_ok[owner]
        cand_poly = self.cell_polys[slots]
        px, py = pts[cand_pt, 0], pts[cand_pt, 1]
        b = self.bbox[cand_poly]
        keep = (px > b[:, 0]) & (px < b[:, 2]) & (py > b[:, 1]) & (py < b[:, 3])
        if poly_mask is not None:
            keep &= poly_mask[cand_poly]
        return cand_pt[keep], cand_poly[keep]

    def _strictly_inside(self, pts: np.ndarray, cand_pt: np.ndarray, cand_poly: np.ndarray) -> np.ndarray:
        """Exact even-odd test for candidate pairs ``(K,)`` -> ``(K,)`` bool, all pairs × edges at once."""
        n_e = self.offsets[cand_poly + 1] - self.offsets[cand_poly]
        pair, e = _ragged_arange(self.offsets[cand_poly], n_e)
        px = pts[cand_pt[pair], 0]
        py = pts[cand_pt[pair], 1]
        x0, y0, y1 = self.edge_x0[e], self.edge_y0[e], self.edge_y1[e]
        dx, dy = self.edge_dx[e], self.edge_dy[e]
        straddle = (y0 > py) != (y1 > py)
        rel_x, rel_y = px - x0, py - y0
        with np.errstate(divide="ignore", invalid="ignore"):
            # Same expression as the classic PNPOLY test; dy != 0 wherever straddle is True.
            crossing = straddle & (px < dx * rel_y / dy + x0)
            # Distance from the point to the edge segment, for the boundary rule.
            len2 = self.edge_len2[e]
            t = np.clip((rel_x * dx + rel_y * dy) / len2, 0.0, 1.0)
            t[len2 == 0.0] = 0.0
        ex, ey = rel_x - t * dx, rel_y - t * dy
        on_edge = ex * ex + ey * ey <= self.boundary_eps_m * self.boundary_eps_m
        first = np.cumsum(n_e) - n_e  # every candidate has >= 1 edge
        odd = np.bitwise_xor.reduceat(crossing, first)
        on_boundary = np.logical_or.reduceat(on_edge, first)
        return odd & ~on_boundary

    def query(self, points: np.ndarray, poly_mask: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """All (point, polygon) pairs with the point strictly inside the polygon.

        Args:
            points: ``(Q, 2)`` (any leading shape ``(..., 2)`` is flattened; indices refer to the
                flattened order). Non-finite points are inside nothing.
            poly_mask: optional ``(P,)`` bool; only these polygons are tested.

        Returns:
            ``(point_idx (K,), poly_idx (K,))`` int64, sorted by point then polygon.
        """
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        if poly_mask is not None:
            poly_mask = np.asarray(poly_mask, dtype=bool)
            if poly_mask.shape != (self.n_polygons,):
                raise ValueError(f"poly_mask must have shape ({self.n_polygons},), got {poly_mask.shape}")
        cand_pt, cand_poly = self._candidates(pts, poly_mask)
        if cand_pt.shape[0] == 0:
            return cand_pt, cand_poly
        inside = self._strictly_inside(pts, cand_pt, cand_poly)
        return cand_pt[inside], cand_poly[inside]

    def membership(self, points: np.ndarray, poly_mask: np.ndarray | None = None) -> Membership:
        """:meth:`query` wrapped as a :class:`Membership` (``n_points`` = number of points given)."""
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        pi, gi = self.query(pts, poly_mask)
        return Membership(point_idx=pi, poly_idx=gi, n_points=pts.shape[0], n_polygons=self.n_polygons)

    def contains_any(self, points: np.ndarray, poly_mask: np.ndarray | None = None) -> np.ndarray:
        """``(..., 2)`` points -> ``(...)`` bool: strictly inside at least one polygon of ``poly_mask``."""
        pts = np.asarray(points, dtype=np.float64)
        out = np.zeros(pts.size // 2, dtype=bool)
        out[self.query(pts, poly_mask)[0]] = True
        return out.reshape(pts.shape[:-1])

    def polygon_ids_near(self, xy: np.ndarray, radius_m: float) -> np.ndarray:
        """Sorted ids ``(K,)`` of polygons within ``radius_m`` of point ``xy`` ``(2,)``.

        Exact: a polygon is returned if the closed disc of radius ``radius_m`` intersects it (the
        point is inside it, or its boundary is within ``radius_m``), like shapely ``intersects`` with
        a buffered point.
        """
        x, y = float(xy[0]), float(xy[1])
        r = float(radius_m)
        empty = np.zeros(0, dtype=np.int64)
        if self.cell_keys.shape[0] == 0 or not r >= 0:
            return empty
        c_lo = max(int(np.floor((x - r - self.origin[0]) / self.cell_m)), 0)
        c_hi = min(int(np.floor((x + r - self.origin[0]) / self.cell_m)), self.n_cols - 1)
        r_lo = max(int(np.floor((y - r - self.origin[1]) / self.cell_m)), 0)
        r_hi = min(int(np.floor((y + r - self.origin[1]) / self.cell_m)), self.n_rows - 1)
        if c_lo > c_hi or r_lo > r_hi:
            return empty
        rows, cols = np.meshgrid(np.arange(r_lo, r_hi + 1), np.arange(c_lo, c_hi + 1), indexing="ij")
        start, count = self._cell_slots((rows * self.n_cols + cols).ravel())
        cand = np.unique(self.cell_polys[_ragged_arange(start, count)[1]])
        b = self.bbox[cand]
        gx = np.maximum(np.maximum(b[:, 0] - x, x - b[:, 2]), 0.0)
        gy = np.maximum(np.maximum(b[:, 1] - y, y - b[:, 3]), 0.0)
        cand = cand[gx * gx + gy * gy <= r * r]
        if cand.shape[0] == 0:
            return empty
        # Boundary within r?
        n_e = self.offsets[cand + 1] - self.offsets[cand]
        _, e = _ragged_arange(self.offsets[cand], n_e)
        rel_x, rel_y = x - self.edge_x0[e], y - self.edge_y0[e]
        dx, dy, len2 = self.edge_dx[e], self.edge_dy[e], self.edge_len2[e]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.clip((rel_x * dx + rel_y * dy) / len2, 0.0, 1.0)
            t[len2 == 0.0] = 0.0
        ex, ey = rel_x - t * dx, rel_y - t * dy
        close = np.logical_or.reduceat(ex * ex + ey * ey <= r * r, np.cumsum(n_e) - n_e)
        # Otherwise only if the point is inside.
        far = cand[~close]
        if far.shape[0]:
            pt = np.array([[x, y]])
            inside = self._strictly_inside(pt, np.zeros(far.shape[0], dtype=np.int64), far)
            close[~close] = inside
        return cand[close]
