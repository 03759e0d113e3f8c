"""NC (no at-fault collision, §4.1) and TTC (time-to-collision within bound, §4.4).

Both metrics walk NAVSIM's loops (time, then TTC offset) with a sticky per-proposal ignore list.
Here every candidate event (proposal, time, offset, object) is first classified independently and
vectorised; the ignore list is then applied exactly: an event counts only if it comes strictly
before the first event that put the same (proposal, object) on the ignore list. This is equivalent
to the sequential loop because an object can meet the ego at most once per (time, offset).

All box-box overlaps (NC frames and the 4 TTC projections) are one
:func:`cosim.geometry.collision.boxes_overlap_batch` call.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.geometry.collision import boxes_overlap_batch
from cosim.scoring.config import ScorerConfig
from cosim.scoring.ego_area import EgoArea, EgoGeometry
from cosim.scoring.scene import ScoringAgents
from cosim.scoring.shapes import segment_hits_box

__all__ = ["CollisionEvents", "collision_events", "no_at_fault_collision", "time_to_collision"]


@dataclass(frozen=True, eq=False)
class CollisionEvents:
    """Sparse ego/object overlaps, one entry per (proposal b, ego step t, offset d, object n).

    ``offset_steps`` 0 rows are the actual overlaps (NC); others are TTC's constant-velocity
    projections of the ego box at step t by d steps against the objects of frame t + d.
    """

    b: np.ndarray
    t: np.ndarray
    offset_steps: np.ndarray
    offset_idx: np.ndarray
    n: np.ndarray


def collision_events(geo: EgoGeometry, agents: ScoringAgents, cfg: ScorerConfig) -> CollisionEvents:
    n_b, n_t = geo.boxes.shape[:2]
    if agents.n_frames < n_t:
        raise ValueError(f"agents have {agents.n_frames} frames, the ego {n_t}")
    offsets = cfg.ttc_offsets_steps
    rows_t, rows_d, rows_i = [], [], []
    for i, d in enumerate(offsets):
        if i > 0 and d == 0:
            continue
        ts = np.arange(min(n_t, agents.n_frames - d))
        rows_t.append(ts)
        rows_d.append(np.full(ts.shape, d))
        rows_i.append(np.full(ts.shape, i))
    rt, rd, ri = np.concatenate(rows_t), np.concatenate(rows_d), np.concatenate(rows_i)
    ego = geo.boxes[:, rt].copy()  # (B, R, 5)
    yaw = ego[..., 2]
    shift = geo.speed_mps[:, rt] * rd * cfg.dt_s
    ego[..., 0] += shift * np.cos(yaw)
    ego[..., 1] += shift * np.sin(yaw)
    frame = rt + rd
    hits = boxes_overlap_batch(ego, agents.boxes[frame], agents.valid[frame])
    b, r, n = np.nonzero(hits)
    return CollisionEvents(b=b, t=rt[r], offset_steps=rd[r], offset_idx=ri[r], n=n)


def _relative_angle(ego_xy: np.ndarray, ego_yaw: np.ndarray, obj_xy: np.ndarray) -> np.ndarray:
    """nuPlan ``get_agent_relative_angle``: angle in [0, pi] between ego heading and ego->object.

    NaN where the two points coincide (as in nuPlan: neither ahead nor behind). The cosine is
    clipped to [-1, 1] (nuPlan would give NaN for rounding just above 1).
    """
    v = obj_xy - ego_xy
    norm = np.hypot(v[:, 0], v[:, 1])
    with np.errstate(divide="ignore", invalid="ignore"):
        cos = (np.cos(ego_yaw) * v[:, 0] + np.sin(ego_yaw) * v[:, 1]) / norm
    return np.arccos(np.clip(cos, -1.0, 1.0))


def _first_ignored(key_bn: np.ndarray, order: np.ndarray, ignored: np.ndarray, size: int) -> np.ndarray:
    """Per event: the order of the first event of the same (b, n) that went on the ignore list."""
    first = np.full(size, np.inf)
    np.minimum.at(first, key_bn[ignored], order[ignored].astype(np.float64))
    return first[key_bn]


def no_at_fault_collision(
    ev: CollisionEvents, geo: EgoGeometry, area: EgoArea, agents: ScoringAgents, cfg: ScorerConfig
) -> np.ndarray:
    """NC per proposal ``(B,)`` in {0, 0.5, 1} (§4.1)."""
    n_b = geo.boxes.shape[0]
    out = np.ones(n_b)
    m = ev.offset_steps == 0
    b, t, n = ev.b[m], ev.t[m], ev.n[m]
    if b.shape[0] == 0:
        return out
    with np.errstate(invalid="ignore"):
        stopped_ego = geo.speed_mps[b, t] <= cfg.nc_stopped_speed_mps
        stopped_track = ~agents.is_agent[n] | (agents.first_speed_mps[n] <= cfg.nc_stopped_speed_mps)
        behind = _relative_angle(geo.rear_axle[b, t], geo.boxes[b, t, 2], agents.boxes[t, n, :2]) > np.deg2rad(
            cfg.behind_angle_deg
        )
    front = segment_hits_box(geo.corners[b, t, 0], geo.corners[b, t, 3], agents.boxes[t, n])
    lateral_fault = area.multiple_lanes[b, t] | area.non_drivable[b, t]
    at_fault = ~stopped_ego & (stopped_track | (~behind & (front | lateral_fault)))
    key = b * agents.n_objects + n
    counted = at_fault & (t < _first_ignored(key, t, ~at_fault, n_b * agents.n_objects))
    value = np.where(agents.is_agent[n], cfg.nc_agent_value, cfg.nc_static_object_value)
    np.minimum.at(out, b[counted], value[counted])
    return out


def time_to_collision(
    ev: CollisionEvents,
    geo: EgoGeometry,
    area: EgoArea,
    agents: ScoringAgents,
    cfg: ScorerConfig,
    last_step: int,
) -> np.ndarray:
    """TTC per proposal ``(B,)`` in {0, 1} over ego steps 0..last_step (v1.1: 40, v2: 31) (§4.4)."""
    n_b = geo.boxes.shape[0]
    out = np.ones(n_b)
    m = ev.t <= last_step
    b, t, n, d = ev.b[m], ev.t[m], ev.n[m], ev.offset_steps[m]
    if b.shape[0] == 0:
        return out
    moving = geo.speed_mps[b, t] >= cfg.ttc_stopped_speed_mps
    angle = _relative_angle(geo.rear_axle[b, t], geo.boxes[b, t, 2], agents.boxes[t + d, n, :2])
    with np.errstate(invalid="ignore"):
        ahead = angle < np.deg2rad(cfg.ahead_angle_deg)
        behind = angle > np.deg2rad(cfg.behind_angle_deg)
    risky = area.multiple_lanes[b, t] | area.non_drivable[b, t] | area.rear_in_intersection[b, t]
    violation = moving & (ahead | (risky & ~behind))
    order = t * len(cfg.ttc_offsets_steps) + ev.offset_idx[m]
    key = b * agents.n_objects + n
    counted = violation & (order < _first_ignored(key, order, moving & ~violation, n_b * agents.n_objects))
    out[b[counted]] = 0.0
    return out
