"""PolygonIndex: exact strict point-in-polygon against hand cases and a pure-Python reference."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from cosim.geometry.polygons import Membership, PolygonIndex

SQUARE = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]])
TRIANGLE = np.array([[0.0, 0.0], [10.0, 0.0], [0.0, 10.0]])
# L-shape: the notch is the square [4, 10] x [4, 10].
L_SHAPE = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 4.0], [4.0, 4.0], [4.0, 10.0], [0.0, 10.0]])


def inside(poly: np.ndarray, pts, **kw) -> np.ndarray:
    idx = PolygonIndex.build([poly], **kw)
    return idx.contains_any(np.asarray(pts, dtype=float))


def reference_contains(poly: np.ndarray, x: float, y: float) -> bool:
    """Straightforward per-point even-odd crossing number (PNPOLY), pure Python."""
    n = len(poly)
    c = False
    for i in range(n):
        x0, y0 = poly[i]
        x1, y1 = poly[(i + 1) % n]
        if (y0 > y) != (y1 > y) and x < (x1 - x0) * (y - y0) / (y1 - y0) + x0:
            c = not c
    return c


def test_square():
    pts = [[5, 5], [0.1, 9.9], [15, 5], [-1, 5], [5, -0.001], [5, 10.001]]
    assert inside(SQUARE, pts).tolist() == [True, True, False, False, False, False]


def test_boundary_counts_as_outside():
    # Every side, every corner: like shapely's contains, the boundary is not inside.
    pts = [[0, 5], [10, 5], [5, 0], [5, 10], [0, 0], [10, 10], [10, 0], [0, 10]]
    assert not inside(SQUARE, pts).any()
    # Hypotenuse of the triangle and a point on the L's inner edges.
    assert not inside(TRIANGLE, [[5, 5], [2.5, 7.5]]).any()
    assert not inside(L_SHAPE, [[4, 7], [7, 4], [4, 4]]).any()
    # Left and bottom boundaries that are not on the bounding box: a bare crossing count (ray to +x,
    # half-open in y) would call these inside.
    mirrored = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])  # hypotenuse y = x is a left side
    assert inside(mirrored, [[5, 5], [2.5, 2.5], [6, 5]]).tolist() == [False, False, True]
    # Notch [4, 6] x [0, 6] cut from below: its top edge y = 6 is a bottom side of the solid.
    arch = np.array([[0, 0], [4, 0], [4, 6], [6, 6], [6, 0], [10, 0], [10, 10], [0, 10.0]])
    assert inside(arch, [[5, 6], [5, 6.5], [5, 5.5], [6, 3]]).tolist() == [False, True, False, False]


def test_triangle():
    pts = [[2, 2], [4, 4], [6, 6], [9, 0.5], [0.5, 9], [-0.5, 5], [5, -0.5]]
    # x + y < 10 and x, y > 0 is inside.
    assert inside(TRIANGLE, pts).tolist() == [True, True, False, True, True, False, False]


def test_l_shape_non_convex():
    pts = [[2, 2], [2, 8], [8, 2], [7, 7], [5, 5], [9.9, 9.9], [3.9, 9.9], [9.9, 3.9], [4.1, 4.1]]
    expected = [True, True, True, False, False, False, True, True, False]
    assert inside(L_SHAPE, pts).tolist() == expected


def test_ray_through_vertices():
    # Diamond: the horizontal ray from (2, 5) passes through the vertex (10, 5); from (-1, 5) through both
    # (0, 5) and (10, 5). A naive crossing count gets these wrong.
    diamond = np.array([[5.0, 0.0], [10.0, 5.0], [5.0, 10.0], [0.0, 5.0]])
    pts = [[2, 5], [-1, 5], [9.5, 5], [11, 5], [5, 9.5], [5, 0.5]]
    assert inside(diamond, pts).tolist() == [True, False, True, False, True, True]


@pytest.mark.parametrize("poly", [SQUARE, TRIANGLE, L_SHAPE], ids=["square", "triangle", "L"])
def test_closed_open_and_orientation_agree(poly):
    rng = np.random.default_rng(1)
    pts = rng.uniform(-2, 12, (500, 2))
    open_ = inside(poly, pts)
    closed = inside(np.vstack([poly, poly[:1]]), pts)
    reversed_ = inside(poly[::-1], pts)
    np.testing.assert_array_equal(open_, closed)
    np.testing.assert_array_equal(open_, reversed_)
    # The closing vertex is dropped: both give the same open ring.
    np.testing.assert_array_equal(PolygonIndex.build([np.vstack([poly, poly[:1]])]).polygon(0), poly)
    assert 0 < open_.sum() < len(pts)


@pytest.mark.parametrize("cell_m", [0.7, 3.0, 20.0, 1000.0])
def test_cell_size_does_not_change_answers(cell_m):
    polys = [SQUARE, TRIANGLE + [20, 0], L_SHAPE + [0, 20]]
    pts = np.random.default_rng(2).uniform(-5, 35, (2000, 2))
    ref = PolygonIndex.build(polys, cell_m=10.0).query(pts)
    got = PolygonIndex.build(polys, cell_m=cell_m).query(pts)
    np.testing.assert_array_equal(ref[0], got[0])
    np.testing.assert_array_equal(ref[1], got[1])


def test_overlapping_polygons_all_reported_sorted():
    polys = [SQUARE, SQUARE + [5, 0], TRIANGLE, L_SHAPE + [100, 100]]
    idx = PolygonIndex.build(polys)
    pi, gi = idx.query(np.array([[7.0, 5.0], [2.0, 2.0], [50.0, 50.0], [101.0, 101.0]]))
    # (7,5): squares 0 and 1; (2,2): square 0 and triangle 2; (50,50): nothing; (101,101): L (3).
    assert pi.tolist() == [0, 0, 1, 1, 3]
    assert gi.tolist() == [0, 1, 0, 2, 3]


def test_large_polygon_spanning_many_cells_and_points_off_grid():
    big = np.array([[0.0, 0.0], [1000.0, 0.0], [1000.0, 600.0], [0.0, 600.0]])
    idx = PolygonIndex.build([big, SQUARE + [2000, 2000]], cell_m=20.0)
    pts = [[500, 300], [999, 599], [-1e6, 5], [1e9, 1e9], [np.nan, 5.0], [np.inf, 1.0], [2005, 2005]]
    assert idx.contains_any(np.array(pts)).tolist() == [True, True, False, False, False, False, True]


def test_degenerate_and_empty_polygons_contain_nothing():
    polys = [np.zeros((0, 2)), np.array([[0.0, 0.0], [5.0, 5.0]]), np.array([[1.0, 1.0]]), SQUARE]
    idx = PolygonIndex.build(polys)
    pi, gi = idx.query(np.array([[2.5, 2.5], [1.0, 1.0]]))
    assert gi.tolist() == [3, 3] and pi.tolist() == [0, 1]
    assert PolygonIndex.build([]).query(np.array([[0.0, 0.0]]))[0].size == 0


def _star(rng, center, n):
    ang = np.sort(rng.uniform(0, 2 * np.pi, n))
    rad = rng.uniform(2.0, 25.0, n)  # wildly varying radii -> strongly non-convex
    return center + np.c_[rad * np.cos(ang), rad * np.sin(ang)]


def test_random_polygons_match_pure_python_reference():
    rng = np.random.default_rng(1234)
    polys = [_star(rng, rng.uniform(0, 200, 2), int(rng.integers(3, 15))) for _ in range(150)]
    # A few closed ones, too.
    polys[::7] = [np.vstack([p, p[:1]]) for p in polys[::7]]
    pts = rng.uniform(-30, 230, (1500, 2))
    idx = PolygonIndex.build(polys, cell_m=20.0)
    pi, gi = idx.query(pts)
    got = set(zip(pi.tolist(), gi.tolist()))
    boxes = [(*poly.min(axis=0), *poly.max(axis=0)) for poly in polys]
    rings = [poly.tolist() for poly in polys]
    ref = {
        (q, p)
        for q, (x, y) in enumerate(pts.tolist())
        for p, (x_lo, y_lo, x_hi, y_hi) in enumerate(boxes)
        if x_lo <= x <= x_hi and y_lo <= y <= y_hi and reference_contains(rings[p], x, y)
    }
    assert len(ref) > 500  # the test exercises real containment
    assert got == ref


def test_poly_mask_and_membership():
    polys = [SQUARE, SQUARE + [5, 0], TRIANGLE]
    idx = PolygonIndex.build(polys)
    pts = np.array([[7.0, 5.0], [2.0, 2.0], [12.0, 5.0], [50.0, 50.0]])
    m = idx.membership(pts)
    assert isinstance(m, Membership) and m.n_points == 4 and m.n_polygons == 3
    assert m.count().tolist() == [2, 2, 1, 0]
    assert m.any().tolist() == [True, True, True, False]
    only_tri = np.array([False, False, True])
    assert m.any(only_tri).tolist() == [False, True, False, False]
    assert idx.contains_any(pts, only_tri).tolist() == [False, True, False, False]
    pi, gi = idx.query(pts, poly_mask=only_tri)
    assert pi.tolist() == [1] and gi.tolist() == [2]
    assert m.polygons_of(0).tolist() == [0, 1] and m.polygons_of(3).tolist() == []
    assert m.point_offsets().tolist() == [0, 2, 4, 5, 5]
    np.testing.assert_array_equal(
        m.dense(), [[True, True, False], [True, False, True], [False, True, False], [False, False, False]]
    )


def test_contains_any_keeps_leading_shape():
    idx = PolygonIndex.build([SQUARE])
    pts = np.array([[[1.0, 1.0], [20.0, 1.0], [5.0, 5.0]], [[-1.0, 0.0], [9.0, 9.0], [5.0, 11.0]]])
    np.testing.assert_array_equal(idx.contains_any(pts), [[True, False, True], [False, True, False]])


def test_polygon_ids_near_is_exact():
    idx = PolygonIndex.build([SQUARE, L_SHAPE + [100, 0]], cell_m=3.0)
    assert idx.polygon_ids_near((15, 5), 4.9).tolist() == []
    assert idx.polygon_ids_near((15, 5), 5.1).tolist() == [0]
    # Diagonal: nearest point is the corner (10, 10), at distance 5.
    assert idx.polygon_ids_near((13, 14), 4.99).tolist() == []
    assert idx.polygon_ids_near((13, 14), 5.01).tolist() == [0]
    # Inside with radius 0.
    assert idx.polygon_ids_near((5, 5), 0.0).tolist() == [0]
    # In the L's notch: inside its bounding box but 5 m from the shape (nearest inner corner (104, 4)
    # is at distance hypot(5, 5); the inner edges at distance 5).
    assert idx.polygon_ids_near((109, 9), 4.9).tolist() == []
    assert idx.polygon_ids_near((109, 9), 5.1).tolist() == [1]
    assert idx.polygon_ids_near((55, 5), 46.0).tolist() == [0, 1]
    assert idx.polygon_ids_near((55, 5), 44.0).tolist() == []


def test_immutable():
    idx = PolygonIndex.build([SQUARE, TRIANGLE])
    with pytest.raises(dataclasses.FrozenInstanceError):
        idx.cell_m = 1.0  # type: ignore[misc]
    for f in dataclasses.fields(idx):
        v = getattr(idx, f.name)
        if isinstance(v, np.ndarray):
            assert not v.flags.writeable, f.name
    np.testing.assert_array_equal(idx.polygon(1), TRIANGLE)


def test_input_validation():
    with pytest.raises(ValueError):
        PolygonIndex.build([SQUARE], cell_m=0.0)
    with pytest.raises(ValueError):
        PolygonIndex.build([np.array([[0.0, 0.0], [1.0, math.nan], [1.0, 1.0]])])
    # the message names the polygon, also after empty and closed ones (the rings are checked all at once)
    bad = np.array([[0.0, 0.0], [math.inf, 1.0], [1.0, 1.0]])
    with pytest.raises(ValueError, match="polygon 3 has"):
        PolygonIndex.build([SQUARE, np.zeros((0, 2)), np.vstack([SQUARE, SQUARE[:1]]), bad, SQUARE])
    with pytest.raises(ValueError, match="polygon 1 has"):
        PolygonIndex.build([SQUARE[:3], np.array([[math.nan, 0.0]])])
    with pytest.raises(ValueError):
        PolygonIndex.build([SQUARE]).query(np.zeros((1, 2)), poly_mask=np.ones(2, bool))


def _lane_strips(rng, n):
    """Thin, long, turning quadrilateral strips (3.2 m wide): ego corners sit close to their edges."""
    out = []
    for _ in range(n):
        c = rng.uniform(0, 150, 2)
        a = rng.uniform(0, np.pi)
        u, v = np.array([np.cos(a), np.sin(a)]), np.array([-np.sin(a), np.cos(a)])
        length = rng.uniform(10, 60)
        bend = rng.uniform(-3, 3)
        out.append(np.array([c - 1.6 * v, c + length * u - 1.6 * v + bend * v, c + length * u + 1.6 * v + bend * v,
                             c + 1.6 * v]))
    return out


@pytest.mark.parametrize("cell_m", [None, 0.5, 1.0, 2.5])
def test_filled_cells_answer_like_the_exact_test(cell_m):
    # Points everywhere and a band of points within centimetres of every edge: the cells a polygon
    # fills answer without an edge test, the others run it; the union must be the reference's.
    rng = np.random.default_rng(7)
    ang = np.linspace(0, 2 * np.pi, 300, endpoint=False)
    ring = np.c_[70 + 30 * np.cos(ang), 80 + 20 * np.sin(ang)]  # a roundabout-like ring: per row, 2 of its 300 edges
    polys = _lane_strips(rng, 40) + [_star(rng, rng.uniform(0, 150, 2), 9) for _ in range(10)] + [ring]
    near = []
    for p in polys:
        t = rng.uniform(0, 1, (40, 1))
        a, b = p, np.roll(p, -1, axis=0)
        k = rng.integers(0, len(p), 40)
        e = a[k] + t * (b[k] - a[k])
        near.append(e + rng.normal(0, 0.02, e.shape))
    pts = np.vstack([rng.uniform(-10, 220, (3000, 2))] + near)
    idx = PolygonIndex.build(polys, cell_m=cell_m)
    assert idx.cell_full.any() and not idx.cell_full.all()  # both kinds of cell are exercised
    got = set(zip(*(a.tolist() for a in idx.query(pts))))
    rings = [p.tolist() for p in polys]
    ref = {(q, i) for q, (x, y) in enumerate(pts.tolist()) for i, r in enumerate(rings) if reference_contains(r, x, y)}
    assert len(ref) > 1000
    assert got == ref


def test_filled_cell_next_to_an_edge_keeps_the_boundary_rule():
    # The square's right edge lies on the border between two 1 m cells; a point 1e-10 m left of it is
    # within the boundary tolerance, so it is outside although its cell is otherwise filled.
    idx = PolygonIndex.build([SQUARE], cell_m=1.0)
    pts = np.array([[10 - 1e-10, 5.5], [5.5, 10 - 1e-10], [1e-10, 5.5], [5.5, 1e-10], [10 - 1e-8, 5.5], [5.5, 5.5]])
    assert idx.contains_any(pts).tolist() == [False, False, False, False, True, True]
    assert idx.cell_full.sum() == 8 * 8  # the cells not next to the boundary


def test_the_boundary_rule_holds_up_to_the_tolerance_off_a_slanted_edge():
    # Points inside a triangle at 0.3 to 3 tolerances from its slanted edge, measured perpendicular to it (the cells
    # along it are answered by the edge's side): within the tolerance they are outside, beyond it inside, as the
    # exact test says, for a long edge and a short one.
    eps = 1e-6
    for tri in (np.array([[0.0, 0.0], [40.0, 0.0], [0.0, 30.0]]), np.array([[0.0, 0.0], [0.4, 0.0], [0.0, 0.3]])):
        idx = PolygonIndex.build([tri], cell_m=1.0 if tri[1, 0] > 1 else 0.05, boundary_eps_m=eps)
        a, b = tri[1], tri[2]
        inward = np.array([-(b - a)[1], (b - a)[0]]) / np.hypot(*(b - a))
        inward *= np.sign(inward @ (tri.mean(0) - a))
        f = np.linspace(0.05, 0.95, 40)[:, None]
        k = np.array([0.3, 0.9, 0.99, 1.01, 1.1, 1.9, 2.1, 3.0])
        pts = (a + f * (b - a))[:, None] + (k[:, None] * eps) * inward
        got = idx.contains_any(pts.reshape(-1, 2)).reshape(pts.shape[:2])
        assert (idx.cell_side != 0).any()
        assert not got[:, k < 0.99].any() and got[:, k > 1.01].all()


def test_touched_cells_near_one_edge_answer_by_its_side_like_the_exact_test():
    # The hypotenuse passes within 1e-11 m of the 1 m grid's corners (k, 10 - k): every cell it crosses has
    # corners on it, whose exact test says outside (the boundary rule) whichever side is inside, so a cell's
    # inside side must be sampled where the edge is not. Points all over the triangle and within millimetres
    # of the hypotenuse, on both sides.
    tri = np.array([[0.0, 0.0], [10.0, 0.0], [0.0, 10.0 + 1e-11]])
    idx = PolygonIndex.build([tri], cell_m=1.0)
    assert (idx.cell_side != 0).sum() > 10  # the one-edge cells are answered by their side
    rng = np.random.default_rng(5)
    s = rng.uniform(0, 10, 3000)
    diag = np.c_[s, 10 - s] + rng.normal(0, 1e-3, (3000, 2))
    pts = np.vstack([rng.uniform(-1, 11, (3000, 2)), diag])
    ref = [reference_contains(tri.tolist(), x, y) for x, y in pts.tolist()]
    assert 1000 < sum(ref) < len(ref) - 1000
    assert idx.contains_any(pts).tolist() == ref


@pytest.mark.parametrize("scale", [1.3, 3.0])
def test_a_cell_centre_on_an_edge_does_not_decide_the_cells_side(scale):
    # The hypotenuse runs through the centres of the cells it crosses (cell = scale / 10, coordinates that binary
    # fractions do not hold): the centre's side of its line is rounding, so those cells are decided elsewhere.
    tri = np.array([[0.0, 0.0], [scale, 0.0], [0.0, scale]]) + 0.123
    idx = PolygonIndex.build([tri], cell_m=scale / 10)
    rng = np.random.default_rng(1)
    s = rng.uniform(0, scale, 4000)
    diag = np.c_[s, scale - s] + 0.123 + rng.normal(0, scale * 1e-3, (4000, 2))
    pts = np.vstack([diag, rng.uniform(0, scale, (2000, 2)) + 0.123])
    ref = [reference_contains(tri.tolist(), x, y) for x, y in pts.tolist()]
    assert 1000 < sum(ref) < len(ref) - 1000
    assert idx.contains_any(pts).tolist() == ref


def test_auto_cell_size_bounds_the_build():
    import cosim.geometry.polygons as mod

    big = np.array([[0.0, 0.0], [3000.0, 0.0], [3000.0, 3000.0], [0.0, 3000.0]])
    idx = PolygonIndex.build([big, SQUARE])
    assert idx.cell_m > mod.AUTO_CELL_M  # 9 M cells at 1 m would exceed the bound
    assert PolygonIndex.build([SQUARE]).cell_m == mod.AUTO_CELL_M
    assert idx.contains_any(np.array([[1500.0, 1500.0], [5.0, 5.0], [-1.0, 5.0]])).tolist() == [True, True, False]


@pytest.mark.parametrize("net", ["t_junction", "highway_merge", "roundabout"])
def test_project_network_answers_equal_the_unclassified_index(net):
    # One cell of 1e6 m holds every polygon's boundary: every pair runs the exact test there, so it is
    # a reference independent of the filled-cell classification.
    from cosim.map import load_map

    m = load_map(f"networks/{net}.net.xml")
    polys = [*m.edge_polygons, *m.lane_polygons, *m.junction_polygons]
    rng = np.random.default_rng(3)
    verts = np.vstack(polys)
    lo, hi = verts.min(axis=0), verts.max(axis=0)
    pts = np.vstack([rng.uniform(lo, hi, (20000, 2)), verts[rng.integers(0, len(verts), 5000)]
                     + rng.normal(0, 0.3, (5000, 2))])
    fine = PolygonIndex.build(polys)
    assert fine.cell_full.mean() > 0.3
    ref = PolygonIndex.build(polys, cell_m=1e6)
    assert not ref.cell_full.any()
    for a, b in zip(fine.query(pts), ref.query(pts)):
        np.testing.assert_array_equal(a, b)


def test_sparse_tables_answer_like_the_dense_ones(monkeypatch):
    # a grid above DENSE_CELLS keeps only its occupied cells and row bands (a sorted search): same answers
    import cosim.geometry.polygons as mod

    rng = np.random.default_rng(11)
    polys = _lane_strips(rng, 30) + [_star(rng, rng.uniform(0, 150, 2), 9) for _ in range(8)]
    pts = np.vstack([rng.uniform(-10, 220, (4000, 2)), np.vstack(polys) + rng.normal(0, 0.05, (sum(map(len, polys)), 2))])
    dense = PolygonIndex.build(polys)
    monkeypatch.setattr(mod, "DENSE_CELLS", 0)
    sparse = PolygonIndex.build(polys)
    assert dense.cell_start.size and dense.band_start.size and not sparse.cell_start.size and not sparse.band_start.size
    for a, b in zip(dense.query(pts), sparse.query(pts)):
        np.testing.assert_array_equal(a, b)
    assert PolygonIndex.build([]).query(pts)[0].size == 0


def test_csr_lookup_of_absent_keys_is_empty():
    # the query never asks for an absent key whose neighbour is filled (a filled cell's neighbours are all
    # registered), so the lookup itself is held: absent keys have no entries, dense or sparse
    from cosim.geometry.polygons import _csr_slots

    keys_sorted, offsets = np.array([2, 5, 9]), np.array([0, 3, 4, 6])
    dense = np.array([0, 0, 0, 3, 3, 3, 4, 4, 4, 4, 6])  # per key 0..9
    q = np.array([0, 2, 3, 5, 8, 9])
    for table in (dense, np.zeros(0, np.int64)):
        start, count = _csr_slots(table, keys_sorted, offsets, q)
        assert count.tolist() == [0, 3, 0, 1, 0, 2]
        assert start[count > 0].tolist() == [0, 3, 4]
