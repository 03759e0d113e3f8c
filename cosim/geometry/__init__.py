"""Geometry core shared by the NAVSIM-style scorer and the world's collision counter.

- :mod:`cosim.geometry.polygons`: grid-indexed exact point-in-polygon index (no shapely).
- :mod:`cosim.geometry.boxes`: oriented-box corners in NAVSIM's corner order.
- :mod:`cosim.geometry.collision`: boolean oriented-box overlap (numpy broad phase, python-fcl narrow
  phase); the only module of the project that imports ``fcl``.

``collision`` is not imported here so that importing the package does not require fcl.
"""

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
from cosim.geometry.polygons import Membership, PolygonIndex

__all__ = [
    "BOX_CENTER",
    "BOX_FRONT_LEFT",
    "BOX_FRONT_RIGHT",
    "BOX_REAR_LEFT",
    "BOX_REAR_RIGHT",
    "Membership",
    "PolygonIndex",
    "box_corners",
    "box_corners_and_center",
    "box_rows_to_corners",
]
