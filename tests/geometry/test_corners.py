"""Cells near two edges of a polygon (cosim.geometry.corners): the table of the two lines' sides answers as the exact
even-odd test does, the boundary rule included, and a cell it cannot decide is left to the exact test."""

from __future__ import annotations

import numpy as np
import pytest

from cosim.geometry.polygons import PolygonIndex


def _rot(poly: np.ndarray, a: float, c=(0.0, 0.0)) -> np.ndarray:
    r = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    return (poly - c) @ r.T + c


LANE = np.array([[0.0, 0.0], [30.0, 0.0], [30.0, 3.2], [0.0, 3.2]])  # convex corners
NOTCH = np.array([[0.0, 0.0], [12.0, 0.0], [12.0, 5.0], [6.0, 5.0], [6.0, 11.0], [0.0, 11.0]])  # one reflex corner
SLIVER = np.array([[0.0, 0.0], [25.0, 0.3], [25.0, 0.6], [0.0, 0.35]])  # thinner than a cell: two far edges near
BOWTIE = np.array([[0.0, 0.0], [10.0, 7.0], [10.0, 0.0], [0.0, 7.0]])  # edges crossing inside a cell (even-odd)


def _shapes() -> list[np.ndarray]:
    out = []
    for k, p in enumerate((LANE, NOTCH, SLIVER, BOWTIE)):
        for j, a in enumerate((0.0, 0.3, 1.1, 2.6)):
            out.append(_rot(p, a, p.mean(0)) + np.array([40.0 * j, 40.0 * k]) + 0.123)
    return out


def _points_near_vertices(polys, rng, n=400, scale=0.6) -> np.ndarray:
    v = np.vstack(polys)
    return v[rng.integers(0, len(v), n * len(polys))] + rng.normal(0, scale, (n * len(polys), 2))


def test_corner_cells_are_decided_by_the_two_lines():
    idx = PolygonIndex.build(_shapes(), cell_m=1.0)
    two = idx.cell_side == 2
    assert two.sum() > 40  # every corner, the sliver's and the bow-tie's crossing cells
    assert (idx.cell_edge[two] != idx.cell_edge2[two]).all()
    assert idx.cell_table[~two].max() == 0


@pytest.mark.parametrize("cell_m", [1.0, 0.7, 2.5])
def test_corner_cells_answer_like_the_exact_test(cell_m):
    # points around every vertex and along the lines' extensions past the vertices (no boundary there: both sides
    # answer alike), against an index of one huge cell, where every pair runs the exact test
    polys = _shapes()
    rng = np.random.default_rng(4)
    ext = []
    for p in polys:
        a, b = p, np.roll(p, -1, axis=0)
        t = rng.uniform(1.0, 1.5, (len(p), 30, 1))
        ext.append((a[:, None] + t * (b - a)[:, None]).reshape(-1, 2))  # beyond each edge's end, on its line
        ext.append((b[:, None] + t * (a - b)[:, None]).reshape(-1, 2))  # beyond its start
    pts = np.vstack([_points_near_vertices(polys, rng), *ext, rng.uniform(0, 170, (5000, 2))])
    idx = PolygonIndex.build(polys, cell_m=cell_m)
    assert (idx.cell_side == 2).any()
    ref = PolygonIndex.build(polys, cell_m=1e6)
    got, want = idx.query(pts), ref.query(pts)
    assert len(want[0]) > 1500
    for a, b in zip(got, want):
        np.testing.assert_array_equal(a, b)


def test_the_boundary_rule_holds_at_a_corner_for_both_edges():
    # points inside a lane's corner at 0.3 to 3 tolerances from either edge: within it outside, beyond it inside
    eps = 1e-6
    lane = _rot(LANE, 0.4) + 0.37
    idx = PolygonIndex.build([lane], cell_m=1.0, boundary_eps_m=eps)
    assert (idx.cell_side == 2).any()
    v, prev, nxt = lane[0], lane[3], lane[1]
    k = np.array([0.3, 0.9, 1.1, 3.0])
    for a, b in ((v, nxt), (v, prev)):  # along each edge of the corner, within the corner's cell
        u = (b - a) / np.hypot(*(b - a))
        inward = np.array([-u[1], u[0]]) * np.sign(np.array([-u[1], u[0]]) @ (lane.mean(0) - a))
        f = np.linspace(0.05, 0.9, 20)[:, None]
        pts = (a + f * u)[:, None] + (k[:, None] * eps) * inward
        got = idx.contains_any(pts.reshape(-1, 2)).reshape(pts.shape[:2])
        assert not got[:, k < 1].any() and got[:, k > 1].all()


def test_a_point_reads_the_bit_of_its_sides_of_the_two_lines():
    # the table's bit 2 * b1 + b2 (b: left of that edge's line), whatever the table: each one-bit table admits the
    # points of its quadrant only (two lines crossing at the origin, every point far from both edges)
    from cosim.geometry.corners import two_edge_inside

    x0, y0, dx, dy = np.array([-5.0, 0.0]), np.array([0.0, -5.0]), np.array([10.0, 0.0]), np.array([0.0, 10.0])
    edges = (x0, y0, y0 + dy, dx, dy, dx * dx + dy * dy)  # edge 0 along +x, edge 1 along +y
    pts = np.array([[1.0, 1.0], [1.0, -1.0], [-1.0, 1.0], [-1.0, -1.0]])
    # left of +x is y > 0 ... as the cross product of the edge and the point counts: b = (rel x dy - rel y dx) > 0
    b1 = (pts[:, 0] - x0[0]) * dy[0] - (pts[:, 1] - y0[0]) * dx[0] > 0
    b2 = (pts[:, 0] - x0[1]) * dy[1] - (pts[:, 1] - y0[1]) * dx[1] > 0
    one = np.zeros(4, np.int64)
    for bit in range(4):
        got = two_edge_inside(pts[:, 0], pts[:, 1], one, one + 1, np.full(4, 1 << bit, np.uint8), edges, 1e-9)
        assert got.tolist() == (2 * b1 + b2 == bit).tolist()


def test_two_edges_running_the_same_way_give_a_one_sided_table():
    # a self-overlapping ring (even-odd) whose strip between two edges both running +x is inside, the sides above
    # and below outside: the strip's cells have a table of one mixed-sides bit, which a table read with its lines
    # swapped would miss (every simple ring's tables are symmetric in the two lines)
    ring = np.array([[0, 0], [20, 0], [6, 26], [-8, 23], [0, 0.6], [20, 0.6], [7, 23], [-10, 5]], float)
    far = np.array([[-20, -20.2], [-19, -20.2], [-19, -19.2]])  # the grid's origin: rows from y = -0.2 on
    polys = [ring, far]
    idx = PolygonIndex.build(polys, cell_m=1.0)
    keys = np.repeat(idx.cell_keys, np.diff(idx.cell_offsets))
    row, col = keys // idx.n_cols, keys % idx.n_cols
    strip = (idx.cell_polys == 0) & (row == 20) & (col >= 24) & (col < 36)  # x in [4, 16], y in [-0.2, 0.8]
    assert strip.sum() == 12 and (idx.cell_side[strip] == 2).all()
    assert set(idx.cell_table[strip].tolist()) <= {2, 4}
    rng = np.random.default_rng(8)
    pts = np.c_[rng.uniform(4, 16, 3000), rng.uniform(-0.2, 1.2, 3000)]
    ref = PolygonIndex.build(polys, cell_m=1e6)
    got, want = idx.contains_any(pts), ref.contains_any(pts)
    assert 500 < want.sum() < 2500
    np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("turn", ["none", "quarter", "0.7 rad"])
def test_a_vertex_in_the_middle_of_a_straight_side_is_decided(turn):
    # SUMO's road polygons put vertices along straight sides (a lane's length split where the next lane starts): the
    # two edges there share one line, and the points along it lie on one edge or the other (the boundary rule); a
    # spike (out and back along one line) beside it. Turned by a quarter the sides stay exactly on one line; turned
    # by 0.7 rad they kink by rounding, and only the answers are held.
    road = np.array([[0.0, 0.0], [9.6, 0.0], [9.6, 20.0], [9.6, 40.0], [0.0, 40.0], [0.0, 20.0]])
    spike = np.array([[20.0, 0.0], [30.0, 0.0], [30.0, 5.0], [25.0, 5.0], [25.0, 9.0], [25.0, 5.0], [20.0, 5.0]])
    moved = {"none": lambda p: p, "quarter": lambda p: np.c_[-p[:, 1], p[:, 0]], "0.7 rad": lambda p: _rot(p, 0.7)}
    polys = [moved[turn](p) + 0.31 for p in (road, spike)]
    idx = PolygonIndex.build(polys, cell_m=1.0)
    keys = np.repeat(idx.cell_keys, np.diff(idx.cell_offsets))
    for p, k, decided in ((polys[0], 2, True), (polys[0], 5, True), (polys[1], 4, False)):
        # the collinear joints are decided; a spike's tip is not (the line beyond it lies on neither edge)
        key = np.floor((p[k] - idx.origin) / idx.cell_m).astype(int)
        cell = (keys == key[1] * idx.n_cols + key[0]) & (idx.cell_polys == (0 if p is polys[0] else 1))
        assert cell.sum() == 1
        if turn != "0.7 rad":
            assert (idx.cell_side[cell] == 2).item() is decided
    rng = np.random.default_rng(6)
    joints = np.vstack([polys[0][[2, 3, 5, 0]], polys[1][[3, 4]]])
    pts = np.vstack([joints[rng.integers(0, len(joints), 6000)] + rng.normal(0, 0.4, (6000, 2)),
                     joints[rng.integers(0, len(joints), 2000)] + rng.normal(0, 1e-9, (2000, 2))])
    ref = PolygonIndex.build(polys, cell_m=1e6)
    for a, b in zip(idx.query(pts), ref.query(pts)):
        np.testing.assert_array_equal(a, b)
