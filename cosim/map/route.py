"""The ego's route on the map: on-route lanes, the chained centre line, junction turns, commands."""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from cosim.errors import InputError
from cosim.map.netmap import MapData
from cosim.map.polyline import Polyline


class Command(IntEnum):
    LEFT = 0
    STRAIGHT = 1
    RIGHT = 2


_DIRECTION_TO_COMMAND = {"l": Command.LEFT, "L": Command.LEFT, "t": Command.LEFT,
                         "r": Command.RIGHT, "R": Command.RIGHT, "s": Command.STRAIGHT}


@dataclass(frozen=True)
class Route:
    """The ego's route. J = junctions crossed.

    centerline: the chained lane centre lines (it does not follow lane changes except where the
    route forces one, which is blended over the edge); junction_s_m: (J, 2) entry/exit arc lengths
    on the centre line; junction_command: (J,) Command of each turn.
    """

    edge_ids: tuple[str, ...]
    edges: np.ndarray  # (E,) edge indices into MapData.edge_ids
    on_route_lane: np.ndarray  # (L,) bool
    lane_sequence: tuple[int, ...]  # lanes (and connectors) the centre line follows
    centerline: Polyline
    junction_s_m: np.ndarray
    junction_command: np.ndarray
    lane_s_m: np.ndarray  # (len(lane_sequence),) arc length where each lane of the sequence starts
    lane_speed_mps: np.ndarray  # (len(lane_sequence),) its speed limit

    def speed_limit_at(self, s_m: np.ndarray) -> np.ndarray:
        i = np.minimum(np.maximum(np.searchsorted(self.lane_s_m, s_m, side="right") - 1, 0), len(self.lane_s_m) - 1)
        return self.lane_speed_mps[i]

    @property
    def length_m(self) -> float:
        return self.centerline.length_m

    def command_at(self, s_m: float, horizon_m: float = 80.0) -> Command:
        """The turn of the next junction on the route within horizon_m ahead (or being crossed), else straight."""
        for (entry, exit_), cmd in zip(self.junction_s_m, self.junction_command):
            if exit_ > s_m:
                return Command(int(cmd)) if entry - s_m <= horizon_m else Command.STRAIGHT
        return Command.STRAIGHT


def _feasible_lanes(m: MapData, edges: list[int]) -> list[set[int]]:
    """Per route edge, the lanes from which the rest of the route can be driven without a lane change."""
    feas = [set() for _ in edges]
    feas[-1] = set(int(i) for i in m.edge_lanes[edges[-1]])
    for i in range(len(edges) - 2, -1, -1):
        feas[i] = {c.from_lane for c in m.edge_connections(edges[i], edges[i + 1]) if c.to_lane in feas[i + 1]}
        if not feas[i]:  # reachable only through a lane change downstream: any connecting lane will do
            feas[i] = {c.from_lane for c in m.edge_connections(edges[i], edges[i + 1])}
    return feas


def _blend(a: Polyline, b: Polyline, n: int = 40) -> np.ndarray:
    """Points moving smoothly from lane a to the parallel lane b along one edge."""
    u = np.linspace(0.0, 1.0, n)
    L = min(a.length_m, b.length_m)
    u0 = min(0.1, 10.0 / max(L, 1e-3))
    u1 = min(1.0, u0 + max(40.0, 0.5 * L) / max(L, 1e-3))
    w = np.clip((u - u0) / max(u1 - u0, 1e-6), 0.0, 1.0)
    w = w * w * (3 - 2 * w)
    pa = a.interpolate(u * a.length_m)[:, :2]
    pb = b.interpolate(u * b.length_m)[:, :2]
    return (1 - w)[:, None] * pa + w[:, None] * pb


def build_route(m: MapData, edge_ids: list[str], start_lane: int | None = None) -> Route:
    """Validate a route (edge ids) against the map and build its geometry. Raises InputError."""
    if not edge_ids:
        raise InputError("the ego route is empty")
    missing = [e for e in edge_ids if e not in m.edge_index]
    if missing:
        raise InputError(f"the ego route names edge '{missing[0]}' that the network lacks (or that cars may not use)")
    edges = [m.edge_index[e] for e in edge_ids]
    for a, b in zip(edges, edges[1:]):
        if b not in m.edge_successors.get(a, ()):
            raise InputError(f"the ego route is not connected: no connection from edge '{m.edge_ids[a]}' to '{m.edge_ids[b]}'")
    feas = _feasible_lanes(m, edges)

    on_route = np.zeros(m.num_lanes, bool)
    for e in edges:
        on_route[m.edge_lanes[e]] = True
    for a, b in zip(edges, edges[1:]):
        for c in m.edge_connections(a, b):
            on_route[list(c.via)] = True

    def rank(e: int, lane: int) -> int:  # lane's position across its edge, right to left
        return int(np.searchsorted(m.edge_lanes[e], lane))

    cur = start_lane if start_lane is not None and m.lane_edge[start_lane] == edges[0] else None
    if cur is None:
        cur = sorted(feas[0])[0]
    pts: list[np.ndarray] = []
    seq: list[int] = []
    seq_s: list[float] = []
    junctions, commands = [], []
    s_acc = 0.0
    for i, e in enumerate(edges):
        if cur not in feas[i]:
            target = min(sorted(feas[i]), key=lambda ln: abs(rank(e, ln) - rank(e, cur)))
            seg = _blend(m.lane_centers[cur], m.lane_centers[target])
            seq += [cur, target]
            seq_s += [s_acc, s_acc]
            cur = target
        else:
            seg = m.lane_centers[cur].points
            seq.append(cur)
            seq_s.append(s_acc)
        pts.append(seg)
        s_acc += float(np.linalg.norm(np.diff(seg, axis=0), axis=1).sum())
        if i + 1 == len(edges):
            break
        options = [c for c in m.out_connections.get(cur, ()) if m.lane_edge[c.to_lane] == edges[i + 1]]
        if not options:  # the lane has no link to the next edge: use the nearest lane that does
            cands = [c for c in m.edge_connections(e, edges[i + 1])]
            conn = min(cands, key=lambda c: abs(rank(e, c.from_lane) - rank(e, cur)))
            pts[-1] = _blend(m.lane_centers[cur], m.lane_centers[conn.from_lane])
            seq.append(conn.from_lane)
            seq_s.append(seq_s[-1])
        else:
            good = [c for c in options if c.to_lane in feas[i + 1]]
            conn = (good or options)[0]
        entry = s_acc
        for v in conn.via:
            vp = m.lane_centers[v].points
            pts.append(vp)
            seq.append(v)
            seq_s.append(s_acc)
            s_acc += float(np.linalg.norm(np.diff(vp, axis=0), axis=1).sum())
        junctions.append((entry, s_acc))
        commands.append(int(_DIRECTION_TO_COMMAND.get(conn.direction, Command.STRAIGHT)))
        cur = conn.to_lane

    centerline = Polyline.from_points(np.vstack(pts))
    # junction arc lengths were accumulated on the raw chain; rescale to the de-duplicated polyline
    raw_total = max(s_acc, 1e-9)
    scale = centerline.length_m / raw_total
    js = np.array(junctions, float).reshape(-1, 2) * scale
    return Route(tuple(edge_ids), np.array(edges, int), on_route, tuple(seq), centerline,
                 js, np.array(commands, int), np.array(seq_s) * scale, m.lane_speed_mps[np.array(seq, int)])


def continuation(m: MapData, edge_id: str, n_edges: int = 3) -> list[str]:
    """Up to n_edges edges that follow edge_id, going straight where possible (never a U-turn).

    The world extends the ego's SUMO route with these so SUMO never retires the ego at a route's end.
    """
    out: list[str] = []
    e = m.edge_index.get(edge_id)
    while e is not None and len(out) < n_edges:
        best = None
        for nxt in m.edge_successors.get(e, ()):
            dirs = {c.direction for c in m.edge_connections(e, nxt)}
            if dirs == {"t"} or m.edge_ids[nxt] in out or nxt == e:
                continue
            if best is None or "s" in dirs:
                best = nxt
        if best is None:
            break
        out.append(m.edge_ids[best])
        e = best
    return out
