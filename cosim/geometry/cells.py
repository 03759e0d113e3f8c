"""Grid cells of a polygon set, classified once so that most point queries need no edge test.

For every polygon and every grid cell its bounding box covers, the cell is one of
- *touched*: some edge of the polygon passes within ``margin`` of the cell (its square grown by
  the margin meets the edge); a point there needs the exact even-odd test;
- *full*: not touched and the cell centre is inside by the even-odd rule: then every point of the
  cell is strictly inside and farther than the boundary tolerance from every edge (the cell is connected
  and no boundary crosses it), so the answer needs no test;
- *empty*: neither; the polygon holds no point of the cell and is not registered there.

The kernel :func:`even_odd_inside` is the one exact test (PNPOLY crossing parity plus the
boundary-distance rule); :func:`row_bands` lists, per polygon and grid row, the only edges a point of
that row can be crossed or touched by, so the test runs over a few edges instead of the whole ring.

Most touched cells (a lane's side running through them) are near one edge of the polygon only. That edge
then cuts the cell into two sides each wholly inside or wholly outside (no other boundary comes near), so
:func:`classify_cells` decides once which side is inside (by its centre, as the interior scan found it, or by
the exact test at a corner where the line passes by the centre: :func:`corner_sides`), and a point there
needs only the side of that one line and the boundary rule for that edge (:func:`half_plane_inside`): the
exact test's answer, as both are exact away from the edge and share its boundary rule at the edge. Cells two edges
come near are decided in :mod:`cosim.geometry.corners`.
"""

from __future__ import annotations

import numpy as np

from cosim.arrays import unique

__all__ = ["cell_margin_m", "classify_cells", "corner_sides", "even_odd_inside", "half_plane_inside", "ragged_arange",
           "row_bands"]



def ragged_arange(starts: np.ndarray, counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Concatenation of ``arange(starts[i], starts[i] + counts[i])``.

    Returns ``(owner (M,), values (M,))`` with ``M = counts.sum()``; ``owner`` is the segment index i.
    """
    owner = np.repeat(np.arange(counts.shape[0]), counts)
    seg_first = np.cumsum(counts) - counts  # position of each segment's first element
    values = np.arange(owner.shape[0])
    values += (starts - seg_first).take(owner)  # a gather by the owners: cheaper than a second repeat
    return owner, values


def even_odd_inside(px: np.ndarray, py: np.ndarray, starts: np.ndarray, counts: np.ndarray, edge_ids: np.ndarray,
                    edges: tuple, eps_m: float) -> np.ndarray:
    """``(K,)`` pairs of point (px, py) and an edge list -> ``(K,)`` bool: odd crossing parity and farther
    than ``eps_m`` from every listed edge. Pair k's edges are ``edge_ids[starts[k]:starts[k] + counts[k]]``;
    a pair with no edge is outside.
    ``edges`` = (x0, y0, y1, dx, dy, len2), each ``(E,)``. The list may leave out edges whose y-range
    misses the point's y by more than eps_m: they neither cross its ray nor come near it."""
    out = np.zeros(px.shape[0], bool)
    some = np.flatnonzero(counts > 0)
    if some.shape[0] == 0:
        return out
    x0_all, y0_all, y1_all, dx_all, dy_all, len2_all = edges
    n_e = counts[some]
    pair, e = ragged_arange(starts[some], n_e)
    e = edge_ids[e]
    pair = some[pair]
    qx, qy = px[pair], py[pair]
    x0, y0, y1 = x0_all[e], y0_all[e], y1_all[e]
    dx, dy = dx_all[e], dy_all[e]
    straddle = (y0 > qy) != (y1 > qy)
    rel_x, rel_y = qx - x0, qy - y0
    with np.errstate(divide="ignore", invalid="ignore"):
        # the classic PNPOLY expression; dy != 0 wherever straddle is True
        crossing = straddle & (qx < dx * rel_y / dy + x0)
    on_edge = _on_edge(rel_x, rel_y, dx, dy, len2_all[e], eps_m)
    first = np.cumsum(n_e) - n_e
    out[some] = np.bitwise_xor.reduceat(crossing, first) & ~np.logical_or.reduceat(on_edge, first)
    return out


def cell_margin_m(eps_m: float, cell_m: float) -> float:
    """The boundary tolerance plus what absorbs the rounding of a query point's cell or row (the floor
    of a difference over cell_m)."""
    return eps_m + 1e-6 * max(1.0, cell_m)


def row_bands(y0: np.ndarray, y1: np.ndarray, edge_poly: np.ndarray, origin: np.ndarray, cell_m: float, n_rows: int,
              margin_m: float) -> tuple[np.ndarray, np.ndarray]:
    """(key = poly * n_rows + row, edge) pairs ``(M,)`` each, sorted by key: the edges whose y-range comes
    within margin_m of the row's band. A point of that row can only be crossed or touched by them."""
    ylo, yhi = np.minimum(y0, y1), np.maximum(y0, y1)
    ra = np.clip(np.floor((ylo - margin_m - origin[1]) / cell_m), 0, n_rows - 1).astype(np.int64)
    rb = np.clip(np.floor((yhi + margin_m - origin[1]) / cell_m), 0, n_rows - 1).astype(np.int64)
    e, row = ragged_arange(ra, rb - ra + 1)
    keys = edge_poly[e] * n_rows + row
    order = np.argsort(keys, kind="stable")
    return keys[order], e[order]


def _touched(x0, y0, x1, y1, edge_poly, n_poly, origin, cell_m, n_cols, n_rows, margin_m
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Codes ``key * n_poly + poly`` (unique, sorted) of the cells each edge passes within margin_m of, and per code
    its only such edge (-1 where several are) and its two such edges, lower index first (-1 where not two).

    Per edge, per grid column its x-range (grown by the margin) meets: the y-range of the edge's part
    inside that column strip, grown by the margin, gives the rows. Exact for a square margin, which
    contains the disc of the boundary rule: conservative."""
    xlo, xhi = np.minimum(x0, x1), np.maximum(x0, x1)
    ylo, yhi = np.minimum(y0, y1), np.maximum(y0, y1)
    ca = np.clip(np.floor((xlo - margin_m - origin[0]) / cell_m), 0, n_cols - 1).astype(np.int64)
    cb = np.clip(np.floor((xhi + margin_m - origin[0]) / cell_m), 0, n_cols - 1).astype(np.int64)
    e, col = ragged_arange(ca, cb - ca + 1)
    sx0 = np.maximum(origin[0] + col * cell_m - margin_m, xlo[e])
    sx1 = np.minimum(origin[0] + (col + 1) * cell_m + margin_m, xhi[e])
    dx, dy = (x1 - x0)[e], (y1 - y0)[e]
    steep = np.abs(dx) <= 1e-6 * np.abs(dy)  # near-vertical: the slope's rounding is not negligible
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = np.where(steep, 0.0, dy / np.where(steep, 1.0, dx))
    ya = np.where(steep, ylo[e], y0[e] + (sx0 - x0[e]) * slope)
    yb = np.where(steep, yhi[e], y0[e] + (sx1 - x0[e]) * slope)
    lo = np.clip(np.minimum(ya, yb), ylo[e], yhi[e]) - margin_m
    hi = np.clip(np.maximum(ya, yb), ylo[e], yhi[e]) + margin_m
    ra = np.clip(np.floor((lo - origin[1]) / cell_m), 0, n_rows - 1).astype(np.int64)
    rb = np.clip(np.floor((hi - origin[1]) / cell_m), 0, n_rows - 1).astype(np.int64)
    ok = sx0 <= sx1  # the strip was reached only by the margin of the column range
    ra, rb, col, e = ra[ok], rb[ok], col[ok], e[ok]
    k, row = ragged_arange(ra, rb - ra + 1)
    codes = (row * n_cols + col[k]) * n_poly + edge_poly[e[k]]  # each (edge, cell) once: one column, its rows
    order = np.argsort(codes)  # any order among a code's edges: a code of several keeps none
    codes, edge = codes[order], e[k][order]
    first = np.ones(codes.shape[0], bool)
    np.not_equal(codes[1:], codes[:-1], out=first[1:])
    start = np.flatnonzero(first)
    n_edges = np.diff(np.append(start, codes.shape[0]))
    second = edge[np.minimum(start + 1, codes.shape[0] - 1)]
    two = n_edges == 2
    return (codes[start], np.where(n_edges == 1, edge[start], -1),
            np.where(two, np.minimum(edge[start], second), -1), np.where(two, np.maximum(edge[start], second), -1))


def _interior_cells(x0, y0, y1, dx, dy, edge_poly, n_poly, origin, cell_m, n_cols, n_rows):
    """Codes ``key * n_poly + poly`` (unique, sorted) of the cells whose centre the polygon's even-odd
    test calls inside, found row by row: the crossings of a row's centre line with the edges (PNPOLY's
    half-open straddle rule and its crossing expression), sorted, pair up into interior x-intervals."""
    ylo, yhi = np.minimum(y0, y1), np.maximum(y0, y1)
    ra = np.clip(np.floor((ylo - origin[1]) / cell_m - 0.5), 0, n_rows - 1).astype(np.int64)
    rb = np.clip(np.floor((yhi - origin[1]) / cell_m - 0.5) + 1, 0, n_rows - 1).astype(np.int64)
    e, row = ragged_arange(ra, np.maximum(rb - ra + 1, 0))
    yc = origin[1] + (row + 0.5) * cell_m
    hit = (y0[e] > yc) != (y1[e] > yc)
    e, row, yc = e[hit], row[hit], yc[hit]
    xc = dx[e] * (yc - y0[e]) / dy[e] + x0[e]
    group = edge_poly[e] * n_rows + row
    order = np.lexsort((xc, group))
    group, xc = group[order], xc[order]
    # a closed ring crosses every line an even number of times: (left, right) ends alternate
    xa, xb, g = xc[0::2], xc[1::2], group[0::2]
    ja = np.clip(np.floor((xa - origin[0]) / cell_m - 0.5), 0, n_cols - 1).astype(np.int64)
    jb = np.clip(np.floor((xb - origin[0]) / cell_m - 0.5) + 1, 0, n_cols - 1).astype(np.int64)
    k, col = ragged_arange(ja, np.maximum(jb - ja + 1, 0))
    cx = origin[0] + (col + 0.5) * cell_m
    inside = (xa[k] < cx) & (cx < xb[k])
    k, col = k[inside], col[inside]
    poly, row = g[k] // n_rows, g[k] % n_rows
    return unique((row * n_cols + col) * n_poly + poly)


def classify_cells(offsets: np.ndarray, edges: tuple, x1: np.ndarray, origin: np.ndarray, cell_m: float,
                   n_cols: int, n_rows: int, eps_m: float
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Registered (cell key, polygon, full, edge, side, pair) entries ``(M,)`` each, sorted by key then polygon. edge: the
    only edge of the polygon that comes near a touched cell (-1 for a full cell or where several do); side: int8,
    +1 where the cell's inside is left of that edge's line (the cross product of the edge and the point, from the
    edge's start, is positive), -1 right, 0 undecided (:func:`corner_sides` decides those: the line passes within
    the margin of the cell's centre) or no such edge; pair ``(M, 2)``: the two edges of the polygon that come near a
    touched cell where exactly two do (:func:`cosim.geometry.corners.two_edge_tables` decides those), else -1.

    offsets ``(P+1,)``; edges as in :func:`even_odd_inside` and the edge ends' x1."""
    x0, y0, y1, dx, dy, len2 = edges
    counts = np.diff(offsets)
    n_poly = counts.shape[0]
    empty = np.zeros(0, np.int64)
    if x0.shape[0] == 0:
        return empty, empty, np.zeros(0, bool), empty, np.zeros(0, np.int8), np.zeros((0, 2), np.int64)
    edge_poly = np.repeat(np.arange(n_poly), counts)
    margin = cell_margin_m(eps_m, cell_m)
    touched, edge, pa, pb = _touched(x0, y0, x1, y1, edge_poly, n_poly, origin, cell_m, n_cols, n_rows, margin)
    interior = _interior_cells(x0, y0, y1, dx, dy, edge_poly, n_poly, origin, cell_m, n_cols, n_rows)
    # a one-edge cell's side: that of its centre, inside or not as the interior scan found it, where the centre is
    # clear of the edge's line (then only that line separates it from any other point of the cell)
    side = np.zeros(touched.shape[0], np.int8)
    one = np.flatnonzero(edge >= 0)
    if one.shape[0]:
        e, key = edge[one], touched[one] // n_poly
        cx = origin[0] + (key % n_cols + 0.5) * cell_m  # _interior_cells' centres
        cy = origin[1] + (key // n_cols + 0.5) * cell_m
        cross = (cx - x0[e]) * dy[e] - (cy - y0[e]) * dx[e]
        clear = cross * cross > margin * margin * len2[e]
        centre_in = np.zeros(one.shape[0], bool)
        if interior.shape[0]:
            pos = np.minimum(np.searchsorted(interior, touched[one]), interior.shape[0] - 1)
            centre_in = interior[pos] == touched[one]
        sgn = np.sign(cross).astype(np.int8)
        side[one] = np.where(clear, np.where(centre_in, sgn, -sgn), 0)
    # full: the centre is inside and no edge comes near the cell (then nothing separates its points)
    full_codes = np.setdiff1d(interior, touched, assume_unique=True)
    codes = np.concatenate([touched, full_codes])
    full = np.concatenate([np.zeros(touched.shape[0], bool), np.ones(full_codes.shape[0], bool)])
    edge = np.concatenate([edge, np.full(full_codes.shape[0], -1, edge.dtype)])
    side = np.concatenate([side, np.zeros(full_codes.shape[0], np.int8)])
    pair = np.concatenate([np.stack([pa, pb], 1), np.full((full_codes.shape[0], 2), -1, pa.dtype)])
    order = np.argsort(codes, kind="stable")
    codes, full, edge, side, pair = codes[order], full[order], edge[order], side[order], pair[order]
    return codes // n_poly, codes % n_poly, full, edge, side, pair


def corner_sides(keys: np.ndarray, polys: np.ndarray, edge: np.ndarray, index_edges: tuple, band: tuple,
                 origin: np.ndarray, cell_m: float, n_cols: int, n_rows: int, eps_m: float) -> np.ndarray:
    """``(K,)`` int8 side (as classify_cells') of one-edge entries (cell key, polygon, edge) by the exact test at
    the cell's corner farthest from the edge's line (0 for a zero-length edge).

    index_edges = (x0, y0, y1, dx, dy, len2) of every edge; band = (lookup, band_edges): lookup maps
    ``poly * n_rows + row`` keys to CSR (start, count) into band_edges."""
    x0, y0, _, dx, dy, _ = index_edges
    row, col = keys // n_cols, keys % n_cols
    cx = origin[0] + (col[:, None] + np.array([0, 1, 1, 0])) * cell_m  # the cell's corners (K, 4)
    cy = origin[1] + (row[:, None] + np.array([0, 0, 1, 1])) * cell_m
    cross = (cx - x0[edge, None]) * dy[edge, None] - (cy - y0[edge, None]) * dx[edge, None]
    j = np.argmax(np.abs(cross), axis=1)  # far from the edge, and from every other edge (none comes near)
    k = np.arange(keys.shape[0])
    lookup, band_edges = band
    # the corner lies on its cell's row band (a band reaches past its row by the margin)
    start, count = lookup(polys * n_rows + row)
    inside = even_odd_inside(cx[k, j], cy[k, j], start, count, band_edges, index_edges, eps_m)
    sgn = np.sign(cross[k, j]).astype(np.int8)
    return np.where(inside, sgn, -sgn).astype(np.int8)


def half_plane_inside(px: np.ndarray, py: np.ndarray, e: np.ndarray, side: np.ndarray, edges: tuple,
                      eps_m: float) -> np.ndarray:
    """``(K,)`` points in cells near one edge ``e`` of their polygon -> ``(K,)`` bool: on the inside ``side`` (+1 /
    -1, :func:`classify_cells`) of the edge's line and farther than ``eps_m`` from the edge (:func:`even_odd_inside`'s
    boundary rule, the same function)."""
    x0_all, y0_all, _, dx_all, dy_all, len2_all = edges
    x0, y0, dx, dy = x0_all[e], y0_all[e], dx_all[e], dy_all[e]
    rel_x, rel_y = px - x0, py - y0
    cross = rel_x * dy - rel_y * dx
    out = cross * side > 0.0
    # The boundary rule only where it can hold: a point's distance to the edge is at least its distance to the edge's
    # line, |cross| / |edge|, so one with cross^2 > 4 eps^2 |edge|^2 is farther than eps (the factor 2 dwarfs the
    # rounding of both sides, ~1e-12 m against eps |edge|); a zero-length edge (cross 0) always takes the exact rule
    len2 = len2_all[e]
    near = np.flatnonzero(out & (cross * cross <= (4.0 * eps_m * eps_m) * len2))
    if near.shape[0]:
        out[near] = ~_on_edge(rel_x[near], rel_y[near], dx[near], dy[near], len2[near], eps_m)
    return out


def _on_edge(rel_x, rel_y, dx, dy, len2, eps_m: float) -> np.ndarray:
    """The boundary rule: the point (rel_x, rel_y from the edge's start) within eps_m of the edge (dx, dy; len2 its
    squared length, 0 for a point)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.minimum(np.maximum((rel_x * dx + rel_y * dy) / len2, 0.0), 1.0)
        t[len2 == 0.0] = 0.0
    ex, ey = rel_x - t * dx, rel_y - t * dy
    return ex * ex + ey * ey <= eps_m * eps_m
