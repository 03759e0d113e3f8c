"""One scenario run end to end (map, traffic, route, world, rollout): what `sim` and `batch` share."""

from __future__ import annotations

import os
from dataclasses import dataclass, replace

from cosim.errors import InputError
from cosim.inputs import check_files
from cosim.map import MapData, load_map
from cosim.map.route import build_route, continuation
from cosim.planners import make_planner
from cosim.rollout import RolloutConfig, run_rollout
from cosim.rollout_log import RolloutLog
from cosim.traffic import Scenario, prepare_scenario
from cosim.world import World, WorldConfig


@dataclass(frozen=True)
class ScenarioSpec:
    net: str
    routes: str | tuple[str, ...] | None = None  # one routes file, several (a SUMO config's), None: generated
    seconds: float = 60.0
    seed: int = 0
    warmup_s: float = 30.0
    scenario: str | None = None  # a scripted scenario, TYPE[:param=value,...] (cosim/scenarios)
    additional: tuple[str, ...] = ()  # SUMO additional files (traffic-light programs, vTypes, detectors, POIs)
    begin_s: float = 0.0  # SUMO's begin time; the warm-up starts here
    ego_id: str | None = None  # take over this vehicle of the demand instead of inserting an ego
    takeover_s: float | None = None  # ... not before this SUMO time

    @property
    def route_files(self) -> tuple[str, ...]:
        return (self.routes,) if isinstance(self.routes, str) else tuple(self.routes or ())


def run_scenario(spec: ScenarioSpec, planner_spec: str, out_dir: str, m: MapData | None = None,
                 observers=(), frame_hooks=(), ego_script=None, perturb=None,
                 rollout_s: float | None = None, generated_in=None) -> tuple[MapData, Scenario, RolloutLog]:
    """Run `planner_spec` on the scenario; generated traffic files go to out_dir.

    rollout_s: drive only this long (a two-stage restart); the traffic and the ego route are still
    generated for spec.seconds, so that the restart's world is the original one. generated_in: where that
    traffic is generated already (cosim.traffic.prepare_scenario)."""
    planner = make_planner(planner_spec) if isinstance(planner_spec, str) else planner_spec  # or a Planner
    m = m or load_map(spec.net)
    os.makedirs(out_dir, exist_ok=True)
    if spec.scenario and spec.ego_id:
        raise InputError("--scenario places its own ego; it cannot be combined with --ego-id")
    check_files(spec.additional, "additional")  # present and well-formed; what SUMO rejects, World names
    scenario = prepare_scenario(m, spec.route_files, out_dir, spec.seed, spec.seconds, spec.ego_id, generated_in)
    scripted = None
    if spec.scenario:
        from cosim.scenarios import prepare

        scripted = prepare(spec.scenario, m, spec.seed)
        scenario = replace(scenario, ego_route=scripted.placement.ego_route)
    route = None if spec.ego_id else build_route(m, list(scenario.ego_route))
    world = World(WorldConfig(spec.net, scenario.route_files, scenario.additional_files + tuple(spec.additional),
                              seed=spec.seed, warmup_s=spec.warmup_s, begin_s=spec.begin_s,
                              controlled_ego=planner.controls_ego), m.tls_ids,
                  continuation=lambda e: continuation(m, e))
    world.script = scripted.script if scripted else None
    world.start()
    try:
        if spec.ego_id:  # the ego route is what remains of that vehicle's route when the ego takes it over
            scenario = replace(scenario, ego_route=world.take_over(spec.ego_id, spec.takeover_s))
            route = build_route(m, list(scenario.ego_route))
        log = run_rollout(world, m, route, planner, spec.seed, RolloutConfig(seconds=spec.seconds if rollout_s is None else rollout_s),
                          observers, frame_hooks, ego_script, perturb)
        if scripted is not None:
            names = world.agent_names()
            log.scenario = {**scripted.record(), "actor_uids": {v: k for k, v in names.items() if v.startswith("scn_")}}
    finally:
        world.close()
    return m, scenario, log
