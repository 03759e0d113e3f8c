"""What every scripted scenario shares: parameters drawn per seed, a place on the net, the ego route
through it, the commands a script sends to the world, and what the script sees each step.

A scenario type is pure: it reads the map (cosim.map, no libsumo), picks a place and an ego route,
and builds a :class:`Script`. Each simulation step the world hands the script a :class:`View` and
executes the :class:`Command` objects it returns (cosim/world.py is the only libsumo module).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from cosim.errors import InputError
from cosim.map.netmap import MapData
from cosim.map.route import Route


class NoPlace(InputError):
    """The network has no place where this scenario type can happen."""


@dataclass(frozen=True)
class Param:
    """A parameter drawn uniformly from [lo, hi] per seed (or fixed with TYPE:name=value)."""

    name: str
    lo: float
    hi: float
    unit: str
    doc: str


@dataclass(frozen=True)
class Placement:
    """Where the scenario happens: the ego route and the type's own site facts (JSON-able)."""

    ego_route: tuple[str, ...]
    site: dict


# ---- commands (pure data; the world executes them) ------------------------------------------------
@dataclass(frozen=True)
class AddVehicle:
    vid: str
    route_edges: tuple[str, ...]
    lane: int  # SUMO lane index on the first edge
    pos_m: float  # along that lane
    speed_mps: float
    length_m: float = 4.6
    width_m: float = 1.9
    speed_mode: int | None = None  # SUMO speed mode (0: no safety checks at all)
    lane_change_mode: int | None = None  # SUMO lane-change mode (0: only what a script asks)


@dataclass(frozen=True)
class SetSpeed:
    vid: str
    speed_mps: float  # -1: back to SUMO's own driver


@dataclass(frozen=True)
class ChangeLane:
    vid: str
    lane: int
    duration_s: float


@dataclass(frozen=True)
class CloseLane:
    lane_id: str  # SUMO's drivers may no longer use it (they merge out); the ego still may


@dataclass(frozen=True)
class SwitchLight:
    """Start afresh (for its whole duration, or hold_s) the first phase of a light's running program in which `link`
    shows a letter of `states` (tried in order: "gG" prefers a permissive green) and, where
    other_link >= 0, other_link one of `other_states`. No qualifying phase: the light is left alone and the
    world notes "light not switched" in the script's events."""

    tls: int  # index into MapData.tls_ids
    link: int
    states: str
    other_link: int = -1
    other_states: str = ""
    hold_s: float = 0.0  # > 0: the phase lasts this long from now instead of its own duration


@dataclass(frozen=True)
class PlaceProp:
    """An object the world reports as an agent without SUMO knowing it: a cone (static) or a
    scripted pedestrian. Re-placing an existing id moves it."""

    pid: int
    x_m: float
    y_m: float
    yaw_rad: float
    length_m: float
    width_m: float
    kind: int  # cosim.types.AgentType
    speed_mps: float = 0.0


@dataclass(frozen=True)
class RemoveProp:
    pid: int


@dataclass(frozen=True)
class View:
    """What a script sees after a step: the time, the ego and the script's own SUMO vehicles.

    actors: vid -> (x_m, y_m, speed_mps, lane_id, lane_pos_m) of the front bumper (vehicles in SUMO)."""

    time_s: float
    ego_xy_m: np.ndarray  # (2,) rear axle
    ego_yaw_rad: float
    ego_speed_mps: float
    ego_lane_id: str
    actors: dict
    tls: tuple = ()  # per MapData.tls_ids, SUMO's red-yellow-green strings


@dataclass
class Script:
    """Base of every scenario script: the ego's progress on its route, a trigger, the event log."""

    m: MapData
    route: Route
    params: dict
    site: dict
    events: list = field(default_factory=list)  # (time_s, what, details)
    triggered_at_s: float | None = None
    watch: tuple[str, ...] = ()  # SUMO vehicles whose state the view must carry

    def progress_m(self, view: View) -> float:
        return self.route.centerline.project_point(float(view.ego_xy_m[0]), float(view.ego_xy_m[1]))[0]

    def event(self, view: View, what: str, **details) -> None:
        self.note(view.time_s, what, **details)

    def note(self, time_s: float, what: str, **details) -> None:
        """An event at time_s (the world notes what became of a command here)."""
        self.events.append({"time_s": round(float(time_s), 2), "what": what, **details})

    def step(self, view: View) -> list:
        """Commands for the world after this step (override)."""
        return []

    def record(self) -> dict:
        return {"params": self.params, "site": self.site, "events": self.events, "triggered_at_s": self.triggered_at_s}


@dataclass(frozen=True)
class ScenarioType:
    """A catalogue entry: name, what it tests, its parameters, time limit and placement on a net."""

    name: str
    summary: str
    params: tuple[Param, ...]
    time_limit_s: float  # from the trigger: the situation must be resolved by then
    needs: str  # what the net must have (the one-line error when it has none)

    def draw(self, rng: np.random.Generator, overrides: dict) -> dict:
        known = {p.name for p in self.params}
        bad = sorted(set(overrides) - known)
        if bad:
            raise InputError(f"scenario {self.name} has no parameter '{bad[0]}' (it has: {', '.join(sorted(known))})")
        out = {}
        for p in self.params:
            v = float(rng.uniform(p.lo, p.hi))
            out[p.name] = float(overrides[p.name]) if p.name in overrides else round(v, 3)
        return out

    def place(self, m: MapData, rng: np.random.Generator, params: dict) -> Placement:  # override
        raise NotImplementedError

    def script(self, m: MapData, route: Route, placement: Placement, params: dict) -> Script:  # override
        raise NotImplementedError

    def no_place(self, m: MapData) -> NoPlace:
        return NoPlace(f"network {m.path} has no place for a {self.name} scenario (it needs {self.needs})")


# ---- placement helpers -----------------------------------------------------------------------------
def predecessors(m: MapData) -> dict[int, list[int]]:
    pred: dict[int, list[int]] = {}
    for a, succ in m.edge_successors.items():
        for b in succ:
            pred.setdefault(b, []).append(a)
    return pred


def _no_uturn(m: MapData, a: int, b: int) -> bool:
    return any(c.direction != "t" for c in m.edge_connections(a, b))


def route_around(m: MapData, core: list[int], before_m: float, after_m: float,
                 rng: np.random.Generator) -> tuple[str, ...] | None:
    """An ego route through the `core` edges with at least before_m of road before the core's first
    edge (so the ego is up to speed) and after_m after it; seeded choices, no U-turns, no revisits."""
    pred = predecessors(m)
    path = list(core)
    # the ego can start on a long first edge itself (it is inserted a few metres in)
    length = before_m if m.edge_length_m[core[0]] >= before_m + 60.0 else 0.0
    while length < before_m:
        opts = [e for e in pred.get(path[0], []) if e not in path and _no_uturn(m, e, path[0])]
        if not opts:
            break
        e = int(opts[rng.integers(len(opts))])
        path.insert(0, e)
        length += float(m.edge_length_m[e])
    if length < before_m and m.edge_length_m[core[0]] < before_m + 20.0:
        return None
    length = 0.0
    while length < after_m:
        opts = [e for e in m.edge_successors.get(path[-1], ()) if e not in path and _no_uturn(m, path[-1], e)]
        if not opts:
            break
        straight = [e for e in opts if any(c.direction == "s" for c in m.edge_connections(path[-1], e))]
        e = int((straight or opts)[rng.integers(len(straight or opts))])
        path.append(e)
        length += float(m.edge_length_m[e])
    return tuple(m.edge_ids[e] for e in path)


def edge_start_s(route: Route, m: MapData, edge_id: str) -> float:
    """Arc length on the route's centre line where the route enters edge_id."""
    e = m.edge_index[edge_id]
    for ln, s in zip(route.lane_sequence, route.lane_s_m):
        if m.lane_edge[ln] == e:
            return float(s)
    raise KeyError(edge_id)


def lane_point(m: MapData, lane: int, pos_m: float) -> tuple[np.ndarray, float]:
    """(x, y) and heading of the lane's centre line at pos_m."""
    pl = m.lane_centers[lane]
    p = pl.interpolate(np.array([min(max(pos_m, 0.0), pl.length_m)]))[0]
    return p[:2], float(p[2])


def sumo_lane_index(m: MapData, lane: int) -> int:
    """SUMO's index of a lane on its edge (sidewalks and bike lanes count there, not in MapData.edge_lanes)."""
    return int(m.lane_ids[lane].rsplit("_", 1)[1])
