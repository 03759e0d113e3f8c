"""The Planner interface shared by the baselines and MomADv2."""

from __future__ import annotations

from typing import Protocol

from cosim.map.netmap import MapData
from cosim.map.route import Route
from cosim.types import Observation, Plan


class Planner(Protocol):
    """A planner sees one Observation per planning frame (2 Hz) and returns a Plan (world frame).

    `controls_ego` is False only for the `expert`, whose ego SUMO's own driver moves.
    `reset` is called once per rollout, before the first frame, with the static map and route.
    """

    name: str
    controls_ego: bool

    def reset(self, m: MapData, route: Route, seed: int) -> None: ...

    def plan(self, obs: Observation) -> Plan: ...
