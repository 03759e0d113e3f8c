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

from cosim.arrays import norm_xy, unique, xy_bounds
from cosim.scoring.layers import scoring_map
from cosim.map.netmap import MapData
from cosim.map.route import Route
from cosim.scoring.executed import score_executed, selection_score
from cosim.scoring.config import ScorerConfig
from cosim.scoring.ego_area import ego_geometry
from cosim.planners.forecast import stoppable_yellow
from cosim.types import Observation, TLState

_RED = int(TLState.RED)  # a plain int: an IntEnum against an array costs ~4x


@dataclass(frozen=True)
class SelectConfig:
    learned_weight: float = 0.3  # PLUTO's weight of the learned probability
    consistency_weight: float = 0.2  # bonus for staying with the previous plan (hysteresis: EC, HC)
    consistency_scale_m: float = 1.0  # bonus = w * exp(-mean distance over the overlap / scale)
    consistency_steps: int = 4   # overlap compared: the next 2 s
    plan_dt_s: float = 0.5
    yellow_stop_decel_mps2: float | None = 3.0  # a yellow light the ego can stop for at this rate counts as red
    # (as for the IDM / PDM-Closed proposals, cosim.planners.idm_policy); None: yellow never stops the ego
    red_whole_plan: bool = True  # TLC over the whole plan (6 s), not only NAVSIM's 4 s scoring horizon ...
    red_creep_mps: float = 3.0  # ... where the plan is slower than this there (creeping or standing on red)
    static_fatal: bool = True  # hitting a static object (a cone; NAVSIM's NC 0.5) fails NC in the ranking
    renormalise_ep: bool = True  # EP among the proposals passing the multipliers the ranking keeps (selection_score)
    stop_margin_m: float = 1.5  # a must_comply (stop) candidate's last pose moved this far ahead must be off red
    braking_mps2: float | None = None  # agents braking harder than this are forecast braking to a stop (None: CV)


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
             prev: tuple[float, np.ndarray] | None = None,
             must_comply: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """poses_world (N,T,3) plans at plan_dt_s, prob (N,) learned mode probabilities, prev = (time_s,
        (T,3) world poses) of the previous plan -> (N,) final ranking, (N,) rule score (0 = fails a multiplier).

        must_comply (N,) bool: these candidates rank 0 unless they pass every multiplier, even one that all
        candidates fail and the ranking otherwise leaves out (selection_score): the planner's own stop
        candidates, which off the road after a missed turn would otherwise win for ever by standing (a full
        LK and EP; measured: unseen_rand, seed 2012, 20 s standing off the road)."""
        view = self._planning_view(obs)
        scores = score_executed(view, poses_world, self.layers, self.m.num_lanes, self.scorer, self.cfg.plan_dt_s,
                                self.cfg.braking_mps2)
        late = self._late_slow(poses_world) if self.cfg.red_whole_plan else None
        mc = end = None
        if must_comply is not None and self.cfg.stop_margin_m > 0 and np.any(must_comply):
            # the tracker lets a stopping ego roll on ~1 m after its plan stands (its speed decays, measured on the
            # arterial: 1.1 m in 5 s): a stop candidate must stand stop_margin_m short of a red connector
            mc = np.flatnonzero(must_comply)
            end = poses_world[mc, -1].copy()
            end[:, 0] += self.cfg.stop_margin_m * np.cos(end[:, 2])
            end[:, 1] += self.cfg.stop_margin_m * np.sin(end[:, 2])
        # both red tests in one query: each pose's answer is its own (_on_red)
        which, t, late_poses = late if late is not None else (np.zeros(0, int), 1, np.zeros((0, 3)))
        hits = self._on_red(view, np.concatenate([late_poses, np.zeros((0, 3)) if end is None else end]))
        if late is not None:
            red_late = np.zeros(len(poses_world), bool)
            red_late[unique(which[hits[:len(which)]] // t)] = True
            scores = {**scores, "tlc": scores["tlc"] * ~red_late}
        if mc is not None:
            tlc = scores["tlc"].copy()
            tlc[mc] *= ~hits[len(which):]
            # the margin is a preference, not a rule: where it alone would leave no candidate passing TLC, the ranking
            # would drop TLC and drive on through the red (measured: unseen_grid, seed 2023, the ego standing within
            # 1.5 m of the line at 0.9 m/s when the light turned red, then 10 s through it)
            if tlc.max() > 0.0 or scores["tlc"][mc].max() <= 0.0:
                scores = {**scores, "tlc": tlc}
        if self.cfg.static_fatal:
            # NAVSIM halves a plan that hits a cone; a ranking that only halves it chose to plough through a work
            # zone's cones when every mode stayed in the closed lane (grid_hard, lane-closure, seed 3000: 9 cones
            # hit, 9 at-fault collisions); failing it, the planner brakes for them (0 hit)
            scores = {**scores, "nc": np.where(scores["nc"] == 0.5, 0.0, scores["nc"])}
        rule = selection_score(scores, self.scorer, renormalise_ep=self.cfg.renormalise_ep)
        if must_comply is not None:
            ok = scores["nc"] * scores["dac"] * scores["ddc"] * scores["tlc"] > 0
            rule = np.where(np.asarray(must_comply, bool) & ~ok, 0.0, rule)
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

    def _late_slow(self, poses_world: np.ndarray) -> tuple[np.ndarray, int, np.ndarray]:
        """The waypoints the red-after-horizon rule tests: (M,) their flat (candidate, waypoint) indices among the
        (N, t) waypoints after the 4 s scoring horizon, t, and their (M, 3) poses. The rule: a waypoint after the
        horizon where the plan is slower than red_creep_mps must not put the ego's box on a red on-route connector
        (the lights as now; rank() asks _on_red). Why: a plan that brakes gently passes a 4 s TLC while it will stop
        beyond the stop line; re-planned every 0.5 s, the rules kept choosing such plans and the ego crept into the
        junction on red (measured: suites/unseen.toml's grid, seed 2005: 6.5 m/s at yellow, 0.7 m/s^2 of braking,
        37 s standing past the line, TLC 0.34), where a mode that stops in time existed. Only slow waypoints: a plan
        still fast there is re-planned before it reaches the light (flagging those too braked earlier and harder for
        every red ahead: default suite -0.004 EPDMS, HC)."""
        k0 = int(round(self.scorer.horizon_steps * self.scorer.dt_s / self.cfg.plan_dt_s))
        late = poses_world[:, k0:]
        t = late.shape[1]
        if t == 0:
            return np.zeros(0, int), 1, np.zeros((0, 3))
        step = norm_xy(np.diff(poses_world[:, k0 - 1:, :2], axis=1))  # (N, t) m per waypoint
        slow = step < self.cfg.red_creep_mps * self.cfg.plan_dt_s
        which = np.flatnonzero(slow.reshape(-1))  # (cand, waypoint) entries to test: the slow ones only
        return which, t, late.reshape(-1, 3)[which]

    def _on_red(self, view: Observation, poses: np.ndarray) -> np.ndarray:
        """(K,3) world poses -> (K,) bool: the ego's box (its corners and front and rear middles) on a red on-route
        connector (the lights as in `view`). A planning rule, not the TLC metric: the exact box-polygon test cost
        0.3 ms a plan, and a box entering a connector does so corner first."""
        out = np.zeros(len(poses), bool)
        red_lanes = view.map.lane[view.map.tl_state == _RED]
        if red_lanes.shape[0] == 0 or len(poses) == 0:
            return out
        lane_states = np.zeros((1, self.m.num_lanes), np.int8)
        lane_states[0, red_lanes] = TLState.RED
        red = np.flatnonzero(self.layers.red_light_mask(lane_states)[0])
        states = np.zeros((1, len(poses), 11))
        states[0, :, :3] = poses
        geo = ego_geometry(states, self.scorer)
        c = geo.corners[0]  # (K, 4, 2) FL, RL, RR, FR
        pts = np.concatenate([c, 0.5 * (c[:, :1] + c[:, 3:]), 0.5 * (c[:, 1:2] + c[:, 2:3])], axis=1)  # (K, 6, 2)
        lo, hi = xy_bounds(pts)
        bb = self.layers.smap.index.bbox[red]
        red = red[(bb[:, 0] <= hi[0]) & (bb[:, 2] >= lo[0]) & (bb[:, 1] <= hi[1]) & (bb[:, 3] >= lo[1])]
        if red.shape[0] == 0:  # no red connector near these poses
            return out
        mask = np.zeros(self.layers.smap.n_polygons, bool)
        mask[red] = True
        hit_pt, _ = self.layers.smap.index.query(pts.reshape(-1, 2), mask)
        out[unique(hit_pt // pts.shape[1])] = True
        return out

    def _consistency(self, t_s: float, poses: np.ndarray, prev) -> np.ndarray | float:
        if prev is None or self.cfg.consistency_weight <= 0:
            return 0.0
        shift = int(round((t_s - prev[0]) / self.cfg.plan_dt_s))  # planning frames since the previous plan
        old = prev[1][shift:shift + self.cfg.consistency_steps, :2]
        n = len(old)
        if shift < 1 or n == 0:
            return 0.0
        d = norm_xy(poses[:, :n, :2] - old[None]).mean(1)
        return self.cfg.consistency_weight * np.exp(-d / self.cfg.consistency_scale_m)
