"""Oriented-box corners in NAVSIM's BBCoordsIndex order (FL, RL, RR, FR, CENTER)."""

from __future__ import annotations

import numpy as np

from cosim.geometry.boxes import (
    BOX_CENTER,
    BOX_FRONT_LEFT,
    BOX_FRONT_RIGHT,
    BOX_REAR_LEFT,
    BOX_REAR_RIGHT,
    box_corners,
    box_corners_and_center,
    box_rows_to_corners,
)


def test_index_constants_match_navsim():
    assert (BOX_FRONT_LEFT, BOX_REAR_LEFT, BOX_REAR_RIGHT, BOX_FRONT_RIGHT, BOX_CENTER) == (0, 1, 2, 3, 4)


def test_axis_aligned_corner_order():
    c = box_corners(0.0, 0.0, 0.0, 4.0, 2.0)
    np.testing.assert_allclose(c, [[2, 1], [-2, 1], [-2, -1], [2, -1]])


def test_heading_north_corner_order():
    # Facing +y: front is +y, left is -x.
    c = box_corners(1.0, 2.0, np.pi / 2, 4.0, 2.0)
    np.testing.assert_allclose(c, [[0, 4], [0, 0], [2, 0], [2, 4]], atol=1e-12)


def test_rotated_45_degrees():
    s = np.sqrt(0.5)
    c = box_corners(0.0, 0.0, np.pi / 4, 2.0, 2.0)
    # Square of side 2 turned 45°: FL on +y axis, RL on -x, RR on -y, FR on +x, all at distance sqrt(2).
    np.testing.assert_allclose(c, np.array([[0, 2], [-2, 0], [0, -2], [2, 0]]) * s, atol=1e-12)


def test_broadcasting_and_center():
    cx = np.arange(6.0).reshape(2, 3)
    c = box_corners(cx, 1.0, 0.0, 4.0, 2.0)
    assert c.shape == (2, 3, 4, 2)
    np.testing.assert_allclose(c[1, 2], [[7, 2], [3, 2], [3, 0], [7, 0]])
    c5 = box_corners_and_center(cx, 1.0, 0.0, 4.0, 2.0)
    assert c5.shape == (2, 3, 5, 2)
    np.testing.assert_allclose(c5[..., :4, :], c)
    np.testing.assert_allclose(c5[1, 2, BOX_CENTER], [5, 1])


def test_rows_helper_matches():
    rows = np.array([[1.0, 2.0, 0.3, 5.0, 2.0], [-3.0, 4.0, -2.0, 4.5, 1.8]])
    np.testing.assert_allclose(box_rows_to_corners(rows), box_corners(*rows.T))
    c5 = box_rows_to_corners(rows, with_center=True)
    np.testing.assert_allclose(c5[:, 4], rows[:, :2])
    # Centre is the mean of the corners; the front edge midpoint is length/2 ahead along yaw.
    np.testing.assert_allclose(c5[:, :4].mean(axis=1), rows[:, :2])
    front_mid = 0.5 * (c5[:, BOX_FRONT_LEFT] + c5[:, BOX_FRONT_RIGHT])
    expected = rows[:, :2] + 0.5 * rows[:, 3:4] * np.c_[np.cos(rows[:, 2]), np.sin(rows[:, 2])]
    np.testing.assert_allclose(front_mid, expected)
