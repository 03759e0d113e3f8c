"""Scenario-level closed-loop results: nuPlan's CLS and Bench2Drive's driving score, success,
efficiency and comfort, computed from a finished rollout (pure functions on arrays).

Constants are nuPlan's / Bench2Drive's (CARLA leaderboard) published values; see ClosedLoopConfig.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.scoring.comfort import comfort_v1
from cosim.scoring.config import ScorerConfig
from cosim.types import AgentType


@dataclass(frozen=True)
class ClosedLoopConfig:
    # nuPlan CLS (nuplan-devkit closed_loop_reactive_agents weights)
    cls_weight_ttc: float = 5.0
    cls_weight_progress: float = 5.0
    cls_weight_speed_limit: float = 4.0
    cls_weight_comfort: float = 2.0
    making_progress_min_ratio: float = 0.2  # ego_is_making_progress threshold
    progress_min_expert_m: float = 5.0  # below this the expert barely moved: progress ratio = 1
    max_overspeed_mps: float = 2.23  # speed_limit_compliance max_overspeed_value_threshold
    # Bench2Drive / CARLA leaderboard infraction penalties (multiplicative)
    penalty_pedestrian: float = 0.50
    penalty_vehicle: float = 0.60
    penalty_red_light: float = 0.70
    comfort_segment_steps: int = 41  # Bench2Drive smoothness: comfort on consecutive 4 s segments


def speed_limit_compliance(speed_mps: np.ndarray, limit_mps: np.ndarray, dt_s: float, cfg: ClosedLoopConfig) -> float:
    """nuPlan: 1 − (time-integrated overspeed) / (max overspeed × duration), floored at 0."""
    over = np.maximum(speed_mps - limit_mps, 0.0)
    duration = max(len(speed_mps) * dt_s, dt_s)
    return float(max(0.0, 1.0 - over.sum() * dt_s / (cfg.max_overspeed_mps * duration)))


def segment_comfort(ego: np.ndarray, cfg: ClosedLoopConfig, scorer: ScorerConfig) -> float | None:
    """Share of consecutive 4.1 s segments of the executed trajectory that pass all six comfort checks."""
    n = cfg.comfort_segment_steps
    k = len(ego) // n
    if k == 0:
        return None
    segs = ego[: k * n].reshape(k, n, -1)
    return float(comfort_v1(segs, scorer).mean())


def nuplan_cls(*, at_fault_nc: float, dac: float, ddc: float, ego_progress_m: float, expert_progress_m: float | None,
               ttc: float, speed_limit: float, comfort: float, cfg: ClosedLoopConfig) -> dict:
    """nuPlan closed-loop score: multipliers × weighted average (/16)."""
    if expert_progress_m is None:
        ratio = None
    elif expert_progress_m < cfg.progress_min_expert_m:
        ratio = 1.0
    else:
        ratio = float(np.clip(ego_progress_m / expert_progress_m, 0.0, 1.0))
    making_progress = 1.0 if ratio is None or ratio >= cfg.making_progress_min_ratio else 0.0
    r = 1.0 if ratio is None else ratio
    w = (cfg.cls_weight_ttc, cfg.cls_weight_progress, cfg.cls_weight_speed_limit, cfg.cls_weight_comfort)
    weighted = (w[0] * ttc + w[1] * r + w[2] * speed_limit + w[3] * comfort) / sum(w)
    mult = at_fault_nc * dac * ddc * making_progress
    return {"cls": float(mult * weighted), "progress_ratio_vs_expert": ratio, "making_progress": making_progress,
            "speed_limit_compliance": speed_limit, "comfort": comfort, "ttc": ttc, "no_at_fault_collision": at_fault_nc,
            "drivable_area_compliance": dac, "driving_direction_compliance": ddc}


def bench2drive(*, route_completion: float, collided_kinds: list[int], red_light_runs: int, ego_speed_mps: np.ndarray,
                others_speed_mps: np.ndarray, comfort: float | None, cfg: ClosedLoopConfig) -> dict:
    """Bench2Drive: DS = route completion × Π infraction penalties; success = completed without infraction;
    efficiency = mean ego speed / mean speed of the surrounding vehicles (%); comfort = smooth segments (%)."""
    ped = sum(1 for k in collided_kinds if k == AgentType.PEDESTRIAN)
    veh = len(collided_kinds) - ped
    penalty = cfg.penalty_pedestrian ** ped * cfg.penalty_vehicle ** veh * cfg.penalty_red_light ** red_light_runs
    others = float(np.mean(others_speed_mps)) if len(others_speed_mps) else None
    eff = 100.0 * float(np.mean(ego_speed_mps)) / others if others and others > 0.1 else None
    infractions = ped + veh + red_light_runs
    return {"driving_score": 100.0 * route_completion * penalty, "success": bool(route_completion >= 0.999 and infractions == 0),
            "infraction_penalty": penalty, "collisions_pedestrian": ped, "collisions_vehicle": veh,
            "red_light_runs": red_light_runs, "efficiency": eff, "comfort": None if comfort is None else 100.0 * comfort}
