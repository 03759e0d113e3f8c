"""The run folder: config, the rollout in a compact form (npz), the summary."""

from __future__ import annotations

import json
import os

import numpy as np

from cosim.rollout_log import RolloutLog


def save_rollout(log: RolloutLog, path: str) -> None:
    """Compact rollout: ego states, agents as a flat table, light strings, planning frames."""
    counts = np.array([len(a) for a in log.agents], int)
    cat = lambda f: np.concatenate([getattr(a, f) for a in log.agents]) if counts.sum() else np.zeros(0)  # noqa: E731
    plans = [f.plan_poses for f in log.frames if f.plan_poses is not None]
    np.savez_compressed(
        path,
        times_s=np.array(log.times_s), ego=np.array(log.ego), progress_m=np.array(log.progress_m),
        agent_counts=counts, agent_uid=cat("uid"), agent_xy=cat("xy_m").reshape(-1, 2), agent_yaw=cat("yaw_rad"),
        agent_speed=cat("speed_mps"), agent_accel=cat("accel_mps2"), agent_length=cat("length_m"),
        agent_width=cat("width_m"), agent_kind=cat("kind"),
        tls=np.array(["|".join(t) for t in log.tls]),
        frame_step=np.array([f.step for f in log.frames], int), frame_command=np.array([f.command for f in log.frames], int),
        plans=np.array(plans) if plans and len({p.shape for p in plans}) == 1 else np.zeros((0, 0, 3)),
    )


def write_json(path: str, obj: dict) -> None:
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(obj, f, indent=2, default=json_default)
    os.replace(tmp, path)


def json_default(o):
    """json.dump default for numpy scalars and arrays."""
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(type(o))
