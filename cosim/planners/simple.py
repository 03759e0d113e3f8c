"""Baseline planners: constant velocity, lane-following IDM, and SUMO's own driver (expert)."""

from __future__ import annotations

import numpy as np

from cosim.map.netmap import MapData
from cosim.map.route import Route
from cosim.planners.idm_policy import IDMConfig, idm_proposals
from cosim.types import Observation, Plan

PLAN_DT_S = 0.5
PLAN_POSES = 16  # 8 s at 2 Hz


class ConstantVelocityPlanner:
    """Keeps the current speed and heading: the floor every planner should beat."""

    name = "cv"
    controls_ego = True

    def reset(self, m: MapData, route: Route, seed: int) -> None:
        pass

    def plan(self, obs: Observation) -> Plan:
        x, y, h, v = obs.ego_state[:4]
        t = PLAN_DT_S * np.arange(1, PLAN_POSES + 1)
        poses = np.column_stack([x + v * t * np.cos(h), y + v * t * np.sin(h), np.full_like(t, h)])
        return Plan(poses, PLAN_DT_S)


class IDMPlanner:
    """Follows the route centre line at the speed limit with IDM behind the nearest obstacle or red light."""

    name = "idm"
    controls_ego = True

    def __init__(self, cfg: IDMConfig = IDMConfig()):
        self.cfg = cfg

    def reset(self, m: MapData, route: Route, seed: int) -> None:
        self.route = route

    def plan(self, obs: Observation) -> Plan:
        steps = int(PLAN_POSES * PLAN_DT_S / 0.1)
        poses = idm_proposals(self.route, obs, obs.route_progress_m, np.array([0.0]), np.array([1.0]),
                              steps=steps, dt_s=0.1, cfg=self.cfg)[0]
        return Plan(poses[5::5], PLAN_DT_S)


class ExpertPlanner:
    """SUMO's own driver drives the ego along its route: the 'human' reference for scoring.

    It never plans; the rollout records the ego's actual future as its plan afterwards.
    """

    name = "expert"
    controls_ego = False

    def reset(self, m: MapData, route: Route, seed: int) -> None:
        pass

    def plan(self, obs: Observation) -> Plan:  # pragma: no cover - never called
        raise RuntimeError("the expert is driven by SUMO and does not plan")
