"""The road map as plain immutable arrays, read once from a SUMO net with sumolib."""

from cosim.map.netmap import MapData, load_map
from cosim.map.polyline import Polyline

__all__ = ["MapData", "Polyline", "load_map"]
