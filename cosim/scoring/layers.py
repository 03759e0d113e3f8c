"""The SUMO map as NAVSIM scoring layers (issue #3): ROADBLOCK = an edge's lanes, LANE, LANE_CONNECTOR, INTERSECTION."""

from __future__ import annotations

import os
import weakref
from dataclasses import dataclass

import numpy as np

from cosim.arrays import unique
from cosim.geometry.polygons import PolygonIndex

from cosim.map.cache import derived_entry, write_whole
from cosim.map.netmap import MapData
from cosim.map.route import Route
from cosim.rollout_log import scatter_boxes
from cosim.scoring.scene import AgentTracks, MapLayer, SceneBatch, ScoringAgents, ScoringMap
from cosim.types import AgentStates, AgentType, TLState

_RED, _STATIC = int(TLState.RED), int(AgentType.STATIC)  # plain ints: an IntEnum against an array costs ~4x


@dataclass(frozen=True, eq=False)
class SumoScoringMap:
    """A ScoringMap over the whole SUMO net, plus where each SUMO lane's polygon sits in it."""

    smap: ScoringMap
    lane_poly: np.ndarray  # (L,) polygon index of each lane (normal and connector)
    connector_on_route: np.ndarray  # (L,) bool: on-route connector (can become a red-light polygon)

    def red_light_mask(self, lane_states: np.ndarray) -> np.ndarray:
        """(T, L) TLState per lane -> (T, P) red on-route connector polygons."""
        red = (np.asarray(lane_states) == _RED) & self.connector_on_route[None]
        out = np.zeros((red.shape[0], self.smap.n_polygons), bool)
        t, ln = np.nonzero(red)
        out[t, self.lane_poly[ln]] = True
        return out


_INDEX: dict[int, tuple[weakref.ref, PolygonIndex]] = {}  # id(MapData) -> its polygon index (MapData is unhashable)
# from this many scoring polygons on, a net's cell classification is kept on disk beside its parsed map
# (cosim.map.cache): a 20 x 20 netgenerate grid (17,952 polygons) builds its index in 1.1-1.3 s in every process that
# scores, 0.17-0.21 s from the kept classification; the project's nets (a few hundred polygons) in 13-40 ms
DISK_INDEX_MIN_POLYGONS = 2000
_HERE = os.path.dirname(os.path.abspath(__file__))
_INDEX_SOURCES = tuple(os.path.join(_HERE, "..", *p) for p in (("scoring", "layers.py"), ("geometry", "polygons.py"),
                                                              ("geometry", "cells.py"), ("arrays.py",)))


def _build_index(m: MapData, polys: list) -> PolygonIndex:
    """PolygonIndex.build(polys), its classification read from the disk cache for a large net (or written there)."""
    entry = derived_entry(m.path, "polygon-cells.npz", _INDEX_SOURCES) if len(polys) >= DISK_INDEX_MIN_POLYGONS else None
    if entry is None:
        return PolygonIndex.build(polys)
    try:
        with np.load(entry) as z:
            return PolygonIndex.build(polys, classified={k: z[k] for k in z.files})
    except Exception:  # noqa: BLE001 - none yet, damaged, cut short: classify and keep it
        pass
    index = PolygonIndex.build(polys)
    write_whole(entry, lambda f: np.savez(f, **index.classified()))
    return index


def _map_index(m: MapData, polys: list) -> PolygonIndex:
    """The polygon index of a map's scoring polygons, built once per MapData (each planner, the evaluation
    and the selector ask for a scoring map of the same net; only the route masks differ), and for a large net
    classified once per net (on disk)."""
    hit = _INDEX.get(id(m))
    if hit is not None and hit[0]() is m:
        return hit[1]
    index = _build_index(m, polys)
    key = id(m)
    _INDEX[key] = (weakref.ref(m, lambda _ref: _INDEX.pop(key, None)), index)
    return index


def scoring_map(m: MapData, route: Route) -> SumoScoringMap:
    polys, types, ids = [], [], []
    for eid, poly in zip(m.edge_ids, m.edge_polygons):
        polys.append(poly), types.append(MapLayer.ROADBLOCK), ids.append(eid)
    lane_poly = np.arange(m.num_lanes) + len(polys)
    for lid, poly, conn in zip(m.lane_ids, m.lane_polygons, m.lane_is_connector):
        polys.append(poly), types.append(MapLayer.LANE_CONNECTOR if conn else MapLayer.LANE), ids.append(lid)
    for jid, poly in zip(m.junction_ids, m.junction_polygons):
        polys.append(poly), types.append(MapLayer.INTERSECTION), ids.append(jid)
    # Deviation from NAVSIM (which does not load roadblock connectors): SUMO junction shapes do not
    # always cover the internal lanes (OpenStreetMap imports especially), so connector lanes are also
    # drivable area, as roadblock-connector polygons in the DAC set.
    for lid, poly in zip(np.array(m.lane_ids)[m.lane_is_connector], np.array(m.lane_polygons, dtype=object)[m.lane_is_connector]):
        polys.append(poly), types.append(MapLayer.ROADBLOCK), ids.append(f"connector:{lid}")
    on_route_ids = [m.lane_ids[i] for i in np.flatnonzero(route.on_route_lane)]
    smap = ScoringMap.build(polys, types, ids, on_route_ids, route.centerline.points, index=_map_index(m, polys))
    return SumoScoringMap(smap, lane_poly, m.lane_is_connector & route.on_route_lane)


def agents_from_frames(frames: list[AgentStates], red_light: np.ndarray, n_frames: int = 41) -> ScoringAgents:
    """Observed agents over consecutive 0.1 s instants (frame 0 = now) -> ScoringAgents aligned by uid.

    Frames past the end of the list hold no agents (the rollout ended).
    """
    frames = frames[:n_frames]
    uids = unique(np.concatenate([f.uid for f in frames])) if frames else np.zeros(0, int)
    N = len(uids)
    boxes = np.zeros((n_frames, N, 5))
    valid = np.zeros((n_frames, N), bool)
    speed = np.zeros((n_frames, N))
    static = np.zeros(N, bool)
    for t, f in enumerate(frames):  # one vectorised scatter per instant
        if len(f):
            j = np.searchsorted(uids, f.uid)
            boxes[t, j] = f.boxes()
            valid[t, j] = True
            speed[t, j] = f.speed_mps
            static[j] |= f.kind == _STATIC
    red = red_light[:n_frames]
    if len(red) < n_frames:
        red = np.concatenate([red, np.zeros((n_frames - len(red), red.shape[1]), bool)])
    # SUMO's agents are dynamic (vehicle, bicycle, pedestrian); a scenario's cones are static objects (NC 0.5)
    return ScoringAgents.build(boxes, valid, speed, ~static, red, ids=[str(u) for u in uids])


class RolloutAgents:
    """A whole rollout's agents in one table (S instants × U uids), built with one scatter of every
    instant's rows, so that each 4 s scoring window is a slice: window(k) equals
    agents_from_frames(frames[k:k + n], ...)."""

    def __init__(self, frames: list[AgentStates]):
        cat = np.concatenate
        uid = cat([f.uid for f in frames]) if frames else np.zeros(0, int)
        self.uids = unique(uid)
        S, U = len(frames), len(self.uids)
        self.boxes = np.zeros((S, U, 5))
        self.valid = np.zeros((S, U), bool)
        self.speed = np.zeros((S, U))
        self.static = np.zeros(U, bool)
        if len(uid):
            t = np.repeat(np.arange(S), [len(f.uid) for f in frames])  # len(f.uid): a third of len(f)'s time
            j = np.searchsorted(self.uids, uid)
            r = t * U + j  # flat (instant, uid) rows
            scatter_boxes(self.boxes, r, frames)
            self.valid.reshape(-1)[r] = True
            self.speed.reshape(-1)[r] = cat([f.speed_mps for f in frames])
            self.static[j[cat([f.kind for f in frames]) == _STATIC]] = True

    def window(self, k: int, red_light: np.ndarray, n_frames: int = 41) -> ScoringAgents:
        """Instants k .. k + n_frames - 1 (past the end: no agents); red_light (T_r, P) from instant k."""
        return self.window_tracks(k, red_light, n_frames).build()

    def window_tracks(self, k: int, red_light: np.ndarray, n_frames: int = 41) -> AgentTracks:
        """window() before its build (window_batch gathers a block of windows at once)."""
        sl = slice(k, k + n_frames)
        cols = np.flatnonzero(self.valid[sl].any(axis=0))
        m = self.valid[sl].shape[0]
        boxes = np.zeros((n_frames, len(cols), 5))
        valid = np.zeros((n_frames, len(cols)), bool)
        speed = np.zeros((n_frames, len(cols)))
        boxes[:m], valid[:m], speed[:m] = self.boxes[sl][:, cols], self.valid[sl][:, cols], self.speed[sl][:, cols]
        red = red_light[:n_frames]
        if len(red) < n_frames:
            red = np.concatenate([red, np.zeros((n_frames - len(red), red.shape[1]), bool)])
        return AgentTracks(boxes, valid, speed, ~self.static[cols], red, [str(u) for u in self.uids[cols]])

    def window_batch(self, smap: ScoringMap, ks: np.ndarray, red_light: np.ndarray, red_offset: int = 0,
                     n_frames: int = 41) -> SceneBatch:
        """SceneBatch.from_tracks of window_tracks(k, red_light[k + red_offset:], n_frames) for every k of ks, the
        windows gathered in one pass: group g's objects are those present in its window, ascending."""
        ks = np.asarray(ks, dtype=np.int64)
        S, U = self.valid.shape
        seen = np.concatenate([np.zeros((1, U), np.int64), np.cumsum(self.valid, axis=0)])
        present = seen[np.minimum(ks + n_frames, S)] - seen[np.minimum(ks, S)] > 0
        g, u = np.divmod(np.flatnonzero(present), U)  # by window, then uid
        rows = ks[g][None] + np.arange(n_frames)[:, None]  # (T, N) the table's instants
        at = np.minimum(rows, S - 1) * U + u  # flat (instant, uid) rows: 1-D gathers, a third of 2-index ones' time
        boxes = np.take(self.boxes.reshape(S * U, 5), at, axis=0)
        valid, speed = self.valid.reshape(-1).take(at), self.speed.reshape(-1).take(at)
        past = rows >= S  # windows running past the rollout's end: no agents there
        if past.any():
            boxes[past], valid[past], speed[past] = 0.0, False, 0.0
        r = (ks + red_offset)[:, None] + np.arange(n_frames)[None]  # (G, T) the lights' instants
        n_r = len(red_light)
        if n_r <= r.max():  # past the end: no red light
            red_light = np.concatenate([red_light, np.zeros((int(r.max()) + 1 - n_r, red_light.shape[1]), bool)])
        red = red_light[r]
        ids = list(map(str, self.uids[u].tolist()))
        return SceneBatch.from_columns(smap, boxes, valid, speed, ~self.static[u], red, ids,
                                       np.bincount(g, minlength=len(ks)))


def constant_velocity_agents(agents: AgentStates, red_light_now: np.ndarray, n_frames: int = 41,
                             dt_s: float = 0.1, braking_mps2: float | None = None) -> ScoringAgents:
    """PDM-Closed's planning observation: current agents moved at constant velocity; lights held
    (constant_velocity_tracks, built)."""
    return constant_velocity_tracks(agents, red_light_now, n_frames, dt_s, braking_mps2).build()


def constant_velocity_tracks(agents: AgentStates, red_light_now: np.ndarray, n_frames: int = 41,
                             dt_s: float = 0.1, braking_mps2: float | None = None) -> AgentTracks:
    """PDM-Closed's planning observation before its build: current agents moved at constant velocity; lights held
    (constant_velocity_columns of one frame)."""
    boxes, speed, is_agent, ids, _ = constant_velocity_columns([agents], n_frames, dt_s, braking_mps2)
    red = np.repeat(np.asarray(red_light_now, bool)[None], n_frames, axis=0)
    return AgentTracks(boxes, np.ones(speed.shape, bool), speed, is_agent, red, ids)


def constant_velocity_batch(smap: ScoringMap, agents: list[AgentStates], red_light_now: np.ndarray, n_frames: int = 41,
                            dt_s: float = 0.1, braking_mps2: float | None = None) -> SceneBatch:
    """SceneBatch.from_tracks of G frames' constant_velocity_tracks (red_light_now (G, P)), the agents moved in one
    pass (constant_velocity_columns)."""
    boxes, speed, is_agent, ids, counts = constant_velocity_columns(agents, n_frames, dt_s, braking_mps2)
    red = np.repeat(np.asarray(red_light_now, bool)[:, None], n_frames, axis=1)
    return SceneBatch.from_columns(smap, boxes, np.ones(speed.shape, bool), speed, is_agent, red, ids, counts)


def constant_velocity_columns(agents: list[AgentStates], n_frames: int = 41, dt_s: float = 0.1,
                              braking_mps2: float | None = None) -> tuple:
    """The agents of F frames moved at constant velocity, end to end (N in all): boxes (T, N, 5), speed (T, N),
    is_agent (N,), ids (N strings), counts (F,); every value the one frame's.

    braking_mps2: agents decelerating harder than this (a positive rate) keep their deceleration until they stand
    (a braking lead forecast at its current speed looks 20-30 m farther away after 4 s than it will be)."""
    t = np.arange(n_frames) * dt_s
    counts = np.array([len(a.uid) for a in agents], dtype=np.int64)
    some = [a for a in agents if len(a)]
    if len(some) == 1:
        a = some[0]
    elif some:
        a = AgentStates(*(np.concatenate([getattr(x, f) for x in some]) for f in
                          ("uid", "xy_m", "yaw_rad", "speed_mps", "accel_mps2", "length_m", "width_m", "kind")))
    else:
        a = AgentStates.empty()
    now = a.boxes()
    boxes = np.repeat(now[None], n_frames, axis=0)
    speed = np.repeat(a.speed_mps[None], n_frames, axis=0)
    if len(a):
        heading = np.stack([np.cos(a.yaw_rad), np.sin(a.yaw_rad)], 1)
        d = heading * a.speed_mps[:, None]
        boxes[:, :, :2] += t[:, None, None] * d[None]
        if braking_mps2 is not None:
            brake = np.flatnonzero((a.accel_mps2 < -braking_mps2) & (a.speed_mps > 0.0))
            if brake.shape[0]:
                v, acc = a.speed_mps[brake], a.accel_mps2[brake]
                tc = np.minimum(t[:, None], v[None] / -acc[None])  # (T, K) time braking before standing
                dist = v[None] * tc + 0.5 * acc[None] * tc * tc
                boxes[:, brake, :2] = now[None, brake, :2] + dist[..., None] * heading[None, brake]
                speed[:, brake] = np.maximum(v[None] + acc[None] * t[:, None], 0.0)
    return boxes, speed, a.kind != _STATIC, list(map(str, a.uid.tolist())), counts
