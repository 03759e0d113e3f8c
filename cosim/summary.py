"""The rollout summary `cosim sim` prints: distance, route completion, geometric collisions, teleports, speed."""

from __future__ import annotations

import numpy as np

from cosim.arrays import unique
from cosim.geometry.collision import boxes_overlap
from cosim.map.route import Route
from cosim.rollout_log import RolloutLog, agent_table
from cosim.vehicle import PACIFICA, rear_axle_to_center


def ego_boxes(ego_states: np.ndarray) -> np.ndarray:
    """(T, 11) rear-axle states -> (T, 5) Pacifica boxes (cx, cy, yaw, L, W)."""
    c = rear_axle_to_center(ego_states[:, :2], ego_states[:, 2])
    T = len(ego_states)
    return np.column_stack([c, ego_states[:, 2], np.full(T, PACIFICA.length_m), np.full(T, PACIFICA.width_m)])


def collisions(log: RolloutLog, table: tuple[np.ndarray, np.ndarray] | None = None) -> dict:
    """Ego-agent box overlaps found with python-fcl (SUMO's own detector misses straddling overlaps). table: the log's
    agent_table, where the caller has it."""
    ego = np.array(log.ego)
    boxes, uid = agent_table(log) if table is None else table
    hit = boxes_overlap(ego_boxes(ego), boxes, uid >= 0)
    steps, slots = np.nonzero(hit)
    agents = unique(uid[steps, slots])
    first = {int(a): float(log.times_s[int(steps[uid[steps, slots] == a].min())]) for a in agents}
    return {"collision_steps": int(hit.any(1).sum()), "agents_hit": len(agents), "first_contact_s": first}


def summarize(log: RolloutLog, route: Route, table: tuple[np.ndarray, np.ndarray] | None = None) -> dict:
    ego = np.array(log.ego)
    dist = float(np.linalg.norm(np.diff(ego[:, :2], axis=0), axis=1).sum()) if len(ego) > 1 else 0.0
    sim_s = float(log.times_s[-1] - log.times_s[0]) if log.times_s else 0.0
    s0 = float(log.progress_m[0])
    # the route is complete when the front bumper reaches its end (RolloutConfig.route_end_margin_m)
    usable = route.length_m - PACIFICA.front_length_m - 1.0 - s0
    completion = 1.0 if log.end_reason == "route completed" else (float(log.progress_m[-1]) - s0) / max(usable, 1e-6)
    col = collisions(log, table)
    return {
        "planner": log.planner, "seed": log.seed, "network": log.network,
        "end_reason": log.end_reason, "simulated_s": round(sim_s, 2), "distance_m": round(dist, 2),
        "route_length_m": round(route.length_m - s0, 2), "route_completion": round(min(max(completion, 0.0), 1.0), 4),
        "mean_speed_mps": round(dist / sim_s, 3) if sim_s else 0.0,
        "collisions": col["agents_hit"], "collision_steps": col["collision_steps"],
        "first_contact_s": col["first_contact_s"],
        "teleports": log.teleports, "sumo_collisions": log.sumo_collisions,
        "max_sumo_pose_error_m": round(max(log.sumo_pose_error_m), 6) if log.sumo_pose_error_m else None,
        "wall_s": round(log.wall_s, 3), "real_time_factor": round(sim_s / log.wall_s, 1) if log.wall_s else None,
        "planning_frames": len(log.frames),
    }


def format_summary(s: dict) -> str:
    lines = [
        f"planner {s['planner']}  seed {s['seed']}  network {s['network']}",
        f"  ended: {s['end_reason']} after {s['simulated_s']:.1f} s",
        f"  distance driven {s['distance_m']:.1f} m   route completion {100 * s['route_completion']:.1f} % "
        f"of {s['route_length_m']:.0f} m   mean speed {s['mean_speed_mps']:.1f} m/s",
        f"  collisions (fcl) {s['collisions']} agents / {s['collision_steps']} steps   teleports {s['teleports']}",
        f"  wall {s['wall_s']:.2f} s   real-time factor {s['real_time_factor']}x",
    ]
    return "\n".join(lines)
