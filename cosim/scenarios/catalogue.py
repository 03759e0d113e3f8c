"""The catalogue of scripted, reactive scenarios (`cosim scenarios`, `cosim sim --scenario TYPE[:p=v,...]`),
loaded through `cosim.scenarios` on first use.

Each type finds where it can happen on any SUMO net, draws its parameters per seed from stated
ranges, routes the ego through the place and scripts the situation; SUMO's traffic then reacts.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass

import numpy as np

from cosim.errors import InputError
from cosim.map.netmap import MapData
from cosim.map.route import Route, build_route
from cosim.scenarios.base import NoPlace, Placement, ScenarioType, Script
from cosim.scenarios.road import DENSE_MERGE, JAYWALKER, LANE_CLOSURE, UNPROTECTED_LEFT
from cosim.scenarios.vehicles import CUT_IN, HARD_BRAKE, RED_LIGHT, STALLED

CATALOGUE: dict[str, ScenarioType] = {t.name: t for t in (
    CUT_IN, HARD_BRAKE, STALLED, LANE_CLOSURE, JAYWALKER, RED_LIGHT, UNPROTECTED_LEFT, DENSE_MERGE)}

__all__ = ["CATALOGUE", "NoPlace", "PreparedScenario", "describe", "parse_spec", "prepare"]


def parse_spec(spec: str) -> tuple[ScenarioType, dict]:
    """'cut-in:gap_m=8,rel_speed_mps=-2' -> (type, {name: value})."""
    name, _, rest = spec.partition(":")
    t = CATALOGUE.get(name.strip())
    if t is None:
        raise InputError(f"unknown scenario type '{name}' (known: {', '.join(CATALOGUE)}; `cosim scenarios` lists them)")
    overrides = {}
    for item in filter(None, (x.strip() for x in rest.split(","))):
        k, eq, v = item.partition("=")
        try:
            overrides[k.strip()] = float(v)
        except ValueError:
            raise InputError(f"scenario parameter '{item}' is not name=number") from None
        if not eq:
            raise InputError(f"scenario parameter '{item}' is not name=number")
    t.draw(np.random.default_rng(0), overrides)  # validates the names
    return t, overrides


def describe(t: ScenarioType) -> str:
    lines = [f"{t.name}: {t.summary}", f"  needs: {t.needs}", f"  time limit: {t.time_limit_s:.0f} s from its trigger",
             "  parameters (drawn uniformly per seed; fix one with TYPE:name=value):"]
    for p in t.params:
        lines.append(f"    {p.name:<16} [{p.lo:g}, {p.hi:g}] {p.unit:<6} {p.doc}")
    return "\n".join(lines)


@dataclass
class PreparedScenario:
    """A scenario drawn for one seed: its type, parameters, place, ego route and script."""

    type: ScenarioType
    params: dict
    placement: Placement
    route: Route
    script: Script

    def record(self) -> dict:
        return {"type": self.type.name, "time_limit_s": self.type.time_limit_s, **self.script.record()}


def prepare(spec: str, m: MapData, seed: int) -> PreparedScenario:
    """Draw parameters and a place for `spec` on `m` with `seed` (same seed, same scenario)."""
    t, overrides = parse_spec(spec)
    rng = np.random.default_rng([seed, zlib.crc32(t.name.encode())])
    params = t.draw(rng, overrides)
    placement = t.place(m, rng, params)
    route = build_route(m, list(placement.ego_route))
    return PreparedScenario(t, params, placement, route, t.script(m, route, placement, params))
