"""Grid-indexed exact point-in-polygon index (pure numpy, no shapely).

The scorer's per-timestep ego-area flags (navsim-metrics §3) need, for every ego corner / centre,
*which* map polygons contain it (drivable-area union, multiple lanes, on-route lanes). The index
registers each polygon in the cells of a uniform ``cell_m`` grid that it fills or whose
neighbourhood its boundary crosses (sparse: only occupied cells are stored; see
:mod:`cosim.geometry.cells`). A point in a filled cell is inside without a test; a point in a cell
that one edge of the polygon crosses is inside by the side of that edge's line decided when the index
was built (and the boundary rule for that edge); one in a cell two edges come near (a corner) by its sides
of the two lines, whose four answers the build decided (:mod:`cosim.geometry.corners`); only the pairs whose
cell more edges come near run the even-odd crossing-number test, vectorised over all (candidate pair × edge)
rows at once.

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

from cosim.arrays import unique
from cosim.geometry.cells import (cell_margin_m, classify_cells, corner_sides, even_odd_inside, half_plane_inside,
                                  ragged_arange as _ragged_arange, row_bands)
from cosim.geometry.corners import two_edge_inside, two_edge_tables

__all__ = ["Membership", "PolygonIndex"]


def _readonly(a: np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(a)
    a.setflags(write=False)
    return a


AUTO_CELL_M = 1.0  # fine enough that most ego corners in a lane fall in cells the lane fills
MAX_BBOX_CELLS = 4_000_000
DENSE_CELLS = 4_000_000  # a dense CSR table of the grid up to this size (16 MB)


def _dense_starts(keys: np.ndarray, n_cells: int) -> np.ndarray:
    """Sorted entry keys ``(M,)`` -> ``(n_cells + 1,)`` CSR offsets, or empty above DENSE_CELLS."""
    if n_cells > DENSE_CELLS:
        return np.zeros(0, np.int64)
    return np.concatenate([[0], np.cumsum(np.bincount(keys, minlength=n_cells))]).astype(np.int32)


def _csr_slots(dense_start: np.ndarray, keys_sorted: np.ndarray, offsets: np.ndarray, keys: np.ndarray
               ) -> tuple[np.ndarray, np.ndarray]:
    """Keys ``(n,)`` -> CSR ``(start (n,), count (n,))`` (count 0 for a key with no entry): two gathers from
    the dense table where there is one, else a sorted search of the occupied keys."""
    if dense_start.shape[0]:
        start = dense_start[keys]
        return start, dense_start[keys + 1] - start
    if keys_sorted.shape[0] == 0:
        return np.zeros(keys.shape[0], np.int64), np.zeros(keys.shape[0], np.int64)
    slot = np.minimum(np.searchsorted(keys_sorted, keys), keys_sorted.shape[0] - 1)
    hit = keys_sorted[slot] == keys
    start = offsets[slot]
    return start, np.where(hit, offsets[slot + 1] - start, 0)


def _auto_cell_m(bbox: np.ndarray) -> float:
    """The smallest cell from AUTO_CELL_M up (x 1.5 steps) at which the ``(P, 4)`` boxes cover <= MAX_BBOX_CELLS."""
    w, h = bbox[:, 2] - bbox[:, 0], bbox[:, 3] - bbox[:, 1]
    c = AUTO_CELL_M
    while ((np.floor(w / c) + 2) * (np.floor(h / c) + 2)).sum() > MAX_BBOX_CELLS:
        c *= 1.5
    return c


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
        cell_full: ``(M,)`` bool: the polygon fills that cell (every point strictly inside).
        cell_edge, cell_side: ``(M,)`` the polygon's only edge near that cell and the side of its line that is
            inside (+1 left, -1 right; cosim.geometry.cells.classify_cells), 2 where two edges are near (cell_edge
            and cell_edge2) and cell_table's bits answer (cosim.geometry.corners), or 0 where the exact test decides.
        cell_edge2, cell_table: ``(M,)`` the second near edge and the table of a two-edge entry (0 elsewhere).
        cell_start: ``(n_rows * n_cols + 1,)`` CSR offsets of every cell of the grid into
            ``cell_polys`` when the grid has at most DENSE_CELLS cells (else empty: a sorted search).
        band_keys, band_offsets, band_edges: CSR of the edges of polygon p that a point in grid row r
            can be crossed or touched by (key ``p * n_rows + r``, sorted); band_start: its dense form
            ``(P * n_rows + 1,)`` when that is at most DENSE_CELLS long (else empty).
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
    cell_full: np.ndarray
    cell_edge: np.ndarray
    cell_side: np.ndarray
    cell_edge2: np.ndarray
    cell_table: np.ndarray
    cell_start: np.ndarray
    band_keys: np.ndarray
    band_offsets: np.ndarray
    band_edges: np.ndarray
    band_start: np.ndarray

    # ------------------------------------------------------------------ build
    @classmethod
    def build(
        cls,
        polygons: Sequence[np.ndarray],
        cell_m: float | None = None,
        boundary_eps_m: float = 1e-9,
        classified: dict | None = None,
    ) -> "PolygonIndex":
        """Build the index.

        Args:
            polygons: P arrays of shape ``(Ni, 2)``; closed (last == first) or open rings, any
                orientation, convex or not. Rings with fewer than 3 distinct vertices contain nothing.
            cell_m: grid cell size (m); None: AUTO_CELL_M, grown until the polygons' bounding boxes
                cover at most MAX_BBOX_CELLS cells (the build's memory bound).
            boundary_eps_m: boundary tolerance (m), see class docstring.
            classified: :meth:`classified` of an index built from the same polygons and arguments (kept on
                disk, cosim.scoring.layers): the cell and band classification, the costly part, is not redone.
        """
        if cell_m is not None and not cell_m > 0:
            raise ValueError("cell_m must be > 0")
        # all rings at once (a per-polygon check cost ~0.3 s on a 20 x 20 grid's 17,952 polygons)
        arrs = [np.asarray(poly, dtype=np.float64).reshape(-1, 2) for poly in polygons]
        n_poly = len(arrs)
        given = np.array([a.shape[0] for a in arrs], dtype=np.int64)
        flat = np.concatenate(arrs, axis=0) if n_poly and given.sum() else np.zeros((0, 2))
        bad = ~np.isfinite(flat).all(axis=1)
        if bad.any():
            first = int(np.searchsorted(np.cumsum(given), np.flatnonzero(bad)[0], side="right"))
            raise ValueError(f"polygon {first} has non-finite coordinates")
        ends = np.cumsum(given)
        two = given >= 2  # a closed ring (last == first) drops its closing vertex
        closed = np.zeros(n_poly, bool)
        closed[two] = (flat[(ends - given)[two]] == flat[ends[two] - 1]).all(axis=1)
        keep = np.ones(flat.shape[0], bool)
        keep[ends[closed] - 1] = False
        counts = given - closed
        offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        verts = flat[keep] if offsets[-1] else np.zeros((0, 2))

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
        if cell_m is None:
            cell_m = _auto_cell_m(bbox[nonempty])
        n_cols = int(np.floor(extent[0] / cell_m)) + 1
        n_rows = int(np.floor(extent[1] / cell_m)) + 1
        edges = (x0, y0, y1, dx, dy, len2)
        if classified is None:
            keys, entry_poly, full, entry_edge, side, pair = classify_cells(offsets, edges, x1, origin, cell_m, n_cols,
                                                                            n_rows, boundary_eps_m)
            cell_keys, first = np.unique(keys, return_index=True)
            cell_offsets = np.concatenate([first, [keys.shape[0]]]).astype(np.int64)
            edge_poly = np.repeat(np.arange(n_poly), counts)
            b_keys, b_edges = row_bands(y0, y1, edge_poly, origin, cell_m, n_rows, cell_margin_m(boundary_eps_m, cell_m))
            band_keys, b_first = np.unique(b_keys, return_index=True)
            band_offsets = np.concatenate([b_first, [b_keys.shape[0]]]).astype(np.int64)
            band_start = _dense_starts(b_keys, n_poly * n_rows)
            lookup = (lambda k: _csr_slots(band_start, band_keys, band_offsets, k), b_edges)
            todo = np.flatnonzero((entry_edge >= 0) & (side == 0))  # the line passes by the cell's centre
            if todo.shape[0]:
                side[todo] = corner_sides(keys[todo], entry_poly[todo], entry_edge[todo], edges, lookup,
                                          origin, cell_m, n_cols, n_rows, boundary_eps_m)
            two = np.flatnonzero(pair[:, 0] >= 0)
            edge2, table = np.zeros(keys.shape[0], np.int64), np.zeros(keys.shape[0], np.uint8)
            tab, ok = two_edge_tables(keys[two], entry_poly[two], pair[two, 0], pair[two, 1], edges, (x1, y1), lookup,
                                      origin, cell_m, n_cols, n_rows, boundary_eps_m)
            two = two[ok]
            side[two], entry_edge[two], edge2[two], table[two] = 2, pair[two, 0], pair[two, 1], tab[ok]
            entry_edge = np.where(side != 0, entry_edge, 0)
        else:  # the CSR arrays as classified() gave them; the sorted entry keys are their runs
            kinds = {"cell_full": bool, "cell_side": np.int8, "cell_table": np.uint8}
            c = {k: np.asarray(v).astype(kinds.get(k, np.int64)) for k, v in classified.items()}
            cell_keys, cell_offsets, entry_poly, full = c["cell_keys"], c["cell_offsets"], c["cell_polys"], c["cell_full"]
            entry_edge, side, edge2, table = c["cell_edge"], c["cell_side"], c["cell_edge2"], c["cell_table"]
            band_keys, band_offsets, b_edges = c["band_keys"], c["band_offsets"], c["band_edges"]
            keys = np.repeat(cell_keys, np.diff(cell_offsets))
            b_keys = np.repeat(band_keys, np.diff(band_offsets))
            band_start = _dense_starts(b_keys, n_poly * n_rows)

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
            cell_full=_readonly(full),
            cell_edge=_readonly(entry_edge.astype(np.int64)),
            cell_side=_readonly(side.astype(np.int8)),
            cell_edge2=_readonly(edge2.astype(np.int64)),
            cell_table=_readonly(table.astype(np.uint8)),
            cell_start=_readonly(_dense_starts(keys, n_cols * n_rows)),
            band_keys=_readonly(band_keys.astype(np.int64)),
            band_offsets=_readonly(band_offsets),
            band_edges=_readonly(b_edges.astype(np.int64)),
            band_start=_readonly(band_start),
        )

    def classified(self) -> dict:
        """What build(classified=) needs to skip the classification: the cell and band CSR arrays, as int32
        where they fit (half the bytes on disk; the rest of the index is cheap to rebuild from the polygons)."""
        out = {}
        for k in ("cell_keys", "cell_offsets", "cell_polys", "cell_full", "cell_edge", "cell_side", "cell_edge2",
                  "cell_table", "band_keys", "band_offsets", "band_edges"):
            v = getattr(self, k)
            small = v.dtype == np.int64 and (v.size == 0 or (v.min() >= 0 and v.max() < 2 ** 31))
            out[k] = v.astype(np.int32) if small else v
        return out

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
        return _csr_slots(self.cell_start, self.cell_keys, self.cell_offsets, keys)

    def _candidates(self, pts: np.ndarray, poly_mask: np.ndarray | None
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(Q, 2)`` -> candidate pairs ``(pt (K,), poly (K,), slot (K,))``: every polygon registered in the point's
        cell, by point then polygon; slot: the registered entry (cell_full, cell_edge, cell_side). No bounding-box
        filter: nearly every pair it would drop is one a one-edge cell's side answers in fewer operations."""
        empty = np.zeros(0, dtype=np.int64)
        if self.cell_keys.shape[0] == 0 or pts.shape[0] == 0:
            return empty, empty, empty
        with np.errstate(invalid="ignore"):
            col = np.floor((pts[:, 0] - self.origin[0]) / self.cell_m)
            row = np.floor((pts[:, 1] - self.origin[1]) / self.cell_m)
            ok = (col >= 0) & (col < self.n_cols) & (row >= 0) & (row < self.n_rows)  # NaN -> False
        if ok.all():
            keys = row.astype(np.int64) * self.n_cols + col.astype(np.int64)
            start, count = self._cell_slots(keys)
            cand_pt, slots = _ragged_arange(start, count)
        else:
            q_ok = np.flatnonzero(ok)
            keys = row[q_ok].astype(np.int64) * self.n_cols + col[q_ok].astype(np.int64)
            start, count = self._cell_slots(keys)
            owner, slots = _ragged_arange(start, count)
            cand_pt = q_ok[owner]
        cand_poly = self.cell_polys[slots]
        if poly_mask is not None:
            keep = poly_mask[cand_poly]
            return cand_pt[keep], cand_poly[keep], slots[keep]
        return cand_pt, cand_poly, slots

    def _edges(self) -> tuple:
        return self.edge_x0, self.edge_y0, self.edge_y1, self.edge_dx, self.edge_dy, self.edge_len2

    def _strictly_inside(self, pts: np.ndarray, cand_pt: np.ndarray, cand_poly: np.ndarray) -> np.ndarray:
        """Exact even-odd test for candidate pairs ``(K,)`` -> ``(K,)`` bool, all pairs × edges at once; only
        the edges of the polygon's band for the point's grid row (the same answer as the whole ring)."""
        px, py = pts[:, 0][cand_pt], pts[:, 1][cand_pt]
        return self._band_inside(px, py, cand_poly)

    def _band_inside(self, px: np.ndarray, py: np.ndarray, cand_poly: np.ndarray) -> np.ndarray:
        row = np.floor((py - self.origin[1]) / self.cell_m)
        ok = (row >= 0) & (row < self.n_rows)  # a point off the grid is inside nothing
        key = cand_poly * self.n_rows + np.where(ok, row, 0).astype(np.int64)
        start, count = _csr_slots(self.band_start, self.band_keys, self.band_offsets, key)
        count = np.where(ok, count, 0)
        return even_odd_inside(px, py, start, count, self.band_edges, self._edges(), self.boundary_eps_m)

    def _touched_inside(self, pts: np.ndarray, cand_pt: np.ndarray, cand_poly: np.ndarray, slot: np.ndarray
                        ) -> np.ndarray:
        """:meth:`_strictly_inside` of pairs in touched cells: by the side of the cell's only near edge where it
        has one (nearly every pair on a road map), else by the band's exact test."""
        px, py = pts[:, 0][cand_pt], pts[:, 1][cand_pt]  # a column view gathers faster than pts[idx, 0]
        side = self.cell_side[slot]
        one = side * side == 1
        if one.all():
            return half_plane_inside(px, py, self.cell_edge[slot], side, self._edges(), self.boundary_eps_m)
        out = np.empty(cand_pt.shape[0], bool)
        q = np.flatnonzero(one)
        out[q] = half_plane_inside(px[q], py[q], self.cell_edge[slot[q]], side[q], self._edges(), self.boundary_eps_m)
        two = np.flatnonzero(side == 2)
        if two.shape[0]:
            s2 = slot[two]
            out[two] = two_edge_inside(px[two], py[two], self.cell_edge[s2], self.cell_edge2[s2], self.cell_table[s2],
                                       self._edges(), self.boundary_eps_m)
        rest = np.flatnonzero(side == 0)
        if rest.shape[0]:
            out[rest] = self._band_inside(px[rest], py[rest], cand_poly[rest])
        return out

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
        cand_pt, cand_poly, slot = self._candidates(pts, poly_mask)
        inside = self.cell_full[slot]
        test = np.flatnonzero(~inside)
        if test.shape[0]:
            inside[test] = self._touched_inside(pts, cand_pt[test], cand_poly[test], slot[test])
        return cand_pt.compress(inside), cand_poly.compress(inside)  # compress: a quarter of a[mask]'s time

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
        cand = unique(self.cell_polys[_ragged_arange(start, count)[1]])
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
