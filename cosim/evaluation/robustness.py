"""NAVSIM-v2 navhard two-stage robustness, in real closed loop with reactive traffic (issue #3).

Stage 1 is the rollout up to T1 = end − stage2_s. Stage 2 restarts the scenario from perturbed ego
states at T1: SUMO is re-run with the same seed while the recorded stage-1 ego trajectory is
replayed (so traffic at T1 is exactly what it was), the ego is displaced, and the planner drives
on for stage2_s. Stage-2 scores are weighted by exp(−d²/(2σ²)), σ² = 0.1 m² (d: displacement of
the start), falling back to uniform weights when they all vanish; the reported score is
stage 1 × weighted stage 2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.evaluation.frames import score_frames
from cosim.map.netmap import MapData
from cosim.rollout import RolloutLog
from cosim.session import ScenarioSpec, run_scenario


@dataclass(frozen=True)
class RobustnessConfig:
    stage2_s: float = 8.0  # each restart drives this long (two 4 s scoring windows fit)
    sigma2_m2: float = 0.1  # navhard's Gaussian weight variance
    # (lateral m, longitudinal m, heading rad, speed factor) of each restart
    perturbations: tuple = ((0.3, 0.0, 0.03, 1.0), (-0.3, 0.0, -0.03, 1.0), (0.6, 0.0, 0.05, 0.9),
                            (-0.6, 0.0, -0.05, 1.1), (0.0, 1.0, 0.0, 1.0))
    uniform_fallback_eps: float = 1e-6


def _perturber(lat: float, lon: float, dyaw: float, vf: float):
    def apply(state: np.ndarray) -> np.ndarray:
        s = np.array(state, dtype=float)
        h = s[2]
        s[0] += lon * np.cos(h) - lat * np.sin(h)
        s[1] += lon * np.sin(h) + lat * np.cos(h)
        s[2] = h + dyaw
        s[3] *= vf
        s[7:] = 0.0  # steering and yaw rates restart from rest, as a NAVSIM synthetic scene
        return s
    return apply


def _mean_epdms(log: RolloutLog, m: MapData, from_step: int, to_step: int | None = None) -> float | None:
    fr = score_frames(log, m, None)
    if "closed_loop" not in fr:
        return None
    steps = fr["steps"]
    sel = (steps >= from_step) & ((steps <= to_step) if to_step is not None else True)
    v = fr["closed_loop"]["epdms"][sel]
    return float(v.mean()) if len(v) else None


def two_stage(spec: ScenarioSpec, planner_spec: str, log: RolloutLog, m: MapData, out_dir: str,
              cfg: RobustnessConfig = RobustnessConfig()) -> dict:
    """Run the stage-2 restarts of a finished stage-1 rollout `log` and combine the scores."""
    ego = np.asarray(log.ego)
    k1 = (int(round((len(ego) - 1 - cfg.stage2_s / 0.1))) // 5) * 5  # a planning frame
    if k1 < 45:
        return {"note": "rollout too short for a two-stage evaluation"}
    stage1 = _mean_epdms(log, m, 0, k1 - 40)
    seconds = (k1 / 10.0) + cfg.stage2_s
    s2_spec = ScenarioSpec(spec.net, spec.routes, seconds, spec.seed, spec.warmup_s)
    runs = []
    for lat, lon, dyaw, vf in cfg.perturbations:
        _, _, rl = run_scenario(s2_spec, planner_spec, out_dir, m, ego_script=ego[: k1 + 1],
                                perturb=_perturber(lat, lon, dyaw, vf))
        replay_ok = bool(np.array_equal(np.asarray(rl.ego)[:k1], ego[:k1]))
        d = float(np.hypot(lat, lon))
        runs.append({"lateral_m": lat, "longitudinal_m": lon, "heading_rad": dyaw, "speed_factor": vf,
                     "displacement_m": d, "weight": float(np.exp(-d * d / (2 * cfg.sigma2_m2))),
                     "epdms": _mean_epdms(rl, m, k1), "end_reason": rl.end_reason, "replay_exact": replay_ok})
    scored = [r for r in runs if r["epdms"] is not None]
    w = np.array([r["weight"] for r in scored])
    if w.sum() < cfg.uniform_fallback_eps:
        w = np.ones(len(scored))
    stage2 = float((w * np.array([r["epdms"] for r in scored])).sum() / w.sum()) if scored else None
    score = stage1 * stage2 if stage1 is not None and stage2 is not None else None
    return {"stage1_epdms": stage1, "stage2_epdms": stage2, "epdms_two_stage": score,
            "t1_s": round(k1 / 10.0, 1), "restarts": runs}
