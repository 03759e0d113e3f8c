"""Builds a planner's Observation from a world snapshot: vectorised selection, no per-agent loops."""

from __future__ import annotations

import numpy as np

from cosim.arrays import norm_xy
from cosim.map.netmap import MapData
from cosim.map.route import Route
from cosim.types import AgentStates, MapPolylines, Observation, PolylineKind, TLState

_TL_LUT = np.zeros(256, np.int8)
for _c in "Gg":
    _TL_LUT[ord(_c)] = TLState.GREEN
for _c in "yY":
    _TL_LUT[ord(_c)] = TLState.YELLOW
for _c in "rRu":
    _TL_LUT[ord(_c)] = TLState.RED


class LaneLights:
    """Maps SUMO's per-TLS state strings to a TLState per lane (connectors only) in one gather."""

    def __init__(self, m: MapData):
        self._m = m
        self._has = m.lane_tls >= 0
        self._last: tuple | None = None  # (per-TLS strings, their lane states): the lights change every few seconds

    def lane_states(self, tls_states: tuple[str, ...]) -> np.ndarray:
        """(L,) TLState per lane for the given per-TLS strings (read-only: the last strings' array is handed out
        again while they stay the same)."""
        last = self._last
        if last is not None and last[0] == tls_states:
            return last[1]
        out = self._lane_states(tls_states)
        out.flags.writeable = False
        self._last = (tuple(tls_states), out)
        return out

    def _lane_states(self, tls_states: tuple[str, ...]) -> np.ndarray:
        out = np.zeros(self._m.num_lanes, np.int8)
        if not tls_states or not self._has.any():
            return out
        lengths = np.array([len(s) for s in tls_states])
        offsets = np.concatenate([[0], np.cumsum(lengths)[:-1]])
        codes = _TL_LUT[np.frombuffer("".join(tls_states).encode(), np.uint8)]
        tls, link = self._m.lane_tls[self._has], self._m.lane_link[self._has]
        ok = link < lengths[tls]
        vals = np.zeros(len(tls), np.int8)
        vals[ok] = codes[offsets[tls[ok]] + link[ok]]
        out[self._has] = vals
        return out

    def lane_states_many(self, tls_seq) -> np.ndarray:
        """(T, L) lane_states of every instant's per-TLS strings; each distinct tuple is converted once (a
        rollout's lights change a few times a minute, so a 60 s log has a handful of distinct ones in 600)."""
        index: dict[tuple, int] = {}
        rows = [index.setdefault(tuple(t), len(index)) for t in tls_seq]
        if not rows:
            return np.zeros((0, self._m.num_lanes), np.int8)
        return np.stack([self._lane_states(t) for t in index])[rows]


class ObservationBuilder:
    """Per-rollout precomputation (polyline tables) + the per-frame vectorised selection."""

    def __init__(self, m: MapData, route: Route, radius_m: float = 80.0):
        self.m, self.route, self.radius_m = m, route, radius_m
        self.lights = LaneLights(m)
        normal = np.flatnonzero(~m.lane_is_connector)
        conn = np.flatnonzero(m.lane_is_connector)
        self._pts = np.concatenate([m.lane_center_pts[normal], m.lane_left_pts[normal],
                                    m.lane_right_pts[normal], m.lane_center_pts[conn]])
        self._lane = np.concatenate([normal, normal, normal, conn])
        self._kind = np.concatenate([np.full(len(normal), PolylineKind.LANE_CENTER),
                                     np.full(len(normal), PolylineKind.LANE_LEFT_BORDER),
                                     np.full(len(normal), PolylineKind.LANE_RIGHT_BORDER),
                                     np.full(len(conn), PolylineKind.CONNECTOR_CENTER)]).astype(np.int8)
        # lane -> its polylines, as a dense (L, 3) table padded with -1
        self._lane_polys = np.full((m.num_lanes, 3), -1, int)
        counts = np.zeros(m.num_lanes, int)
        for p, ln in enumerate(self._lane):
            self._lane_polys[ln, counts[ln]] = p
            counts[ln] += 1
        jp = m.junction_polygons
        self._junction_center = np.array([p.mean(0) for p in jp]) if jp else np.zeros((0, 2))
        self._junction_radius = np.array([np.linalg.norm(p - p.mean(0), axis=1).max() for p in jp]) if jp else np.zeros(0)

    def map_near(self, xy: np.ndarray, lane_states: np.ndarray) -> MapPolylines:
        lanes = self.m.lanes_near(xy, self.radius_m)
        polys = self._lane_polys[lanes].ravel()
        polys = np.sort(polys[polys >= 0])
        ln = self._lane[polys]
        jd = norm_xy(self._junction_center - xy) - self._junction_radius if len(self._junction_center) else np.zeros(0)
        junctions = tuple(self.m.junction_polygons[i] for i in np.flatnonzero(jd <= self.radius_m))
        return MapPolylines(self._pts[polys], self._kind[polys], ln, self.m.lane_speed_mps[ln],
                            self.route.on_route_lane[ln], lane_states[ln], junctions)

    def agents_near(self, xy: np.ndarray, agents: AgentStates) -> AgentStates:
        if len(agents) == 0:
            return agents
        d2 = ((agents.xy_m - xy) ** 2).sum(1)
        return agents.select(np.flatnonzero(d2 <= self.radius_m ** 2))

    def build(self, frame_id: int, prev_frame_id: int, time_s: float, ego_state: np.ndarray,
              ego_history: np.ndarray, agents: AgentStates, tls_states: tuple[str, ...],
              progress_m: float) -> Observation:
        xy = ego_state[:2]
        lane_states = self.lights.lane_states(tls_states)
        return Observation(frame_id, prev_frame_id, time_s, ego_state, ego_history,
                           self.agents_near(xy, agents), self.map_near(xy, lane_states),
                           self.route.edge_ids, progress_m, int(self.route.command_at(progress_m)))
