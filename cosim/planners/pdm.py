"""PDM-Closed (planner-notes §5, navsim-metrics §7): 15 IDM proposals, LQR-simulated, NAVSIM-scored.

3 paths (route centre line and ±1 m) × 5 target speeds (0.2…1.0 × speed limit); agents forecast at
constant velocity; red on-route connectors are obstacles; the best v2 `pdm_score` wins. When every
proposal scores 0 it brakes at the comfort limit along the centre line (its emergency brake).
"""

from __future__ import annotations

import numpy as np

from cosim.scoring.executed import score_executed, score_executed_many, selection_score
from cosim.scoring.layers import scoring_map
from cosim.map.netmap import MapData
from cosim.map.route import Route
from cosim.planners.idm_policy import IDMConfig, idm_proposals, idm_proposals_many
from cosim.scoring.config import ScorerConfig
from cosim.types import Observation, Plan

LATERAL_OFFSETS_M = (-1.0, 0.0, 1.0)
SPEED_FRACTIONS = (0.2, 0.4, 0.6, 0.8, 1.0)
EMERGENCY_DECEL_MPS2 = 4.0  # inside NAVSIM's -4.05 m/s² comfort bound
PLAN_DT_S = 0.5
PLAN_STEPS = 60  # 6 s of plan at 0.1 s, the first 4 s scored


class PDMClosedPlanner:
    name = "pdm"
    controls_ego = True

    def __init__(self, idm: IDMConfig = IDMConfig(), scorer: ScorerConfig = ScorerConfig(),
                 plan_steps: int = PLAN_STEPS):
        self.idm, self.scorer, self.plan_steps = idm, scorer, plan_steps
        self.last_scores: dict | None = None

    def reset(self, m: MapData, route: Route, seed: int) -> None:
        self.m, self.route = m, route
        self.layers = scoring_map(m, route)

    def _proposals(self, obs: Observation) -> np.ndarray:
        return idm_proposals(self.route, obs, obs.route_progress_m, np.array(LATERAL_OFFSETS_M), np.array(SPEED_FRACTIONS),
                             steps=self.plan_steps, dt_s=0.1, cfg=self.idm)  # (15, steps + 1, 3)

    def plan(self, obs: Observation) -> Plan:
        props = self._proposals(obs)
        n = self.scorer.n_samples
        # score what will be executed: the plan as output (0.5 s poses) tracked from the real ego state,
        # not the 0.1 s proposal, whose 0.5 s chords cut the inside of curves once output
        scores = score_executed(obs, props[:, 5:n:5], self.layers, self.m.num_lanes, self.scorer)
        return self._choose(obs, props, scores)

    def plan_many(self, observations: list[Observation]) -> list[Plan]:
        """plan() for many independent observations (a finished rollout's frames: the EP reference),
        with every proposal tracked in one call and the map flags in one pass; identical plans."""
        if not observations:
            return []
        props = idm_proposals_many(self.route, observations, [o.route_progress_m for o in observations],
                                   np.array(LATERAL_OFFSETS_M), np.array(SPEED_FRACTIONS), steps=self.plan_steps,
                                   dt_s=0.1, cfg=self.idm)  # (F, 15, steps + 1, 3): one time loop for all frames
        n = self.scorer.n_samples
        scores = score_executed_many(observations, props[:, :, 5:n:5], self.layers,
                                     self.m.num_lanes, self.scorer)
        return [self._choose(o, p, sc) for o, p, sc in zip(observations, props, scores)]

    def _choose(self, obs: Observation, props: np.ndarray, scores: dict) -> Plan:
        rank = selection_score(scores, self.scorer)
        best = int(np.argmax(rank))
        self.last_scores = {k: v[best] for k, v in scores.items()}
        if rank[best] <= 0.0:
            poses = self._brake(obs)
        else:
            poses = props[best, 5::5]
        cands = props[:, 5::5]
        return Plan(poses, PLAN_DT_S, candidates=cands, info={"pdm_score": float(scores["pdm_score_v2"][best])})

    def _brake(self, obs: Observation) -> np.ndarray:
        v0 = max(float(obs.ego_state[3]), 0.0)
        t = PLAN_DT_S * np.arange(1, self.plan_steps // 5 + 1)
        t_stop = v0 / EMERGENCY_DECEL_MPS2
        tc = np.minimum(t, t_stop)
        ds = v0 * tc - 0.5 * EMERGENCY_DECEL_MPS2 * tc ** 2
        s0, lat = self.route.centerline.project(obs.ego_state[:2])
        poses, nrm = self.route.centerline.interpolate_with_normals(s0 + ds)
        poses[:, :2] += lat * nrm  # brake in place laterally, no swerve
        return poses
