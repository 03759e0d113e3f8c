"""Scenario types shaped by the road and its users: lane closure with cones, jaywalking pedestrian,
unprotected left turn against a dense oncoming stream, dense merge from an ending lane."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.map.netmap import MapData
from cosim.map.route import build_route
from cosim.scenarios.base import (AddVehicle, CloseLane, Param, Placement, PlaceProp, RemoveProp, ScenarioType, Script,
                                  SwitchLight, View, edge_start_s, lane_point, predecessors, route_around,
                                  sumo_lane_index)
from cosim.scenarios.vehicles import _crosses, junction_site, long_edges
from cosim.types import AgentType

CONE_L_M, CONE_W_M = 0.5, 0.5  # a traffic cone's footprint
PED_L_M, PED_W_M = 0.6, 0.6
CONE_PID0, PED_PID = 1000, 2000
STREAM_START_M = 150.0  # stream vehicles enter this far before the end of their approach
STREAM_TRIGGER_M = 120.0  # the oncoming stream starts when the ego is this far from its junction
SWITCH_M = 40.0  # a signalised unprotected left turns (permissive) green when the ego is this far from it
HOLD_S = 30.0  # ... and stays so this long: the turn waits for a gap in the stream, not for the cycle
MERGE_TRIGGER_M = 300.0  # the mainline stream starts when the ego is this far from its merge edge
APPROACH_M = 150.0  # a work zone appears when the ego is this far from it (beyond the 80 m observation)


def _route_lane_on(m: MapData, route, edge: str) -> int:
    e = m.edge_index[edge]
    return next(ln for ln in route.lane_sequence if m.lane_edge[ln] == e)


# ---- lane closure with cones ----------------------------------------------------------------------
@dataclass
class ClosureScript(Script):
    def step(self, view: View) -> list:
        if self.triggered_at_s is not None or self.progress_m(view) < self.site["trigger_s_m"]:
            return []
        self.triggered_at_s = view.time_s
        edge = self.site["edge"]
        lane = _route_lane_on(self.m, self.route, edge)
        L = float(self.m.edge_length_m[self.m.edge_index[edge]])
        start = min(self.params["start_m"], L - self.params["length_m"] - 10.0)
        cmds: list = [CloseLane(self.m.lane_ids[lane])]
        w = float(self.m.lane_width_m[lane])
        n = int(self.params["length_m"] // self.params["spacing_m"]) + 1
        cones = []
        for i in range(n):  # a 3-cone taper across the lane, then a line along its centre
            s = start + i * self.params["spacing_m"]
            p, h = lane_point(self.m, lane, s)
            lat = (-0.5 + min(i, 2) * 0.5) * (w - 0.8) if i < 3 else 0.0
            xy = p + lat * np.array([-np.sin(h), np.cos(h)])
            cones.append([round(float(xy[0]), 3), round(float(xy[1]), 3)])
            cmds.append(PlaceProp(CONE_PID0 + i, float(xy[0]), float(xy[1]), h, CONE_L_M, CONE_W_M, int(AgentType.STATIC)))
        s0 = edge_start_s(self.route, self.m, edge)
        self.site.update(lane=self.m.lane_ids[lane], start_m=round(start, 2), cones=cones,
                         goal_s_m=round(s0 + start + self.params["length_m"] + 5.0, 2))
        self.event(view, "work zone placed", cones=n, lane=self.m.lane_ids[lane])
        return cmds


def _closable(m: MapData, route_edges: tuple[str, ...], edge: str) -> bool:
    """Closing the route's lane on `edge` leaves the route drivable: another lane of it leads on."""
    i = list(route_edges).index(edge)
    lane = _route_lane_on(m, build_route(m, list(route_edges)), edge)
    if i + 1 == len(route_edges):
        return True
    nxt = m.edge_index[route_edges[i + 1]]
    return any(c.from_lane != lane for c in m.edge_connections(m.edge_index[edge], nxt))


@dataclass(frozen=True)
class LaneClosure(ScenarioType):
    def place(self, m, rng, params):
        need = params["start_m"] + params["length_m"] + 30.0
        for e in rng.permutation(long_edges(m, need, 2)) if long_edges(m, need, 2) else []:
            route = route_around(m, [int(e)], before_m=60.0, after_m=80.0, rng=rng)
            if route is not None and _closable(m, route, m.edge_ids[int(e)]):
                return Placement(route, {"edge": m.edge_ids[int(e)]})
        raise self.no_place(m)

    def script(self, m, route, placement, params):
        site = dict(placement.site)  # the work zone appears as the ego approaches it
        site["trigger_s_m"] = round(max(edge_start_s(route, m, site["edge"]) + params["start_m"] - APPROACH_M, 0.0), 2)
        return ClosureScript(m, route, params, site)


# ---- jaywalking pedestrian ---------------------------------------------------------------------
@dataclass
class JaywalkScript(Script):
    xy: np.ndarray | None = None
    heading: float = 0.0
    end_u_m: float = 0.0
    u_m: float = 0.0
    gone: bool = False

    def step(self, view: View) -> list:
        if self.gone:
            return []
        if self.triggered_at_s is None:
            s = self.progress_m(view)
            tta = (self.site["cross_s_m"] - s) / max(view.ego_speed_mps, 2.0)
            if tta > self.params["tta_s"] or self.site["cross_s_m"] - s < 8.0:
                return []
            self.triggered_at_s = view.time_s
            p = self.route.centerline.interpolate(np.array([self.site["cross_s_m"]]))[0]
            left = np.array([-np.sin(p[2]), np.cos(p[2])])
            # it reaches the ego's lane centre when the ego would: start speed × tta to one side
            side = 1.0 if self.params["from_left"] >= 0.5 else -1.0
            d0 = max(self.params["speed_mps"] * tta, self.site["half_road_m"] + 1.0)
            self.xy = p[:2] + side * d0 * left
            self.heading = float(np.arctan2(-side * left[1], -side * left[0]))
            self.end_u_m = d0 + self.site["half_road_m"] + 2.0
            self.event(view, "pedestrian starts crossing", x_m=round(float(self.xy[0]), 2),
                       y_m=round(float(self.xy[1]), 2), speed_mps=self.params["speed_mps"])
        else:
            self.u_m += self.params["speed_mps"] * 0.1
            if self.u_m >= self.end_u_m:
                self.gone = True
                self.event(view, "pedestrian reached the other side")
                return [RemoveProp(PED_PID)]
        xy = self.xy + self.u_m * np.array([np.cos(self.heading), np.sin(self.heading)])
        return [PlaceProp(PED_PID, float(xy[0]), float(xy[1]), self.heading, PED_L_M, PED_W_M,
                          int(AgentType.PEDESTRIAN), self.params["speed_mps"])]


@dataclass(frozen=True)
class Jaywalker(ScenarioType):
    def place(self, m, rng, params):
        for e in rng.permutation(long_edges(m, 100.0)) if long_edges(m, 100.0) else []:
            route = route_around(m, [int(e)], before_m=60.0, after_m=60.0, rng=rng)
            if route is not None:
                return Placement(route, {"edge": m.edge_ids[int(e)]})
        raise self.no_place(m)

    def script(self, m, route, placement, params):
        site = dict(placement.site)
        e = m.edge_index[site["edge"]]
        s0 = edge_start_s(route, m, site["edge"])
        site["cross_s_m"] = round(s0 + 0.5 * float(m.edge_length_m[e]), 2)  # away from junctions and crossings
        site["half_road_m"] = 0.5 * float(sum(m.lane_width_m[ln] for ln in m.edge_lanes[e])) + 0.5 * float(
            m.lane_width_m[m.edge_lanes[e][0]])
        site["goal_s_m"] = site["cross_s_m"] + 10.0
        return JaywalkScript(m, route, params, site)


# ---- unprotected left turn ---------------------------------------------------------------------
@dataclass
class StreamScript(Script):
    """Inserts a vehicle every `headway_s` on an approach lane: an oncoming or mainline stream; with an
    `n_vehicles` parameter a platoon of that many, after which the gap opens. Where the site names the
    ego's light (`tls`, `link`), it turns green for the ego SWITCH_M before the junction."""

    n: int = 0
    next_s: float = 0.0
    switched: bool = False

    def step(self, view: View) -> list:
        cmds = self._light(view)
        if self.triggered_at_s is None:
            if self.progress_m(view) < self.site.get("trigger_s_m", -1.0):
                return cmds  # the stream meets the ego at the conflict: it starts as the ego approaches
            self.triggered_at_s = view.time_s
            self.next_s = view.time_s
            self.event(view, "stream starts", approach=self.site["approach"], headway_s=self.params["headway_s"])
        platoon = round(self.params["n_vehicles"]) if "n_vehicles" in self.params else np.inf
        if view.time_s + 1e-9 < self.next_s or self.n >= platoon:
            return cmds
        self.next_s += self.params["headway_s"]
        self.n += 1
        # close enough to the conflict to be there when the ego is (an approach may be long)
        L = float(self.m.edge_length_m[self.m.edge_index[self.site["approach"]]])
        return cmds + [AddVehicle(f"scn_stream{self.n}", tuple(self.site["stream_route"]), self.site["approach_lane"],
                                  max(0.0, L - STREAM_START_M), self.params["speed_mps"])]

    def _light(self, view: View) -> list:
        """A long permissive green (the stream's green too) whatever the cycle: the turn is unprotected."""
        if self.switched or self.site.get("tls", -1) < 0 or not view.tls:
            return []
        to_go = self.site["junction_entry_s_m"] - self.progress_m(view)
        if to_go > SWITCH_M or to_go < 0.5:
            return []
        self.switched = True
        self.event(view, "ego's light switched to green", was=view.tls[self.site["tls"]][self.site["link"]])
        return [SwitchLight(self.site["tls"], self.site["link"], "gG", self.site["stream_link"], "Gg", hold_s=HOLD_S)]


@dataclass(frozen=True)
class UnprotectedLeft(ScenarioType):
    def place(self, m, rng, params):
        lefts = [c for c in m.connections if c.direction in "lL" and c.via]
        for i in rng.permutation(len(lefts)) if lefts else []:
            c = lefts[int(i)]
            a, b = int(m.lane_edge[c.from_lane]), int(m.lane_edge[c.to_lane])
            mine = np.vstack([m.lane_centers[v].points[:, :2] for v in c.via])
            h_in = m.lane_centers[c.from_lane].points[-1, :2] - m.lane_centers[c.from_lane].points[-2, :2]
            for o in m.connections:
                oe = int(m.lane_edge[o.from_lane])
                if o.direction != "s" or not o.via or oe == a or m.edge_length_m[oe] < 60.0:
                    continue
                oh = m.lane_centers[o.from_lane].points[-1, :2] - m.lane_centers[o.from_lane].points[-2, :2]
                cosang = float(np.dot(h_in, oh) / (np.linalg.norm(h_in) * np.linalg.norm(oh) + 1e-9))
                theirs = np.vstack([m.lane_centers[v].points[:, :2] for v in o.via])
                if cosang > -0.7 or not _crosses(mine, theirs):
                    continue  # not oncoming, or its path does not cross the turn
                route = route_around(m, [a, b], before_m=80.0, after_m=40.0, rng=rng)
                if route is None:
                    continue
                out = int(m.lane_edge[o.to_lane])
                return Placement(route, {"junction_from": m.edge_ids[a], "approach": m.edge_ids[oe],
                                         "approach_lane": sumo_lane_index(m, o.from_lane),
                                         "stream_route": [m.edge_ids[oe], m.edge_ids[out]],
                                         "signalised": bool(c.tls >= 0),
                                         "stream_link": int(o.link_index) if o.tls == c.tls else -1})
        raise self.no_place(m)

    def script(self, m, route, placement, params):
        site = {**placement.site, **junction_site(m, route, placement.site["junction_from"])}
        site["trigger_s_m"] = round(max(site["junction_entry_s_m"] - STREAM_TRIGGER_M, 0.0), 2)
        site["junction_entry_s_m"] = round(site["junction_entry_s_m"], 2)
        return StreamScript(m, route, params, site)


# ---- dense merge from an ending lane ---------------------------------------------------------
@dataclass(frozen=True)
class DenseMerge(ScenarioType):
    def place(self, m, rng, params):
        pred = predecessors(m)
        cands = []
        for e in range(len(m.edge_ids)):
            lanes = [int(x) for x in m.edge_lanes[e]]
            succ = m.edge_successors.get(e, ())
            for ln in lanes:  # a lane that has no way on while its edge does: it ends
                if succ and not m.out_connections.get(ln) and any(m.out_connections.get(o) for o in lanes):
                    cands.append((e, ln))
        for i in rng.permutation(len(cands)) if cands else []:
            e, ln = cands[int(i)]
            feeders = [p for p in pred.get(e, []) if any(c.to_lane == ln for c in m.edge_connections(p, e))]
            main = [p for p in pred.get(e, []) if any(c.to_lane != ln for c in m.edge_connections(p, e))
                    and p not in feeders]
            if not feeders or not main:
                continue
            f, mp = int(feeders[int(rng.integers(len(feeders)))]), int(main[int(rng.integers(len(main)))])
            route = route_around(m, [f, e], before_m=40.0, after_m=60.0, rng=rng)
            if route is None:
                continue
            into = next(c.to_lane for c in m.edge_connections(mp, e) if c.to_lane != ln)
            lane_m = next(c.from_lane for c in m.edge_connections(mp, e) if c.to_lane == into)
            nxt = [m.edge_ids[x] for x in m.edge_successors.get(e, ())][:1]
            return Placement(route, {"edge": m.edge_ids[e], "ending_lane": m.lane_ids[ln], "approach": m.edge_ids[mp],
                                     "approach_lane": sumo_lane_index(m, lane_m),
                                     "stream_route": [m.edge_ids[mp], m.edge_ids[e]] + nxt})
        raise self.no_place(m)

    def script(self, m, route, placement, params):
        site = dict(placement.site)
        e = m.edge_index[site["edge"]]
        s0 = edge_start_s(route, m, site["edge"])
        site["goal_s_m"] = round(s0 + float(m.edge_length_m[e]) + 5.0, 2)
        site["trigger_s_m"] = round(max(s0 - MERGE_TRIGGER_M, 0.0), 2)  # the target lane is full when the ego arrives
        return StreamScript(m, route, params, site)


LANE_CLOSURE = LaneClosure("lane-closure", "a work zone with traffic cones closes the ego's lane; SUMO's drivers merge out",
                           (Param("start_m", 40.0, 80.0, "m", "from the edge's start to the first cone"),
                            Param("length_m", 30.0, 60.0, "m", "length of the closed stretch"),
                            Param("spacing_m", 3.0, 5.0, "m", "distance between cones")),
                           time_limit_s=40.0, needs="an edge with at least 2 lanes and room for the work zone (>= 100 m)")
JAYWALKER = Jaywalker("jaywalking-pedestrian", "a pedestrian crosses the ego's path mid-block, away from any crossing",
                      (Param("speed_mps", 1.0, 2.0, "m/s", "walking speed"),
                       Param("tta_s", 2.5, 4.0, "s", "the ego's time to the crossing point when the pedestrian starts"),
                       Param("from_left", 0.0, 1.0, "", ">= 0.5: from the left side of the road")),
                      time_limit_s=30.0, needs="an edge of >= 100 m")
UNPROTECTED_LEFT = UnprotectedLeft("unprotected-left", "a left turn across a dense oncoming stream",
                                   (Param("headway_s", 2.5, 3.5, "s", "time between oncoming vehicles in the platoon"),
                                    Param("n_vehicles", 3.0, 5.0, "", "platoon size (rounded): after it the gap opens"),
                                    Param("speed_mps", 9.0, 13.0, "m/s", "their insertion speed")),
                                   time_limit_s=40.0, needs="a left turn with an oncoming straight approach of >= 60 m")
DENSE_MERGE = DenseMerge("dense-merge", "merge from an ending lane into near-capacity traffic",
                         (Param("headway_s", 1.3, 2.0, "s", "time between mainline vehicles in the target lane"),
                          Param("speed_mps", 18.0, 26.0, "m/s", "their insertion speed")),
                         time_limit_s=40.0, needs="a lane that ends (no way on) beside a lane fed by another approach")
