"""The closed loop, nuPlan-shaped: observation -> planner -> plan -> LQR + bicycle -> ego pose -> SUMO.

Recording and scoring hang off the loop (observers and the finished RolloutLog), not inside it.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable

import numpy as np

from cosim.control import StateIndex as S
from cosim.control import fit_reference_profiles, make_state, plan_to_reference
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
    t_wall = time.perf_counter()
    log = RolloutLog(planner.name, seed, m.path, route.edge_ids, nominal_s=float(cfg.seconds))
    stage = dict.fromkeys(("observation", "planner", "controller", "world", "observers"), 0.0)
    builder = ObservationBuilder(m, route)
    controlled = planner.controls_ego
    snap = world.insert_ego(route.edge_ids)
    state = _expert_state(snap, None, cfg.step_s)
    start_lane = m.lane_index.get(snap.ego.lane_id)
    if start_lane is not None and start_lane != route.lane_sequence[0] and m.lane_edge[start_lane] == route.edges[0]:
        route = build_route(m, list(route.edge_ids), start_lane)  # the centre line starts in the ego's lane
    log.route = route
    planner.reset(m, route, seed)
    progress = float(route.centerline.project(state[:2])[0])
    history: list[np.ndarray] = [state]

    def record(snap: Snapshot, st: np.ndarray, prog: float) -> None:
        log.times_s.append(snap.time_s)
        log.ego.append(st)
        log.agents.append(snap.agents)
        log.tls.append(snap.tls_states)
        log.progress_m.append(prog)
        log.teleports, log.sumo_collisions = snap.teleports, snap.sumo_collisions

    record(snap, state, progress)
    n_steps = int(round(cfg.seconds / cfg.step_s))
    ref = tracker = None
    k_in_plan = 0
    off_road_steps = 0
    frame_id = -1
    log.end_reason = "time limit reached"
    n_script = 0 if ego_script is None else len(ego_script) - 1
    for step in range(n_steps):
        if n_script and step == n_script and perturb is not None:
            state = perturb(state)
        # while a script replays, only the last 2 s of frames are planned: enough to warm a memory
        warm = not n_script or step >= n_script - 4 * cfg.plan_every_steps
        if step % cfg.plan_every_steps == 0 and not warm:
            frame_id += 1
        elif step % cfg.plan_every_steps == 0:
            prev_id, frame_id = frame_id, frame_id + 1
            t0 = time.perf_counter()
            obs = builder.build(frame_id, prev_id, snap.time_s, state, np.array(history[-cfg.history_steps:]),
                                snap.agents, snap.tls_states, progress)
            t1 = time.perf_counter()
            stage["observation"] += t1 - t0
            poses, cands, dt_plan, plan = None, None, 0.5, None
            if controlled:
                try:
                    plan = planner.plan(obs)
                    stage["planner"] += time.perf_counter() - t1
                    poses = _check_plan(plan, planner.name, frame_id, cfg.tracking_horizon_s)
                except InputError as e:
                    log.error = str(e)
                    log.end_reason = "planner error"
                    break
                dt_plan, cands = plan.dt_s, plan.candidates
                t2 = time.perf_counter()
                ref = plan_to_reference(state, poses, dt_plan, cfg.tracking_horizon_s, cfg.step_s)[None]
                tracker = SingleTracker(ref[0], fit_reference_profiles(ref, cfg.step_s))  # floats: no numpy per step
                k_in_plan = 0
                stage["controller"] += time.perf_counter() - t2
            log.frames.append(FrameRecord(frame_id, prev_id, step, snap.time_s, obs.command, progress,
                                          poses, dt_plan, cands))
            for hook in frame_hooks:
                hook(obs, plan)
        if controlled and step < n_script:
            state = np.array(ego_script[step + 1], dtype=float)
        elif controlled:
            t0 = time.perf_counter()
            state = tracker.step(state, min(k_in_plan, ref.shape[1] - 2), cfg.step_s)  # = lqr_control + propagate
            k_in_plan += 1
            stage["controller"] += time.perf_counter() - t0
        t0 = time.perf_counter()
        try:
            snap = world.step(state if controlled else None)
        except EgoLost as e:
            # SUMO's own driver (the expert) arrives at the end of its SUMO route, which runs past the
            # scoring route: that is the route completed, not a failure
            arrived = not controlled and "end of its SUMO route" in str(e)
            log.end_reason = "route completed" if arrived and progress >= route.length_m - 30.0 else str(e)
            break
        stage["world"] += time.perf_counter() - t0
        if controlled:
            log.sumo_pose_error_m.append(float(np.linalg.norm(snap.ego.rear_xy_m - state[:2])))
        else:
            state = _expert_state(snap, state, cfg.step_s)
        progress = max(progress, float(route.centerline.project(state[:2], (progress - 5.0, progress + 60.0))[0]))
        history.append(state)
        record(snap, state, progress)
        t0 = time.perf_counter()
        for ob in observers:
            ob(log, step)
        stage["observers"] += time.perf_counter() - t0
        off_road_steps = off_road_steps + 1 if not snap.ego.lane_id else 0
        if off_road_steps * cfg.step_s >= cfg.off_road_limit_s:
            log.end_reason = "ego left the road network"
            break
        if progress + PACIFICA.front_length_m >= route.length_m - cfg.route_end_margin_m:
            log.end_reason = "route completed"
            break
    log.wall_s = time.perf_counter() - t_wall
    stage["sumo_step"] = world.sumo_step_s
    stage["steps"] = len(log.ego) - 1
    stage["frames"] = len(log.frames)
    log.stage_s = dict(stage)
    return log
