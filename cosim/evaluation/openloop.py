"""Open-loop numbers papers report against the expert (MomADv2 appendix, MomAD's TPC).

All functions are pure, on world-frame arrays; F planning frames, N plan poses at 0.5 s (a planner's
own spacing is resampled to 0.5 s first, :func:`at_plan_dt`).
"""

from __future__ import annotations

import numpy as np

from cosim.arrays import norm_xy
from cosim.control.simulate import interpolate_poses
from cosim.geometry.collision import boxes_overlap
from cosim.vehicle import PACIFICA, rear_axle_to_center

PLAN_DT_S = 0.5


def at_plan_dt(poses: np.ndarray, dt_s: float, origin: np.ndarray) -> np.ndarray:
    """A plan (N, 3) at dt_s spacing -> its poses at PLAN_DT_S, 2 PLAN_DT_S, ... up to its horizon
    (interpolated; `origin` (3,) is the pose at time 0, for plans spaced wider than PLAN_DT_S)."""
    poses = np.asarray(poses, float)
    if abs(dt_s - PLAN_DT_S) < 1e-9:
        return poses
    n = int(np.floor(len(poses) * dt_s / PLAN_DT_S + 1e-9))
    times = dt_s * np.arange(len(poses) + 1)
    return interpolate_poses(times, np.vstack([np.asarray(origin, float)[:3], poses]), PLAN_DT_S * np.arange(1, n + 1))


def to_local(poses: np.ndarray, origin: np.ndarray) -> np.ndarray:
    """(..., N, 3) world poses -> frame of origin (..., 3) (x, y, yaw)."""
    c, s = np.cos(origin[..., 2]), np.sin(origin[..., 2])
    d = poses[..., :2] - origin[..., None, :2]
    x = c[..., None] * d[..., 0] + s[..., None] * d[..., 1]
    y = -s[..., None] * d[..., 0] + c[..., None] * d[..., 1]
    return np.stack([x, y, poses[..., 2] - origin[..., None, 2]], -1)


def l2_at(plans: np.ndarray, truth: np.ndarray, valid: np.ndarray, horizons_s=(1, 2, 3, 4, 5, 6)) -> dict:
    """Mean L2 (m) between plan and expert positions at each horizon. plans/truth (F, N, 3), valid (F, N)."""
    out = {}
    for h in horizons_s:
        i = int(round(h / PLAN_DT_S)) - 1
        if i >= plans.shape[1]:
            continue
        ok = valid[:, i]
        d = norm_xy(plans[ok, i, :2] - truth[ok, i, :2])
        out[f"l2_{h}s"] = float(d.mean()) if len(d) else None
    vals = [v for v in out.values() if v is not None]
    out["l2_avg"] = float(np.mean(vals)) if vals else None
    return out


def plan_collision_rate(plans: np.ndarray, frame_steps: np.ndarray, agent_boxes: np.ndarray,
                        agent_valid: np.ndarray, horizons_s=(1, 2, 3, 4, 5, 6)) -> dict:
    """Share of frames whose (untracked) plan footprint overlaps an actual agent at each horizon.

    The footprint heading comes from consecutive plan points (SparseDrive/MomADv2 convention).
    agent_boxes (S, M, 5), agent_valid (S, M): the rollout's agents at every 0.1 s step.
    """
    F, N, _ = plans.shape
    xy = plans[..., :2]
    d = np.gradient(xy, axis=1) if N > 1 else np.zeros_like(xy)
    yaw = np.where(norm_xy(d) > 0.05, np.arctan2(d[..., 1], d[..., 0]), plans[..., 2])
    out = {}
    S = agent_boxes.shape[0]
    for h in horizons_s:
        i = int(round(h / PLAN_DT_S)) - 1
        steps = frame_steps + (i + 1) * 5
        ok = (steps < S) & (i < N)
        if not ok.any():
            out[f"col_{h}s"] = None
            continue
        c = rear_axle_to_center(xy[ok, i], yaw[ok, i])
        ego = np.column_stack([c, yaw[ok, i], np.full(ok.sum(), PACIFICA.length_m), np.full(ok.sum(), PACIFICA.width_m)])
        hit = boxes_overlap(ego, agent_boxes[steps[ok]], agent_valid[steps[ok]]).any(1)
        out[f"col_{h}s"] = float(hit.mean())
    vals = [v for v in out.values() if v is not None]
    out["col_avg"] = float(np.mean(vals)) if vals else None
    return out


def tpc(plans_local: np.ndarray, consecutive: np.ndarray, horizons_s=(1, 2, 3, 4, 5, 6)) -> dict:
    """Trajectory prediction consistency, MomAD's definition: L2 between the current and the previous
    frame's plan at the same waypoint index, each in its own ego frame, averaged up to each horizon.

    plans_local (F, N, 3); consecutive (F,) bool: frame f has a predecessor f-1.
    """
    out = {}
    if plans_local.shape[0] < 2 or not consecutive[1:].any():
        return {f"tpc_{h}s": None for h in horizons_s}
    d = norm_xy(plans_local[1:, :, :2] - plans_local[:-1, :, :2])[consecutive[1:]]
    for h in horizons_s:
        n = int(round(h / PLAN_DT_S))
        out[f"tpc_{h}s"] = float(d[:, :n].mean()) if n <= d.shape[1] else None
    return out


def tpc_time_aligned(plans_world: np.ndarray, consecutive: np.ndarray, shift: int = 1) -> float | None:
    """Mean distance between plan f and plan f-1 at the same absolute times (world frame), a variant
    that does not penalise the 0.5 s the ego moved between frames."""
    if plans_world.shape[0] < 2 or not consecutive[1:].any():
        return None
    cur = plans_world[1:, :-shift, :2]
    prev = plans_world[:-1, shift:, :2]
    return float(norm_xy(cur - prev)[consecutive[1:]].mean())


def diversity(candidates_local: np.ndarray, horizons_s=(1, 2, 3, 4, 5, 6), eps: float = 1e-6) -> dict:
    """Time-conditioned diversity Div^(t) (MomADv2 appendix eq. diversity), averaged over frames.

    candidates_local (F, M, N, 3) in each frame's ego frame; M >= 2.
    """
    F, M = candidates_local.shape[:2]
    out = {}
    if M < 2:
        return {}
    iu = np.triu_indices(M, 1)
    for h in horizons_s:
        i = int(round(h / PLAN_DT_S)) - 1
        if i >= candidates_local.shape[2]:
            continue
        p = candidates_local[:, :, i, :2]  # (F, M, 2)
        dij = norm_xy(p[:, iu[0]] - p[:, iu[1]])  # the pairs i < j
        raw = dij.mean(1)
        z = eps + norm_xy(p).mean(1)
        out[f"div_{h}s"] = float(np.minimum(1.0, raw / z).mean())
    out["div_avg"] = float(np.mean(list(out.values()))) if out else None
    return out
