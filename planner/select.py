"""Rule-based selection among the learned candidates (PLUTO's post-processing, planner-notes §3.2).

Each candidate plan is tracked from the real ego state by the project's LQR + bicycle, scored by the
same NAVSIM scorer PDM-Closed uses (constant-velocity agents, red on-route connectors as obstacles,
drivable area, driving direction, progress, TTC, lane keeping, comfort), and ranked by
`rule_score + learned_weight * p_mode` (PLUTO: 0.3). The network proposes; the rules only choose among
its proposals. When every candidate fails a multiplier the planner brakes (PDM-Closed's fallback).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from cosim.scoring.layers import scoring_map
from cosim.map.netmap import MapData
from cosim.map.route import Route
from cosim.scoring.executed import score_executed, selection_score
from cosim.scoring.config import ScorerConfig
from cosim.planners.idm_policy import stoppable_yellow
from cosim.types import Observation, TLState


@dataclass(frozen=True)
class SelectConfig:
    learned_weight: float = 0.3  # PLUTO's weight of the learned probability
    consistency_weight: float = 0.2  # bonus for staying with the previous plan (hysteresis: EC, HC)
    consistency_scale_m: float = 1.0  # bonus = w * exp(-mean distance over the overlap / scale)
    consistency_steps: int = 4   # overlap compared: the next 2 s
    plan_dt_s: float = 0.5
    yellow_stop_decel_mps2: float | None = 3.0  # a yellow light the ego can stop for at this rate counts as red
    # (as for the IDM / PDM-Closed proposals, cosim.planners.idm_policy); None: yellow never stops the ego


class RuleSelector:
    def __init__(self, m: MapData, route: Route, scorer: ScorerConfig = ScorerConfig(),
                 cfg: SelectConfig = SelectConfig()):
        self.m, self.route, self.scorer, self.cfg = m, route, scorer, cfg
        self.layers = scoring_map(m, route)
        self.last_scores: dict | None = None

    def off_road(self, points_world: np.ndarray) -> np.ndarray:
        """(..., 2) world points -> (...) bool: inside no drivable polygon (lane, connector, junction area)."""
        pts = np.asarray(points_world, float)
        smap = self.layers.smap
        inside = smap.index.membership(pts[..., :2], smap.drivable_mask).any()
        return ~inside.reshape(pts.shape[:-1])

    def rank(self, obs: Observation, poses_world: np.ndarray, prob: np.ndarray,
             prev: tuple[float, np.ndarray] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """poses_world (N,T,3) plans at plan_dt_s, prob (N,) learned mode probabilities, prev = (time_s,
        (T,3) world poses) of the previous plan -> (N,) final ranking, (N,) rule score (0 = fails a multiplier)."""
        scores = score_executed(self._planning_view(obs), poses_world, self.layers, self.m.num_lanes, self.scorer,
                                self.cfg.plan_dt_s)
        rule = selection_score(scores, self.scorer)
        self.last_scores = scores
        final = rule + self.cfg.learned_weight * prob + self._consistency(obs.time_s, poses_world, prev)
        return np.where(rule > 0, final, 0.0), rule

    def _planning_view(self, obs: Observation) -> Observation:
        """The observation the rules score against: a yellow on-route light the ego can still stop for comfortably
        is red (its connector centre line carries its lane's light). Why: the rules saw only red, so at
        yellow the planner kept its speed or braked gently until the light turned red with the ego in the
        dilemma zone; it then stopped inside the junction (measured: suites/unseen.toml, grid, seed 2001: 9 m/s
        at yellow, 40 s standing in the junction, TLC 0.23)."""
        if self.cfg.yellow_stop_decel_mps2 is None:
            return obs
        s0 = obs.route_progress_m
        stop = stoppable_yellow(self.route, obs, (s0 - 10.0, s0 + 250.0), self.cfg.yellow_stop_decel_mps2)
        if not stop.any():
            return obs
        mp = obs.map
        return replace(obs, map=replace(mp, tl_state=np.where(stop, TLState.RED, mp.tl_state).astype(mp.tl_state.dtype)))

    def _consistency(self, t_s: float, poses: np.ndarray, prev) -> np.ndarray | float:
        if prev is None or self.cfg.consistency_weight <= 0:
            return 0.0
        shift = int(round((t_s - prev[0]) / self.cfg.plan_dt_s))  # planning frames since the previous plan
        old = prev[1][shift:shift + self.cfg.consistency_steps, :2]
        n = len(old)
        if shift < 1 or n == 0:
            return 0.0
        d = np.linalg.norm(poses[:, :n, :2] - old[None], axis=-1).mean(1)
        return self.cfg.consistency_weight * np.exp(-d / self.cfg.consistency_scale_m)
