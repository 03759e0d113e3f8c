"""Scenario inputs: the routes file (validated against the net) or seeded generated traffic, and the ego route.

Uses sumolib and SUMO's randomTrips tool; never libsumo.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from cosim.errors import InputError
from cosim.inputs import parse_xml
from cosim.map.netmap import MapData
from cosim.random_trips import copy_generated, finish, random_trips

EGO_ROUTE_ID = "ego"

# Background driver mix for generated traffic: overriding DEFAULT_VEHTYPE gives every random trip one
# of these types. Impatient drivers accept smaller gaps and keep shorter headways.
_VTYPES_XML = """<additional>
  <vTypeDistribution id="DEFAULT_VEHTYPE">
    <vType id="car" vClass="passenger" probability="0.78" lcDuration="3"/>
    <vType id="impatient" vClass="passenger" probability="0.12" impatience="1.0" tau="0.6" speedFactor="1.2"
           lcAssertive="2.0" lcSpeedGain="2.0" jmIgnoreFoeProb="0" color="255,160,0"/>
    <vType id="truck" vClass="truck" probability="0.10" length="10.0" width="2.5" maxSpeed="25" accel="1.0" decel="3.5"/>
  </vTypeDistribution>
</additional>
"""


@dataclass(frozen=True)
class Scenario:
    route_files: tuple[str, ...]
    additional_files: tuple[str, ...]
    ego_route: tuple[str, ...]
    generated: bool


def read_routes(path: str, m: MapData, vehicle_ids: set | None = None) -> tuple[str, ...] | None:
    """Validate a .rou.xml (or .rou.xml.gz) against the net; return the ego route's edges (route id 'ego') if it
    has one. vehicle_ids: filled with the ids of its vehicles and trips, and `flow:ID` for each flow."""
    root = parse_xml(path, "routes")  # gzipped or plain, detected by content as SUMO does
    if root.tag not in ("routes", "additional"):
        raise InputError(f"{path} is not a SUMO routes file (root element <{root.tag}>)")
    ego = None
    for el in root.iter():
        names: list[str] = []
        if el.tag == "route" and el.get("edges"):
            names = el.get("edges").split()
        elif el.tag in ("trip", "flow") or el.tag in ("walk", "personTrip", "ride"):
            names = [el.get(a) for a in ("from", "to") if el.get(a)] + (el.get("via") or "").split()
            if el.get("edges"):
                names += el.get("edges").split()
        bad = [n for n in names if n not in m.all_edge_ids]
        if bad:
            raise InputError(f"routes file {path} names edge '{bad[0]}' that the network lacks")
        if el.tag == "route" and el.get("id") == EGO_ROUTE_ID:
            ego = tuple(names)
        if vehicle_ids is not None and el.get("id") and el.tag in ("vehicle", "trip", "flow"):
            vehicle_ids.add(f"flow:{el.get('id')}" if el.tag == "flow" else el.get("id"))
    return ego


def check_in_demand(vid: str, ids: set, files) -> None:
    """The vehicle --ego-id names must be one of the demand's vehicles, trips or flow members (flowID.N)."""
    flow, dot, n = vid.rpartition(".")
    if vid not in ids and not (dot and n.isdigit() and f"flow:{flow}" in ids):
        names = ", ".join(os.path.basename(f) for f in files) or "no routes file"
        raise InputError(f"--ego-id {vid}: no vehicle, trip or flow member of that id in the demand ({names})")


def generate_traffic(net_path: str, out_dir: str, seed: int, seconds: float, density_per_km_h: float = 60.0) -> str:
    """Seeded background trips with SUMO's randomTrips (cosim.random_trips); returns the trips file path."""
    return finish(random_trips(net_path, out_dir, seed, seconds, density_per_km_h), net_path, out_dir)


def write_vtypes(out_dir: str) -> str:
    path = os.path.join(out_dir, "generated.vtypes.xml")
    with open(path, "w") as f:
        f.write(_VTYPES_XML)
    return path


def pick_ego_route(m: MapData, seed: int, target_length_m: float, tries: int = 60) -> tuple[str, ...]:
    """A seeded ego route that crosses at least one junction, as close to target_length_m as the net allows."""
    rng = np.random.default_rng(seed)
    E = len(m.edge_ids)
    # a long enough first edge: the ego enters a few metres in with its whole box on that edge
    starts = [e for e in range(E) if m.edge_successors.get(e) and m.edge_length_m[e] >= 40.0]
    starts = starts or [e for e in range(E) if m.edge_successors.get(e)]
    if not starts:
        raise InputError(f"network {m.path} has no pair of connected drivable edges for an ego route")
    best, best_cost = None, np.inf
    for _ in range(tries):
        path = [int(rng.choice(starts))]
        length = float(m.edge_length_m[path[0]])
        visited = {path[0]}
        while length < target_length_m or len(path) < 2:  # seeded random walk without revisits
            nxt = [e for e in m.edge_successors.get(path[-1], ()) if e not in visited
                   and any(c.direction != "t" for c in m.edge_connections(path[-1], e))]  # no U-turns
            if not nxt:
                break
            e = int(nxt[rng.integers(len(nxt))])
            path.append(e)
            visited.add(e)
            length += float(m.edge_length_m[e])
        if len(path) < 2:
            continue
        cost = abs(length - target_length_m)
        if cost < best_cost:
            best, best_cost = path, cost
    if best is None:
        raise InputError(f"network {m.path}: no ego route crossing a junction could be found")
    return tuple(m.edge_ids[e] for e in best)


def prepare_scenario(m: MapData, routes_path: str | tuple[str, ...] | None, out_dir: str, seed: int, seconds: float,
                     ego_id: str | None = None, generated_in=None) -> Scenario:
    """routes_path: one routes file, several (a SUMO config's route-files; the first <route id="ego"> wins) or None
    (generated traffic). ego_id: the ego takes over this vehicle of the demand, so its route is the world's to
    find (the Scenario's ego_route stays empty here). generated_in: a callable giving the folder where the same
    traffic (net, seed, seconds) is generated already (it may wait for it), or None (cosim.random_trips: `cosim sim`
    starts randomTrips before its imports); its files are copied instead of running randomTrips again."""
    files = (routes_path,) if isinstance(routes_path, str) else tuple(routes_path or ())
    ids: set | None = set() if ego_id else None
    if files:
        egos = [read_routes(f, m, ids) for f in files]
        ego = next((e for e in egos if e is not None), None)
        if ego_id:
            check_in_demand(ego_id, ids, files)
            ego = ()
        elif ego is None:
            ego = pick_ego_route(m, seed, target_length_m=12.0 * seconds)
        return Scenario(files, (), ego, generated=False)
    src = generated_in() if generated_in is not None else None  # InputError: randomTrips failed there
    trips = copy_generated(src, out_dir) if src else generate_traffic(m.path, out_dir, seed, seconds)
    vtypes = write_vtypes(out_dir)
    if ego_id:
        read_routes(trips, m, ids)
        check_in_demand(ego_id, ids, (trips,))
    ego = () if ego_id else pick_ego_route(m, seed, target_length_m=12.0 * seconds)
    return Scenario((trips,), (vtypes,), ego, generated=True)
