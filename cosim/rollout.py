"""The closed loop, nuPlan-shaped: observation -> planner -> plan -> LQR + bicycle -> ego pose -> SUMO.

Recording and scoring hang off the loop (observers and the finished RolloutLog), not inside it.
"""

from __future__ import annotations

import time
import traceback
from dataclasses import dataclass
from typing import Callable

import numpy as np

from cosim.control import StateIndex as S
from cosim.control import make_state, plan_to_reference
from cosim.control.single import SingleTracker
from cosim.errors import InputError
from cosim.map.netmap import MapData
from cosim.map.route import Route, build_route
from cosim.observation import ObservationBuilder
from cosim.planners.base import Planner
from cosim.types import Observation, Plan
from cosim.vehicle import PACIFICA, wrap_angle
from cosim.rollout_log import FrameRecord, RolloutLog
from cosim.world import EgoLost, Snapshot, World


@dataclass(frozen=True)
class RolloutConfig:
    seconds: float = 60.0
    step_s: float = 0.1
    plan_every_steps: int = 5  # 2 Hz planning frames
    history_steps: int = 20  # 2 s of ego history in each observation
    tracking_horizon_s: float = 4.0  # the controller needs at least this much plan
    route_end_margin_m: float = 1.0  # the front bumper this close to the route's end completes it
    off_road_limit_s: float = 1.0  # ego outside every SUMO lane this long ends the rollout


def _expert_state(snap: Snapshot, prev: np.ndarray | None, dt: float) -> np.ndarray:
    e = snap.ego
    st = make_state(float(e.rear_xy_m[0]), float(e.rear_xy_m[1]), e.yaw_rad, e.speed_mps, e.accel_mps2)
    if prev is not None:
        st[S.ANGULAR_VELOCITY] = wrap_angle(st[S.HEADING] - prev[S.HEADING]) / dt
    return st


def _check_plan(plan: Plan, planner: str, frame: int, min_horizon_s: float) -> np.ndarray:
    poses = np.asarray(getattr(plan, "poses", None), dtype=float) if plan is not None else None
    if poses is None or poses.ndim != 2 or poses.shape[1] != 3 or len(poses) == 0:
        raise InputError(f"planner '{planner}' returned a malformed plan at frame {frame} (expected (N, 3) poses)")
    if not np.isfinite(poses).all():
        raise InputError(f"planner '{planner}' returned NaN/inf poses at frame {frame}")
    if not (np.isfinite(plan.dt_s) and plan.dt_s > 0):
        raise InputError(f"planner '{planner}' returned a plan with dt_s = {plan.dt_s} at frame {frame}")
    if plan.dt_s * len(poses) < min_horizon_s - 1e-6:
        raise InputError(f"planner '{planner}' returned a {plan.dt_s * len(poses):.1f} s plan at frame {frame}; "
                         f"at least {min_horizon_s:.0f} s is required")
    return poses


def run_rollout(world: World, m: MapData, route: Route, planner: Planner, seed: int,
                cfg: RolloutConfig = RolloutConfig(),
                observers: tuple[Callable[[RolloutLog, int], None], ...] = (),
                frame_hooks: tuple[Callable[[Observation, Plan | None], None], ...] = (),
                ego_script: np.ndarray | None = None,
                perturb: Callable[[np.ndarray], np.ndarray] | None = None) -> RolloutLog:
    """Drive one rollout to its end (time, route completed, ego lost, or bad planner output).

    ego_script (K, 11): replay these recorded ego states for the first K-1 steps instead of
    tracking the plans (with the same seed SUMO then evolves exactly as in the recorded run; the
    planner still sees every frame, so a memory planner is warm); at step K-1 `perturb` moves the
    ego (the robustness protocol's stage-2 restart) and the planner takes over.
    observers(log, step) run after every step (progress bars, recorders); frame_hooks(obs, plan) run
    at every planning frame (data collection), with plan None for the expert.
    """
    loop = _Loop(world, m, planner, cfg, observers, frame_hooks, ego_script, perturb)
    loop.start(route, seed)
    n_script = loop.n_script
    for step in range(int(round(cfg.seconds / cfg.step_s))):
        if n_script and step == n_script and perturb is not None:
            loop.state = perturb(loop.state)
        if step % cfg.plan_every_steps == 0 and not loop.plan_frame(step):
            break
        loop.control(step)
        if not loop.advance(step):
            break
    return loop.finish()


class _Loop:
    """One rollout's moving parts; run_rollout drives its steps: plan_frame -> control -> advance."""

    def __init__(self, world, m, planner, cfg, observers, frame_hooks, ego_script, perturb):
        self.world, self.m, self.planner, self.cfg = world, m, planner, cfg
        self.observers, self.frame_hooks, self.ego_script = observers, frame_hooks, ego_script
        self.n_script = 0 if ego_script is None else len(ego_script) - 1
        self.controlled = planner.controls_ego
        # controller: the per-step tracking; fit: fitting each new plan's reference profiles (once per frame)
        self.stage = dict.fromkeys(("observation", "planner", "fit", "controller", "world", "observers"), 0.0)
        self.t_wall = time.perf_counter()
        self.ref = self.tracker = None
        self.k_in_plan = self.off_road_steps = 0
        self.frame_id = -1

    def start(self, route: Route, seed: int) -> None:
        """Insert the ego, rebuild the route from the lane it entered, reset the planner, record instant 0."""
        m, cfg = self.m, self.cfg
        self.log = RolloutLog(self.planner.name, seed, m.path, route.edge_ids, nominal_s=float(cfg.seconds))
        self.builder = ObservationBuilder(m, route)
        self.snap = self.world.insert_ego(route.edge_ids)
        self.state = _expert_state(self.snap, None, cfg.step_s)
        start_lane = m.lane_index.get(self.snap.ego.lane_id)
        if start_lane is not None and start_lane != route.lane_sequence[0] and m.lane_edge[start_lane] == route.edges[0]:
            route = build_route(m, list(route.edge_ids), start_lane)  # the centre line starts in the ego's lane
        self.route = self.log.route = route
        self.planner.reset(m, route, seed)
        self.progress = float(route.centerline.project(self.state[:2])[0])
        self.history: list[np.ndarray] = [self.state]
        self.log.end_reason = "time limit reached"
        self._record()

    def _record(self) -> None:
        log, snap = self.log, self.snap
        log.times_s.append(snap.time_s)
        log.ego.append(self.state)
        log.agents.append(snap.agents)
        log.tls.append(snap.tls_states)
        log.progress_m.append(self.progress)
        log.teleports, log.sumo_collisions = snap.teleports, snap.sumo_collisions

    def plan_frame(self, step: int) -> bool:
        """A 2 Hz planning frame: observation, plan, its tracker. False when the planner failed."""
        cfg, snap = self.cfg, self.snap
        # while a script replays, only the last 2 s of frames are planned: enough to warm a memory
        if self.n_script and step < self.n_script - 4 * cfg.plan_every_steps:
            self.frame_id += 1
            return True
        prev_id, self.frame_id = self.frame_id, self.frame_id + 1
        t0 = time.perf_counter()
        obs = self.builder.build(self.frame_id, prev_id, snap.time_s, self.state,
                                 np.array(self.history[-cfg.history_steps:]), snap.agents, snap.tls_states, self.progress)
        t1 = time.perf_counter()
        self.stage["observation"] += t1 - t0
        poses, cands, dt_plan, plan = None, None, 0.5, None
        if self.controlled:
            try:
                plan = self.planner.plan(obs)
                self.stage["planner"] += time.perf_counter() - t1
                poses = _check_plan(plan, self.planner.name, self.frame_id, cfg.tracking_horizon_s)
            except InputError as e:
                self.log.error = str(e)
                self.log.end_reason = "planner error"
                return False
            except Exception as e:  # a planner's own bug ends the rollout like a bad plan: what came before is kept
                self.log.error = f"planner '{self.planner.name}' raised {type(e).__name__} at frame {self.frame_id}: {e}"
                self.log.error_traceback = traceback.format_exc()
                self.log.end_reason = "planner error"
                return False
            dt_plan, cands = plan.dt_s, plan.candidates
            t2 = time.perf_counter()
            self.ref = plan_to_reference(self.state, poses, dt_plan, cfg.tracking_horizon_s, cfg.step_s)[None]
            # floats, the plan's steps until the next frame in one pass
            self.tracker = SingleTracker.for_plan(self.ref[0], cfg.step_s, chunk_steps=cfg.plan_every_steps)
            self.k_in_plan = 0
            self.stage["fit"] += time.perf_counter() - t2
        self.log.frames.append(FrameRecord(self.frame_id, prev_id, step, snap.time_s, obs.command, self.progress,
                                           poses, dt_plan, cands))
        for hook in self.frame_hooks:
            hook(obs, plan)
        return True

    def control(self, step: int) -> None:
        """The ego's next state: the replayed script, or LQR + bicycle along the latest plan."""
        if not self.controlled:
            return
        if step < self.n_script:
            self.state = np.array(self.ego_script[step + 1], dtype=float)
            return
        t0 = time.perf_counter()
        self.state = self.tracker.step(self.state, min(self.k_in_plan, self.ref.shape[1] - 2), self.cfg.step_s)
        self.k_in_plan += 1
        self.stage["controller"] += time.perf_counter() - t0

    def advance(self, step: int) -> bool:
        """SUMO steps with the ego there; progress, the record, the observers. False when the rollout ends."""
        cfg, log, route = self.cfg, self.log, self.route
        t0 = time.perf_counter()
        try:
            self.snap = self.world.step(self.state if self.controlled else None)
        except EgoLost as e:
            # SUMO's own driver (the expert) arrives at the end of its SUMO route, which runs past the
            # scoring route: that is the route completed, not a failure
            arrived = not self.controlled and "end of its SUMO route" in str(e)
            log.end_reason = "route completed" if arrived and self.progress >= route.length_m - 30.0 else str(e)
            return False
        self.stage["world"] += time.perf_counter() - t0
        snap = self.snap
        if self.controlled:
            log.sumo_pose_error_m.append(float(np.linalg.norm(snap.ego.rear_xy_m - self.state[:2])))
        else:
            self.state = _expert_state(snap, self.state, cfg.step_s)
        self.progress = max(self.progress, route.centerline.project_point(
            float(self.state[0]), float(self.state[1]), (self.progress - 5.0, self.progress + 60.0))[0])
        self.history.append(self.state)
        self._record()
        t0 = time.perf_counter()
        for ob in self.observers:
            ob(log, step)
        self.stage["observers"] += time.perf_counter() - t0
        self.off_road_steps = self.off_road_steps + 1 if not snap.ego.lane_id else 0
        if self.off_road_steps * cfg.step_s >= cfg.off_road_limit_s:
            log.end_reason = "ego left the road network"
            return False
        if self.progress + PACIFICA.front_length_m >= route.length_m - cfg.route_end_margin_m:
            log.end_reason = "route completed"
            return False
        return True

    def finish(self) -> RolloutLog:
        log, stage = self.log, self.stage
        log.wall_s = time.perf_counter() - self.t_wall
        stage["sumo_step"] = self.world.sumo_step_s
        stage["steps"] = len(log.ego) - 1
        stage["frames"] = len(log.frames)
        log.stage_s = dict(stage)
        return log
