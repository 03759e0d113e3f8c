"""Scenario types driven by other vehicles: cut-in, hard-braking lead, stalled vehicle, red-light runner."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.map.netmap import MapData
from cosim.map.route import Route
from cosim.scenarios.base import (AddVehicle, ChangeLane, NoPlace, Param, Placement, ScenarioType, Script, SetSpeed,
                                  SwitchLight, View, edge_start_s, route_around, sumo_lane_index)
from cosim.vehicle import PACIFICA

DT_S = 0.1
APPROACH_M = 150.0  # a stalled vehicle appears when the ego is this far from it (beyond the 80 m observation)
SWITCH_LEAD_S = 3.0  # a red-light runner's junction turns green for the ego this long before the runner appears
GREEN_HOLD_S = 20.0  # ... for this long (a short protected-left phase must not end while the ego gives way)


def long_edges(m: MapData, min_len_m: float, min_lanes: int = 1) -> list[int]:
    return [e for e in range(len(m.edge_ids)) if m.edge_length_m[e] >= min_len_m and len(m.edge_lanes[e]) >= min_lanes
            and m.edge_successors.get(e)]


def _place_on_edge(t: ScenarioType, m: MapData, rng, min_len_m: float, min_lanes: int) -> Placement:
    edges = long_edges(m, min_len_m, min_lanes)
    for e in rng.permutation(edges) if edges else []:
        route = route_around(m, [int(e)], before_m=60.0, after_m=120.0, rng=rng)
        if route is not None:
            return Placement(route, {"edge": m.edge_ids[int(e)]})
    raise t.no_place(m)


def lane_pos(m: MapData, lane_id: str, xy: np.ndarray) -> float:
    return float(m.lane_centers[m.lane_index[lane_id]].project(xy)[0])


def ego_front_pos(m: MapData, view: View) -> float:
    """The ego's front bumper along its current lane."""
    front = view.ego_xy_m + PACIFICA.front_length_m * np.array([np.cos(view.ego_yaw_rad), np.sin(view.ego_yaw_rad)])
    return lane_pos(m, view.ego_lane_id, front)


# ---- cut-in -------------------------------------------------------------------------------------
@dataclass
class CutInScript(Script):
    """Insert a cutter in the adjacent lane, hold it at ego speed + rel_speed, and start its lane
    change when the gap at the change's midpoint (where SUMO moves it into the ego's lane) will be
    gap_m: robust to a delayed insertion or to the ego changing speed."""

    vid: str = "scn_cutin"
    changing: bool = False
    done: bool = False

    def _gap(self, view: View, a) -> float:
        return float(a[4] - 4.6 - ego_front_pos(self.m, view))

    def step(self, view: View) -> list:
        edge = self.site["edge"]
        lane = view.ego_lane_id
        rel, gap_m, dur = self.params["rel_speed_mps"], self.params["gap_m"], self.params["change_s"]
        if self.triggered_at_s is None:
            if not lane or lane.rsplit("_", 1)[0] != edge:
                return []
            e = self.m.edge_index[edge]
            idx = int(lane.rsplit("_", 1)[1])
            drivable = [sumo_lane_index(self.m, ln) for ln in self.m.edge_lanes[e]]
            pos = ego_front_pos(self.m, view)
            if pos < 15.0 or pos > self.m.edge_length_m[e] - 120.0 or view.ego_speed_mps < 3.0 or idx not in drivable:
                return []
            k = drivable.index(idx)  # from the left where there is a lane to the left
            side = drivable[k + 1] if k + 1 < len(drivable) else drivable[k - 1]
            self.triggered_at_s = view.time_s
            self.site.update(ego_lane=idx, cutter_lane=side)
            v = max(view.ego_speed_mps + rel, 2.0)
            # slower than the ego: start further ahead and let the gap close; faster: start beside it
            start = pos + 4.6 + (gap_m + 12.0 if rel < 0 else max(gap_m - 10.0, 0.0))
            rest = self.route.edge_ids[self.route.edge_ids.index(edge):]
            self.event(view, "cutter inserted", lane=side, pos_m=round(start, 2), speed_mps=round(v, 2))
            self.watch = (self.vid,)
            return [AddVehicle(self.vid, tuple(rest), side, start, v, speed_mode=0, lane_change_mode=0), SetSpeed(self.vid, v)]
        a = view.actors.get(self.vid)
        if a is None or self.done:
            return []
        v = max(view.ego_speed_mps + rel, 2.0)
        if self.changing:
            if a[3] == lane and a[3]:
                self.done = True
                self.event(view, "cutter in the ego's lane", gap_m=round(self._gap(view, a), 2))
                return [SetSpeed(self.vid, -1.0)]
            return [SetSpeed(self.vid, v)]
        at_mid = self._gap(view, a) + (v - view.ego_speed_mps) * 0.5 * dur  # the gap when it crosses over
        late = view.time_s - self.triggered_at_s > 15.0
        if late or (rel < 0 and at_mid <= gap_m) or (rel >= 0 and at_mid >= gap_m):
            self.changing = True
            self.event(view, "cutter changes lanes", gap_m=round(self._gap(view, a), 2))
            return [SetSpeed(self.vid, v), ChangeLane(self.vid, self.site["ego_lane"], dur)]
        return [SetSpeed(self.vid, v)]


@dataclass(frozen=True)
class CutIn(ScenarioType):
    def place(self, m, rng, params):
        return _place_on_edge(self, m, rng, 180.0, 2)

    def script(self, m, route, placement, params):
        return CutInScript(m, route, params, dict(placement.site))


# ---- hard-braking lead --------------------------------------------------------------------------
@dataclass
class BrakingLeadScript(Script):
    vid: str = "scn_lead"
    v_mps: float = 0.0
    stopped_at_s: float | None = None
    released: bool = False

    def step(self, view: View) -> list:
        edge = self.site["edge"]
        if self.triggered_at_s is None:
            lane = view.ego_lane_id
            if not lane or lane.rsplit("_", 1)[0] != edge or view.ego_speed_mps < 3.0:
                return []
            pos = ego_front_pos(self.m, view)
            if pos < 10.0:
                return []
            self.triggered_at_s = view.time_s
            self.v_mps = view.ego_speed_mps
            start = pos + self.params["gap_m"] + 4.6
            rest = self.route.edge_ids[self.route.edge_ids.index(edge):]
            idx = int(lane.rsplit("_", 1)[1])
            self.site.update(ego_lane=idx)
            self.event(view, "lead inserted", pos_m=round(start, 2), speed_mps=round(self.v_mps, 2))
            self.watch = (self.vid,)
            return [AddVehicle(self.vid, tuple(rest), idx, start, self.v_mps, speed_mode=0, lane_change_mode=0),
                    SetSpeed(self.vid, self.v_mps)]
        if self.vid not in view.actors or self.released:
            return []
        t = view.time_s - self.triggered_at_s
        if t < self.params["brake_after_s"]:
            return [SetSpeed(self.vid, self.v_mps)]
        if self.stopped_at_s is None:
            if not any(e["what"] == "lead brakes" for e in self.events):
                self.event(view, "lead brakes", decel_mps2=self.params["decel_mps2"])
            self.v_mps = max(self.v_mps - self.params["decel_mps2"] * DT_S, 0.0)
            if self.v_mps == 0.0:
                self.stopped_at_s = view.time_s
                self.event(view, "lead stopped", pos_m=round(float(view.actors[self.vid][4]), 2))
            return [SetSpeed(self.vid, self.v_mps)]
        if view.time_s - self.stopped_at_s >= self.params["standstill_s"]:
            self.released = True
            self.event(view, "lead drives on")
            return [SetSpeed(self.vid, -1.0)]
        return [SetSpeed(self.vid, 0.0)]


@dataclass(frozen=True)
class BrakingLead(ScenarioType):
    def place(self, m, rng, params):
        return _place_on_edge(self, m, rng, 200.0, 1)

    def script(self, m, route, placement, params):
        return BrakingLeadScript(m, route, params, dict(placement.site))


# ---- stalled vehicle ----------------------------------------------------------------------------
@dataclass
class StalledScript(Script):
    vid: str = "scn_stalled"

    def step(self, view: View) -> list:
        if self.triggered_at_s is not None:
            return [SetSpeed(self.vid, 0.0)] if self.vid in view.actors else []
        if self.progress_m(view) < self.site["route_s_m"] - APPROACH_M:
            return []  # it breaks down where the ego will find it, not before the ego is near
        edge, idx, pos = self.site["edge"], self.site["lane"], self.site["pos_m"]
        self.triggered_at_s = view.time_s
        self.event(view, "stalled vehicle placed", lane=idx, pos_m=pos)
        self.watch = (self.vid,)
        return [AddVehicle(self.vid, (edge,), idx, pos, 0.0, speed_mode=0, lane_change_mode=0), SetSpeed(self.vid, 0.0)]


@dataclass(frozen=True)
class Stalled(ScenarioType):
    def place(self, m, rng, params):
        try:  # where the ego can pass it in a free adjacent lane, if the net has one
            return _place_on_edge(self, m, rng, 150.0, 2)
        except NoPlace:
            return _place_on_edge(self, m, rng, 150.0, 1)

    def script(self, m, route, placement, params):
        site = dict(placement.site)
        e = m.edge_index[site["edge"]]
        lane = next(ln for ln in route.lane_sequence if m.lane_edge[ln] == e)
        pos = min(params["pos_frac"] * m.edge_length_m[e], m.edge_length_m[e] - 15.0)
        site.update(lane=sumo_lane_index(m, lane), pos_m=round(float(pos), 2),
                    route_s_m=round(edge_start_s(route, m, site["edge"]) + float(pos), 2))
        return StalledScript(m, route, params, site)


# ---- red-light runner ---------------------------------------------------------------------------
def _crosses(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether polylines a (N, 2) and b (M, 2) intersect (segment pairs, vectorised)."""
    p, r = a[:-1, None], (a[1:] - a[:-1])[:, None]
    q, s = b[None, :-1], (b[1:] - b[:-1])[None]
    den = r[..., 0] * s[..., 1] - r[..., 1] * s[..., 0]
    qp = q - p
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (qp[..., 0] * s[..., 1] - qp[..., 1] * s[..., 0]) / den
        u = (qp[..., 0] * r[..., 1] - qp[..., 1] * r[..., 0]) / den
    return bool(np.any((np.abs(den) > 1e-12) & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1)))


def crossing_connections(m: MapData, conn, min_approach_m: float):
    """Connections of other incoming edges whose junction path crosses `conn`'s."""
    mine = np.vstack([m.lane_centers[v].points[:, :2] for v in conn.via]) if conn.via else None
    if mine is None:
        return []
    from_edge = m.lane_edge[conn.from_lane]
    out = []
    for c in m.connections:
        e = m.lane_edge[c.from_lane]
        if e == from_edge or not c.via or c.direction == "t" or m.edge_length_m[e] < min_approach_m:
            continue
        if m.lane_edge[c.to_lane] == m.lane_edge[conn.to_lane]:
            continue  # merging into the same edge is not crossing
        theirs = np.vstack([m.lane_centers[v].points[:, :2] for v in c.via])
        if np.linalg.norm(theirs[0] - mine[0]) < 60.0 and _crosses(mine, theirs):
            out.append(c)
    return out


def junction_site(m: MapData, route: Route, junction_from: str) -> dict:
    """Where the route crosses the junction it enters from edge `junction_from`: the arc length of its entry,
    a goal 5 m past its exit, and the light (index into MapData.tls_ids; -1: none) and link of the ego's
    connection there (the lane the ego turns from decides its light)."""
    k = list(route.edge_ids).index(junction_from)
    conn = route_connection(m, route, k)
    tls, link = (int(conn.tls), int(conn.link_index)) if conn is not None and conn.tls >= 0 else (-1, -1)
    return {"junction_entry_s_m": float(route.junction_s_m[k, 0]), "goal_s_m": round(float(route.junction_s_m[k, 1]) + 5.0, 2),
            "tls": tls, "link": link}


def route_connection(m: MapData, route: Route, k: int):
    """The Connection the route's centre line takes at its k-th junction."""
    seq = route.lane_sequence
    for i in range(len(seq) - 1):
        if m.lane_is_connector[seq[i + 1]] and not m.lane_is_connector[seq[i]]:
            k -= 1
            if k < 0:
                return next((c for c in m.out_connections.get(seq[i], ()) if c.via and c.via[0] == seq[i + 1]), None)
    return None


@dataclass
class RedLightScript(Script):
    vid: str = "scn_runner"
    released: bool = False
    entered: bool = False
    switched: bool = False

    def step(self, view: View) -> list:
        if self.triggered_at_s is not None:
            a = view.actors.get(self.vid)
            if a is not None and not self.entered and a[3].startswith(":"):
                self.entered = True
                self.event(view, "runner enters the junction",
                           runner_light=view.tls[self.site["runner_tls"]][self.site["runner_link"]])
            if a is not None and not self.released and a[3] and not a[3].startswith(":") \
                    and a[3].rsplit("_", 1)[0] != self.site["approach"]:
                self.released = True
                return [SetSpeed(self.vid, -1.0)]
            return [] if self.released or a is None else [SetSpeed(self.vid, self.params["speed_mps"])]
        s = self.progress_m(view)
        entry = self.site["junction_entry_s_m"]
        tta = (entry - s) / max(view.ego_speed_mps, 3.0)
        green = view.tls and view.tls[self.site["tls"]][self.site["link"]] in "Gg"
        if not self.switched and tta <= self.params["tta_s"] + SWITCH_LEAD_S and entry - s > 0.5:
            self.switched = True  # the ego meets a fresh green (the runner's light red), whatever the cycle
            self.event(view, "ego's light switched to green")
            return [SwitchLight(self.site["tls"], self.site["link"], "Gg", self.site["runner_link"], "r", hold_s=GREEN_HOLD_S)]
        if not green or tta > self.params["tta_s"] or entry - s < 0.5:
            return []  # (an ego waiting at the stop line triggers it when its light turns green)
        self.triggered_at_s = view.time_s
        v = self.params["speed_mps"]
        L = self.m.edge_length_m[self.m.edge_index[self.site["approach"]]]
        pos = max(L - v * (tta + 0.8), 1.0)  # it reaches the conflict ~when the ego does
        self.event(view, "runner inserted", pos_m=round(float(pos), 2), speed_mps=v,
                   runner_light=view.tls[self.site["runner_tls"]][self.site["runner_link"]])
        self.watch = (self.vid,)
        return [AddVehicle(self.vid, (self.site["approach"], self.site["exit"]), self.site["approach_lane"], pos, v,
                           speed_mode=6, lane_change_mode=0), SetSpeed(self.vid, v)]


@dataclass(frozen=True)
class RedLightRunner(ScenarioType):
    def place(self, m, rng, params):
        signalised = [c for c in m.connections if c.tls >= 0 and c.direction in "sSlLrR" and c.via]
        for i in rng.permutation(len(signalised)) if signalised else []:
            c = signalised[int(i)]
            foes = [f for f in crossing_connections(m, c, 70.0) if f.tls == c.tls]
            if not foes:
                continue
            ego_from, ego_to = int(m.lane_edge[c.from_lane]), int(m.lane_edge[c.to_lane])
            route = route_around(m, [ego_from, ego_to], before_m=80.0, after_m=60.0, rng=rng)
            if route is None:
                continue
            f = foes[int(rng.integers(len(foes)))]
            fe = int(m.lane_edge[f.from_lane])
            return Placement(route, {"junction_from": m.edge_ids[ego_from], "junction_to": m.edge_ids[ego_to],
                                     "approach": m.edge_ids[fe], "exit": m.edge_ids[int(m.lane_edge[f.to_lane])],
                                     "approach_lane": sumo_lane_index(m, f.from_lane),
                                     "runner_tls": int(f.tls), "runner_link": int(f.link_index)})
        raise self.no_place(m)

    def script(self, m, route, placement, params):
        site = {**placement.site, **junction_site(m, route, placement.site["junction_from"])}
        return RedLightScript(m, route, params, site)


CUT_IN = CutIn("cut-in", "a vehicle from an adjacent lane changes in front of the ego with a small gap",
               (Param("gap_m", 6.0, 15.0, "m", "gap between the ego's front and the cutter's rear once it is in the lane"),
                Param("rel_speed_mps", -3.0, 1.0, "m/s", "cutter speed minus ego speed"),
                Param("change_s", 1.5, 2.5, "s", "duration of the cutter's lane change")),
               time_limit_s=20.0, needs="an edge of >= 180 m with at least 2 lanes")
HARD_BRAKE = BrakingLead("hard-braking-lead", "the vehicle ahead brakes hard to a stop, waits, then drives on",
                         (Param("decel_mps2", 5.0, 8.0, "m/s^2", "the lead's braking"),
                          Param("gap_m", 15.0, 30.0, "m", "gap ahead of the ego when the lead appears"),
                          Param("brake_after_s", 2.0, 4.0, "s", "from the lead's appearance to its braking"),
                          Param("standstill_s", 3.0, 6.0, "s", "how long it stays stopped")),
                         time_limit_s=30.0, needs="an edge of >= 200 m")
STALLED = Stalled("stalled-vehicle", "a broken-down vehicle blocks the ego's lane; stop, or pass it in a free adjacent lane",
                  (Param("pos_frac", 0.5, 0.8, "", "where on the edge it stands (fraction of the edge length)"),),
                  time_limit_s=40.0, needs="an edge of >= 150 m")
RED_LIGHT = RedLightRunner("red-light-runner", "a crossing vehicle ignores its red light at a signalised junction",
                           (Param("speed_mps", 10.0, 14.0, "m/s", "the runner's speed"),
                            Param("tta_s", 3.0, 5.0, "s", "the ego's time to the junction when the runner appears")),
                           time_limit_s=30.0, needs="a signalised junction with a crossing approach of >= 70 m")
