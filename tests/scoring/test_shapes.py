"""Closed-set segment/box and box/polygon tests used by NC and TLC."""

import numpy as np

from cosim.geometry.boxes import box_rows_to_corners
from cosim.geometry.polygons import PolygonIndex
from cosim.scoring.shapes import boxes_hit_polygons, points_in_polygon_pairs, segment_hits_box, segments_intersect


def test_segments_intersect_closed():
    p1, p2 = np.array([[0.0, 0.0]]), np.array([[2.0, 0.0]])
    assert segments_intersect(p1, p2, np.array([[1.0, -1.0]]), np.array([[1.0, 1.0]]))[0]  # crossing
    assert segments_intersect(p1, p2, np.array([[2.0, 0.0]]), np.array([[3.0, 1.0]]))[0]  # shared end
    assert segments_intersect(p1, p2, np.array([[1.0, 0.0]]), np.array([[3.0, 0.0]]))[0]  # collinear overlap
    assert not segments_intersect(p1, p2, np.array([[2.1, 0.0]]), np.array([[3.0, 0.0]]))[0]
    assert not segments_intersect(p1, p2, np.array([[0.0, 0.1]]), np.array([[2.0, 0.1]]))[0]


def test_segment_hits_box():
    box = np.array([[0.0, 0.0, 0.0, 4.0, 2.0]] * 5)  # x in [-2, 2], y in [-1, 1]
    a = np.array([[3.0, -3.0], [-3.0, 0.0], [2.0, 1.0], [0.0, 0.0], [2.5, -1.0]])
    b = np.array([[3.0, 3.0], [3.0, 0.0], [3.0, 2.0], [0.5, 0.5], [2.5, 1.0]])
    np.testing.assert_array_equal(segment_hits_box(a, b, box), [False, True, True, True, False])
    rot = np.array([[0.0, 0.0, np.pi / 4, 4.0, 2.0]])
    assert segment_hits_box(np.array([[1.3, 1.3]]), np.array([[1.3, 5.0]]), rot)[0]  # corner at (0.707, 2.12)


def test_boxes_hit_polygons_all_cases():
    square = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]])
    strip = np.array([[4.0, -5.0], [4.5, -5.0], [4.5, 15.0], [4.0, 15.0]])  # crosses, vertices outside
    tiny = np.array([[20.0, 0.0], [20.2, 0.0], [20.2, 0.2], [20.0, 0.2]])  # inside a box
    idx = PolygonIndex.build([square, strip, tiny])
    boxes = np.array(
        [
            [5.0, 5.0, 0.3, 2.0, 1.0],  # inside the square (no edge contact)
            [4.25, 5.0, 0.0, 3.0, 1.0],  # strip crosses it; no vertex of either inside the other
            [20.1, 0.1, 0.0, 3.0, 3.0],  # tiny polygon inside the box
            [11.0, 5.0, 0.0, 2.0, 1.0],  # touches the square's edge x = 10 from outside
            [12.0, 5.0, 0.0, 2.0, 1.0],  # clear of the square
        ]
    )
    poly = np.array([0, 1, 2, 0, 0])
    got = boxes_hit_polygons(box_rows_to_corners(boxes), boxes, poly, idx)
    np.testing.assert_array_equal(got, [True, True, True, True, False])


def test_points_in_polygon_pairs_nonconvex():
    u = np.array([[0, 0], [3, 0], [3, 3], [2, 3], [2, 1], [1, 1], [1, 3], [0, 3]], float)
    idx = PolygonIndex.build([u])
    pts = np.array([[0.5, 2.0], [1.5, 2.0], [2.5, 2.0], [1.5, 0.5]])
    np.testing.assert_array_equal(points_in_polygon_pairs(pts, np.zeros(4, np.int64), idx), [True, False, True, True])
