"""Oriented-box helpers (numpy, broadcasting).

Corner order is NAVSIM's ``BBCoordsIndex``: FRONT_LEFT=0, REAR_LEFT=1, REAR_RIGHT=2, FRONT_RIGHT=3,
CENTER=4. "Front" is along +yaw, "left" is +90° from yaw (counter-clockwise), so the corners
FL, RL, RR, FR run counter-clockwise around the box.

A "box row" elsewhere in :mod:`cosim.geometry` is ``(cx, cy, yaw_rad, length_m, width_m)``.
"""

from __future__ import annotations

import numpy as np

BOX_FRONT_LEFT = 0
BOX_REAR_LEFT = 1
BOX_REAR_RIGHT = 2
BOX_FRONT_RIGHT = 3
BOX_CENTER = 4

# (4, 2) signs of (half_length, half_width) for FL, RL, RR, FR.
_CORNER_SIGNS = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])


def box_corners(cx, cy, yaw, length, width) -> np.ndarray:
    """Corners of oriented boxes.

    Args: array-likes broadcastable to a common shape ``S`` (centre x, centre y in m, yaw in rad,
    length along yaw in m, width in m).

    Returns: ``(*S, 4, 2)`` float64, corners in the order FL, RL, RR, FR.
    """
    cx, cy, yaw, length, width = np.broadcast_arrays(
        *(np.asarray(a, dtype=np.float64) for a in (cx, cy, yaw, length, width))
    )
    c, s = np.cos(yaw), np.sin(yaw)
    # Local offsets (*S, 4): a along the heading, b to the left.
    a = 0.5 * length[..., None] * _CORNER_SIGNS[:, 0]
    b = 0.5 * width[..., None] * _CORNER_SIGNS[:, 1]
    x = cx[..., None] + a * c[..., None] - b * s[..., None]
    y = cy[..., None] + a * s[..., None] + b * c[..., None]
    return np.stack([x, y], axis=-1)


def box_corners_and_center(cx, cy, yaw, length, width) -> np.ndarray:
    """Like :func:`box_corners` plus the centre: ``(*S, 5, 2)`` in the order FL, RL, RR, FR, CENTER."""
    corners = box_corners(cx, cy, yaw, length, width)
    center = np.stack(np.broadcast_arrays(np.asarray(cx, float), np.asarray(cy, float)), axis=-1)
    center = np.broadcast_to(center, corners.shape[:-2] + (2,))
    return np.concatenate([corners, center[..., None, :]], axis=-2)


def box_rows_to_corners(boxes: np.ndarray, with_center: bool = False) -> np.ndarray:
    """``(..., 5)`` box rows ``(cx, cy, yaw, length, width)`` -> ``(..., 4, 2)`` (or ``(..., 5, 2)``)."""
    boxes = np.asarray(boxes, dtype=np.float64)
    fn = box_corners_and_center if with_center else box_corners
    return fn(boxes[..., 0], boxes[..., 1], boxes[..., 2], boxes[..., 3], boxes[..., 4])
