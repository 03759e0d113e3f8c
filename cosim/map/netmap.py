"""Read a SUMO net once (sumolib) into plain immutable arrays: lanes, connectors, junctions.

Only lanes that allow passenger cars are part of the drivable map; sidewalks, bike lanes,
crossings and walking areas are left out. Map layers follow NAVSIM (navsim-metrics §2.6):
ROADBLOCK = an edge's drivable lanes together, LANE = one lane, LANE_CONNECTOR = an internal
junction lane, INTERSECTION = a junction shape.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

import numpy as np

from cosim.errors import InputError
from cosim.inputs import parse_xml
from cosim.map.polyline import Polyline

POLYLINE_POINTS = 20  # resampled points per lane polyline in observations


@dataclass(frozen=True)
class Connection:
    """A lane-to-lane link across a junction. `via` is the chain of internal lanes (lane indices)."""

    from_lane: int
    to_lane: int
    via: tuple[int, ...]
    direction: str  # SUMO: s, l, r, t, L, R
    tls: int  # index into MapData.tls_ids, -1 when unsignalised
    link_index: int


@dataclass(frozen=True)
class MapData:
    """The drivable map. L lanes (normal and connector), E normal edges, J junctions.

    lane_center_pts / lane_left_pts / lane_right_pts: (L, POLYLINE_POINTS, 2) resampled lines;
    lane_bbox: (L, 4) min x, min y, max x, max y of the lane polygon.
    """

    path: str
    lane_ids: tuple[str, ...]
    lane_edge: np.ndarray  # (L,) index into edge_ids, -1 for connectors
    lane_is_connector: np.ndarray  # (L,) bool
    lane_speed_mps: np.ndarray  # (L,)
    lane_width_m: np.ndarray  # (L,)
    lane_centers: tuple[Polyline, ...]
    lane_polygons: tuple[np.ndarray, ...]
    lane_center_pts: np.ndarray
    lane_left_pts: np.ndarray
    lane_right_pts: np.ndarray
    lane_bbox: np.ndarray
    lane_tls: np.ndarray  # (L,) tls index of the connection a connector belongs to, -1 otherwise
    lane_link: np.ndarray  # (L,) link index in that tls' state string, -1 otherwise
    edge_ids: tuple[str, ...]
    edge_lanes: tuple[np.ndarray, ...]  # lane indices of each edge, by SUMO lane index (right to left)
    edge_polygons: tuple[np.ndarray, ...]
    edge_length_m: np.ndarray
    junction_ids: tuple[str, ...]
    junction_polygons: tuple[np.ndarray, ...]
    tls_ids: tuple[str, ...]
    all_edge_ids: frozenset  # every non-internal edge of the net, drivable or not
    connections: tuple[Connection, ...]
    lane_index: dict = field(repr=False)
    edge_index: dict = field(repr=False)
    out_connections: dict = field(repr=False)  # lane index -> tuple of Connection
    edge_successors: dict = field(repr=False)  # edge index -> tuple of edge indices

    @property
    def num_lanes(self) -> int:
        return len(self.lane_ids)

    def edge_connections(self, from_edge: int, to_edge: int) -> list[Connection]:
        return [c for ln in self.edge_lanes[from_edge] for c in self.out_connections.get(int(ln), ())
                if self.lane_edge[c.to_lane] == to_edge]

    def lanes_near(self, xy: np.ndarray, radius_m: float) -> np.ndarray:
        """Indices of lanes whose bounding box comes within radius_m of xy (vectorised)."""
        b = self.lane_bbox
        dx = np.maximum(np.maximum(b[:, 0] - xy[0], xy[0] - b[:, 2]), 0.0)
        dy = np.maximum(np.maximum(b[:, 1] - xy[1], xy[1] - b[:, 3]), 0.0)
        return np.flatnonzero(dx * dx + dy * dy <= radius_m * radius_m)


EDGE_SEAM_OVERLAP_M = 0.5


def _extended(pts: np.ndarray, d: float) -> np.ndarray:
    """The polyline lengthened by d metres at both ends along its end directions."""
    if len(pts) < 2:
        return pts
    t0 = pts[0] - pts[1]
    t1 = pts[-1] - pts[-2]
    t0 = t0 / max(np.linalg.norm(t0), 1e-9)
    t1 = t1 / max(np.linalg.norm(t1), 1e-9)
    return np.vstack([pts[0] + d * t0, pts, pts[-1] + d * t1])


def _ring(left: np.ndarray, right: np.ndarray) -> np.ndarray:
    return np.vstack([right, left[::-1]])


def _check_xml(path: str) -> None:
    root = parse_xml(path, "network")  # gzipped (.net.xml.gz) or plain, detected by content as SUMO does
    if root.tag != "net":
        raise InputError(f"{path} is not a SUMO network (root element <{root.tag}>, expected <net>)")


def load_map(path: str) -> MapData:
    """Read a SUMO .net.xml (or .net.xml.gz) into MapData. Raises InputError on a missing/malformed/undrivable net.

    A net parsed before (the same bytes) is read from the cache instead (cosim.map.cache)."""
    from cosim.map.cache import cached_map

    return cached_map(path, parse_map)


def parse_map(path: str) -> MapData:
    """load_map without the cache: sumolib reads the net."""
    import sumolib  # sumolib is pure Python; libsumo stays confined to cosim.world

    _check_xml(path)
    try:
        net = sumolib.net.readNet(path, withInternal=True, withPrograms=False)
    except Exception as e:  # sumolib raises assorted errors on inconsistent nets
        raise InputError(f"cannot read network {path}: {e}") from None
    lanes = _drivable_lanes(net, path)
    lane_index = {ln.getID(): i for i, ln in enumerate(lanes)}
    edges = []
    for ln in lanes:
        e = ln.getEdge()
        if e.getFunction() != "internal" and (not edges or edges[-1] is not e):
            edges.append(e)
    edge_index = {e.getID(): i for i, e in enumerate(edges)}
    geometry = _lane_geometry(lanes)
    lane_edge = np.array([edge_index.get(ln.getEdge().getID(), -1) for ln in lanes], int)
    edge_lanes = tuple(np.array(sorted((lane_index[ln.getID()] for ln in e.getLanes() if ln.getID() in lane_index),
                                       key=lambda i: lanes[i].getIndex()), int) for e in edges)
    links = _connections(lanes, lane_index, lane_edge)
    jids, jpolys = _junctions(net, edge_index)
    return MapData(
        path=os.path.abspath(path),
        lane_ids=tuple(ln.getID() for ln in lanes),
        lane_edge=lane_edge,
        lane_is_connector=lane_edge < 0,
        lane_speed_mps=np.array([ln.getSpeed() for ln in lanes], float),
        lane_width_m=np.array([ln.getWidth() for ln in lanes], float),
        **geometry,
        lane_tls=links["lane_tls"],
        lane_link=links["lane_link"],
        edge_ids=tuple(e.getID() for e in edges),
        edge_lanes=edge_lanes,
        edge_polygons=_edge_polygons(lanes, edge_lanes),
        edge_length_m=np.array([e.getLength() for e in edges], float),
        junction_ids=jids,
        junction_polygons=jpolys,
        tls_ids=links["tls_ids"],
        all_edge_ids=frozenset(e.getID() for e in net.getEdges(withInternal=False)),
        connections=links["connections"],
        lane_index=lane_index,
        edge_index=edge_index,
        out_connections=links["out_connections"],
        edge_successors=links["edge_successors"],
    )


def _drivable_lanes(net, path: str) -> list:
    """Every lane (normal and internal) passenger cars may use; sidewalks, crossings, walking areas left out."""
    lanes = []
    for edge in net.getEdges(withInternal=True):
        if edge.getFunction() in ("walkingarea", "crossing"):
            continue
        for lane in edge.getLanes():
            if lane.allows("passenger") and len(lane.getShape()) >= 2:
                lanes.append(lane)
    if not any(ln.getEdge().getFunction() != "internal" for ln in lanes):
        raise InputError(f"network {path} has no lane that passenger cars may drive on")
    return lanes


def _lane_geometry(lanes: list) -> dict:
    """Centre lines, polygons, resampled centre/border points and bounding boxes of every lane."""
    centers, polys, c_pts, l_pts, r_pts, bbox = [], [], [], [], [], []
    for ln in lanes:
        c = Polyline.from_points(np.array(ln.getShape(), float)[:, :2])
        w = ln.getWidth()
        left, right = c.offset(w / 2), c.offset(-w / 2)
        ring = _ring(left.points, right.points)
        centers.append(c)
        polys.append(ring)
        c_pts.append(c.resample(POLYLINE_POINTS))
        l_pts.append(left.resample(POLYLINE_POINTS))
        r_pts.append(right.resample(POLYLINE_POINTS))
        bbox.append([*ring.min(0), *ring.max(0)])
    return {"lane_centers": tuple(centers), "lane_polygons": tuple(polys), "lane_center_pts": np.array(c_pts),
            "lane_left_pts": np.array(l_pts), "lane_right_pts": np.array(r_pts), "lane_bbox": np.array(bbox, float)}


def _edge_polygons(lanes: list, edge_lanes: tuple) -> tuple:
    """One roadblock polygon per edge, from its rightmost lane's right border to its leftmost's left border."""
    out = []
    for idx in edge_lanes:
        # roadblocks reach EDGE_SEAM_OVERLAP_M past the lane ends: SUMO's junction shapes meet the lane
        # ends along slightly different lines, which would leave slivers of "off-road" at every seam
        r_line = _extended(np.array(lanes[idx[0]].getShape(), float)[:, :2], EDGE_SEAM_OVERLAP_M)
        l_line = _extended(np.array(lanes[idx[-1]].getShape(), float)[:, :2], EDGE_SEAM_OVERLAP_M)
        right = Polyline.from_points(r_line).offset(-lanes[idx[0]].getWidth() / 2)
        left = Polyline.from_points(l_line).offset(lanes[idx[-1]].getWidth() / 2)
        out.append(_ring(left.points, right.points))
    return tuple(out)


def _connections(lanes: list, lane_index: dict, lane_edge: np.ndarray) -> dict:
    """Lane-to-lane links with their internal-lane chains, traffic-light indices and edge successors."""
    L = len(lanes)
    tls_ids: list[str] = []
    tls_index: dict[str, int] = {}
    lane_tls = np.full(L, -1, int)
    lane_link = np.full(L, -1, int)
    conns: list[Connection] = []
    out: dict[int, list[Connection]] = {}
    succ: dict[int, set[int]] = {}
    for ln in lanes:
        if ln.getEdge().getFunction() == "internal":
            continue
        a = lane_index[ln.getID()]
        for c in ln.getOutgoing():
            b = lane_index.get(c.getToLane().getID())
            if b is None:
                continue
            via, v = [], c.getViaLaneID()
            while v and v in lane_index:  # follow split internal lanes (internal junctions)
                via.append(lane_index[v])
                nxt = [o for o in lanes[lane_index[v]].getOutgoing()]
                v = nxt[0].getViaLaneID() if nxt else ""
            tid = c.getTLSID()
            t = -1
            if tid:
                t = tls_index.setdefault(tid, len(tls_ids))
                if t == len(tls_ids):
                    tls_ids.append(tid)
                for vi in via:
                    lane_tls[vi], lane_link[vi] = t, c.getTLLinkIndex()
            conn = Connection(a, b, tuple(via), c.getDirection(), t, c.getTLLinkIndex() if tid else -1)
            conns.append(conn)
            out.setdefault(a, []).append(conn)
            succ.setdefault(int(lane_edge[a]), set()).add(int(lane_edge[b]))
    return {"tls_ids": tuple(tls_ids), "lane_tls": lane_tls, "lane_link": lane_link, "connections": tuple(conns),
            "out_connections": {k: tuple(v) for k, v in out.items()},
            "edge_successors": {k: tuple(sorted(v)) for k, v in succ.items()}}


def _junctions(net, edge_index: dict) -> tuple[tuple, tuple]:
    """Ids and shapes of the junctions that touch a drivable edge."""
    jids, jpolys = [], []
    for node in net.getNodes():
        shape = np.array([p[:2] for p in node.getShape()], float).reshape(-1, 2)
        touches = any(e.getID() in edge_index for e in node.getIncoming() + node.getOutgoing())
        if touches and len(shape) >= 3:
            jids.append(node.getID())
            jpolys.append(shape)
    return tuple(jids), tuple(jpolys)
