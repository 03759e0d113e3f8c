"""Grid cells near two edges of a polygon (a corner, mostly), decided once as a table over the two lines' sides.

A touched cell that two edges of a polygon come near and no other (a lane's corner where the ego's box leaves a lane
for a connector: on MomADv2's junction replay 99 % of the pairs the one-edge rule of :mod:`cosim.geometry.cells`
left to the exact test) is cut by the two edges' lines into at most four regions, each a pair (b1, b2) of sides
(b = the cross product of the edge and the point, from the edge's start, is positive). No other boundary meets the
cell grown by the margin, so a region is wholly inside or wholly outside there, but along the two edges, where
their boundary rule decides as in the exact test. A line beyond its edge's end is no boundary (for two consecutive
edges only the line beyond their shared vertex reaches the cell, and both its sides answer alike; for two others a
line's chord through the cell lies on its edge, or the edge's far end and its next edge would be near too).

The index asks the exact test once per region at a point of it in the grown cell, clear of both lines, and keeps the
four answers as bits; a query point then needs two cross products, a bit and the two edges' boundary rule
(:func:`two_edge_inside`). At a corner (the edge A ending at the vertex V where B starts, the turn det = A x B not 0)
one test answers all four regions: crossing A or B flips the answer and crossing a line beyond V does not, and with
c_B = -t det on A before V, c_A = -t det on B after V (t > 0), the two edges bound the region of sides (s, s),
s = det < 0, from the three others, which answer alike. A region that meets the grown cell (one of its vertices
there, to rounding) without such a point (a sliver) leaves the entry to the exact test, as do entries with a
zero-length edge.
"""

from __future__ import annotations

import numpy as np

from cosim.geometry.cells import _on_edge, cell_margin_m, even_odd_inside

__all__ = ["two_edge_inside", "two_edge_tables"]

_PATTERNS = ((False, False), (False, True), (True, False), (True, True))  # bit 2 * b1 + b2


def _region_vertices(x0, y0, x1, y1, lines) -> tuple[np.ndarray, np.ndarray]:
    """Where the regions' vertices can be in the squares [x0, x1] x [y0, y1] (each (K,)): their corners, each line's
    meets with their sides and the lines' meet; ``(K, 13)`` x and y, NaN where a candidate does not exist."""
    (ax, ay, adx, ady), (bx, by, bdx, bdy) = lines
    xs, ys = [x0, x1, x1, x0], [y0, y0, y1, y1]
    with np.errstate(divide="ignore", invalid="ignore"):
        for px, py, dx, dy in lines:
            for sx in (x0, x1):  # a vertical side: NaN where the line runs along it
                y = py + (sx - px) * dy / dx
                xs.append(sx)
                ys.append(np.where((y >= y0) & (y <= y1), y, np.nan))
            for sy in (y0, y1):
                x = px + (sy - py) * dx / dy
                xs.append(np.where((x >= x0) & (x <= x1), x, np.nan))
                ys.append(sy)
        det = adx * bdy - ady * bdx
        t = ((bx - ax) * bdy - (by - ay) * bdx) / det
        mx, my = ax + t * adx, ay + t * ady
        inner = (mx >= x0) & (mx <= x1) & (my >= y0) & (my <= y1)
    xs.append(np.where(inner, mx, np.nan))
    ys.append(np.where(inner, my, np.nan))
    return np.stack(np.broadcast_arrays(*xs), 1), np.stack(np.broadcast_arrays(*ys), 1)


def _sides(vx, vy, lines, tol) -> list[np.ndarray]:
    """Per pattern (b1, b2), ``(K, V)`` bool: the vertex is on that pattern's side of both lines, to tol (cross
    product units, (K, 1) each); NaN vertices are on none."""
    c = [(vx - px[:, None]) * dy[:, None] - (vy - py[:, None]) * dx[:, None] for px, py, dx, dy in lines]
    pos = [ci >= -t for ci, t in zip(c, tol)]
    neg = [ci <= t for ci, t in zip(c, tol)]
    return [(pos[0] if b1 else neg[0]) & (pos[1] if b2 else neg[1]) for b1, b2 in _PATTERNS]


def two_edge_tables(keys: np.ndarray, polys: np.ndarray, e1: np.ndarray, e2: np.ndarray, index_edges: tuple,
                    ends: tuple, band: tuple, origin: np.ndarray, cell_m: float, n_cols: int, n_rows: int, eps_m: float
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Entries (cell key, polygon, its two near edges e1, e2), ``(K,)`` each -> ``(table (K,) uint8, decided (K,)
    bool)``: bit ``2 * b1 + b2`` of table set where the region on those sides of the two lines is inside.

    index_edges = (x0, y0, y1, dx, dy, len2) of every edge, ends = its (x1, y1); band = (lookup, band_edges) as for
    :func:`cosim.geometry.cells.corner_sides`."""
    x0, y0, _, dx, dy, len2 = index_edges
    lookup, band_edges = band
    k = keys.shape[0]
    table, decided = np.zeros(k, np.uint8), np.zeros(k, bool)
    if k == 0:
        return table, decided
    margin = cell_margin_m(eps_m, cell_m)
    row, col = keys // n_cols, keys % n_cols
    cx0, cy0 = origin[0] + col * cell_m, origin[1] + row * cell_m
    lines = [(x0[e], y0[e], dx[e], dy[e]) for e in (e1, e2)]
    norm = [np.sqrt(len2[e]) for e in (e1, e2)]
    # the regions in the cell grown by the margin (where a query point of the cell can lie, and no other edge comes),
    # their vertices on a line to rounding (tol), their test points clear of both lines by several tolerances
    tol_m = 1e-9 * max(1.0, cell_m)
    clear_m = 4.0 * (eps_m + tol_m)
    vx, vy = _region_vertices(cx0 - margin, cy0 - margin, cx0 + cell_m + margin, cy0 + cell_m + margin, lines)
    sides = _sides(vx, vy, lines, [(tol_m * n)[:, None] for n in norm])
    # two consecutive edges running on along one line (a vertex in the middle of a straight side, as SUMO's road
    # polygons have): the regions of the mixed patterns are that line itself, every point of which in the cell lies
    # on one of the two edges (the boundary rule answers). Not a spike (the line beyond its tip is on neither edge).
    x1, y1 = ends
    a1 = (x1[e1] == x0[e2]) & (y1[e1] == y0[e2])  # e1 ends where e2 starts
    a2 = (x1[e2] == x0[e1]) & (y1[e2] == y0[e1])
    turn = dx[e1] * dy[e2] - dy[e1] * dx[e2]
    on = (a1 | a2) & (turn == 0.0) & (dx[e1] * dx[e2] + dy[e1] * dy[e2] > 0.0)
    # a corner (the two edges meet at a vertex at an angle): crossing an edge flips the answer and crossing a line
    # beyond the vertex does not, so the region on the sides (s, s) differs from the other three, s: the turn from
    # the edge that ends at the vertex to the one that starts there is clockwise (the module's docstring); one exact
    # test answers all four
    det = np.where(a1, turn, -turn)
    corner = (a1 != a2) & (np.abs(det) > 1e-9 * norm[0] * norm[1])
    odd = np.where(det < 0.0, 3, 0).astype(np.uint8)
    tested, all_clear = np.zeros(k, bool), np.ones(k, bool)
    pts, owner, bit = [], [], []
    for b, (s, (b1, b2)) in enumerate(zip(sides, _PATTERNS)):
        n = s.sum(1)
        present = (n > 0) & ~on if b1 != b2 else n > 0
        # the region's test point: the mean of its vertices (inside it where it has an inside)
        with np.errstate(invalid="ignore", divide="ignore"):
            px = np.where(s, vx, 0.0).sum(1) / n
            py = np.where(s, vy, 0.0).sum(1) / n
        clear = present.copy()
        for (lx, ly, ldx, ldy), nm, want in zip(lines, norm, (b1, b2)):
            c = (px - lx) * ldy - (py - ly) * ldx
            clear &= (c > clear_m * nm) if want else (c < -clear_m * nm)
        all_clear &= clear | ~present
        use = np.flatnonzero(clear & ~(corner & tested))  # a corner's first region with a test point only
        tested |= clear
        pts.append(np.c_[px[use], py[use]])
        owner.append(use)
        bit.append(np.full(use.shape[0], b, np.uint8))
    decided[:] = (len2[e1] > 0) & (len2[e2] > 0) & np.where(corner, tested, all_clear)
    pts, owner, bit = np.concatenate(pts), np.concatenate(owner), np.concatenate(bit)
    # the test point lies within the margin of the cell, so of its row: the row's band holds every edge it can meet
    start, count = lookup(polys[owner] * n_rows + row[owner])
    inside = even_odd_inside(pts[:, 0], pts[:, 1], start, count, band_edges, index_edges, eps_m)
    at = corner[owner]
    o, r = owner[~at], inside[~at]
    np.bitwise_or.at(table, o[r], (np.uint8(1) << bit[~at][r]).astype(np.uint8))
    o = owner[at]
    rest = inside[at] != (bit[at] == odd[o])  # the three regions' answer
    table[o] = np.where(rest, np.uint8(15), np.uint8(0)) ^ (np.uint8(1) << odd[o])
    return table, decided


def two_edge_inside(px: np.ndarray, py: np.ndarray, e1: np.ndarray, e2: np.ndarray, table: np.ndarray, edges: tuple,
                    eps_m: float) -> np.ndarray:
    """``(K,)`` points in cells near two edges e1, e2 of their polygon -> ``(K,)`` bool: the table's bit for the
    point's sides of the two lines, and farther than ``eps_m`` from both edges (the exact test's boundary rule, the
    same function, asked only where it can hold, as in :func:`cosim.geometry.cells.half_plane_inside`)."""
    x0_all, y0_all, _, dx_all, dy_all, len2_all = edges
    rel = []
    crosses = []
    for e in (e1, e2):
        rx, ry, ex, ey = px - x0_all[e], py - y0_all[e], dx_all[e], dy_all[e]
        rel.append((rx, ry, ex, ey, len2_all[e]))
        crosses.append(rx * ey - ry * ex)
    bit = (crosses[0] > 0.0).astype(np.uint8) * np.uint8(2) + (crosses[1] > 0.0)
    out = ((table >> bit) & 1).astype(bool)
    for (rx, ry, ex, ey, l2), c in zip(rel, crosses):
        near = np.flatnonzero(out & (c * c <= (4.0 * eps_m * eps_m) * l2))
        if near.shape[0]:
            out[near] = ~_on_edge(rx[near], ry[near], ex[near], ey[near], l2[near], eps_m)
    return out
