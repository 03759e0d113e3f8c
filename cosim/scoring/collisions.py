"""NC (no at-fault collision, §4.1) and TTC (time-to-collision within bound, §4.4).

Both metrics walk NAVSIM's loops (time, then TTC offset) with a sticky per-proposal ignore list.
Here every candidate event (proposal, time, offset, object) is first classified independently and
vectorised; the ignore list is then applied exactly: an event counts only if it comes strictly
before the first event that put the same (proposal, object) on the ignore list. This is equivalent
to the sequential loop because an object can meet the ego at most once per (time, offset).

All box-box overlaps (NC frames and the 4 TTC projections) are decided together: a numpy broad
phase (bounding circles, then an exact separating-axis rejection on the ego box's own two axes)
leaves only the pairs that may overlap, and :func:`cosim.geometry.collision.pairwise_overlap`
(python-fcl by default) decides those.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.geometry.collision import pairwise_overlap
from cosim.scoring.config import ScorerConfig
from cosim.scoring.ego_area import EgoArea, EgoGeometry, rear_axle_in_intersection
from cosim.scoring.scene import SceneBatch
from cosim.scoring.shapes import segment_hits_box

__all__ = [
    "CollisionEvents",
    "collision_events",
    "at_fault_events",
    "no_at_fault_collision",
    "time_to_collision",
    "time_to_collision_variants",
]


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


def collision_events(geo: EgoGeometry, batch: SceneBatch, cfg: ScorerConfig) -> CollisionEvents:
    """All overlaps of the ego box (t = 0..T-1, frame t) and of its TTC projections (offset d > 0,
    ego steps with frame t + d available) with the objects of its own group (proposal b is in group
    b // B, B = proposals per group)."""
    agents = batch.agents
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
    ego = np.take(geo.boxes, rt, axis=1)  # (B, R, 5), a new array
    # each instant's heading and circle once (the rows repeat each instant for every TTC offset), then to the rows
    yaw = geo.boxes[..., 2]
    cos, sin = np.take(np.cos(yaw), rt, axis=1), np.take(np.sin(yaw), rt, axis=1)
    r_e = np.take(0.5 * np.hypot(geo.boxes[..., 3], geo.boxes[..., 4]), rt, axis=1)
    shift = geo.speed_mps[:, rt] * rd * cfg.dt_s
    ego[..., 0] += shift * cos
    ego[..., 1] += shift * sin
    b, r, n = _candidates(ego, cos, sin, rt + rd, batch, r_e)
    hit = pairwise_overlap(ego[b, r], agents.boxes[rt[r] + rd[r], n], narrow_phase=cfg.collision_narrow_phase)
    b, r, n = b[hit], r[hit], n[hit]
    return CollisionEvents(b=b, t=rt[r], offset_steps=rd[r], offset_idx=ri[r], n=n)


def _near_columns(ex: np.ndarray, ey: np.ndarray, reach: float, batch: SceneBatch) -> np.ndarray | None:
    """Per group ``(G, W)`` its objects whose whole track comes within ``reach`` of the group's swept bounding
    box, ascending, padded with -1 (None: no such object)."""
    g_n = batch.n_groups
    gx, gy = ex.reshape(g_n, -1), ey.reshape(g_n, -1)
    og = batch.obj_group
    tb = batch.agents.track_bbox
    near = np.flatnonzero(
        (tb[:, 0] <= gx.max(axis=1)[og] + reach) & (tb[:, 2] >= gx.min(axis=1)[og] - reach)
        & (tb[:, 1] <= gy.max(axis=1)[og] + reach) & (tb[:, 3] >= gy.min(axis=1)[og] - reach)
    )
    if near.shape[0] == 0:
        return None
    if g_n == 1:
        return near[None]
    g = og[near]
    count = np.bincount(g, minlength=g_n)
    cols = np.full((g_n, int(count.max())), -1, dtype=np.int64)
    cols[g, np.arange(near.shape[0]) - (np.cumsum(count) - count)[g]] = near
    return cols


def _candidates(
    ego: np.ndarray, cos: np.ndarray, sin: np.ndarray, frame: np.ndarray, batch: SceneBatch,
    r_e: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(b, r, n) pairs of ego rows ``ego (B, R, 5)`` and objects n of b's group in frames ``frame (R,)``
    that may overlap (conservative), by b, then r, then n; r_e (B, R): the ego rows' bounding-circle radii (from ego's
    length and width when not given).

    1. objects whose whole track stays away from the group's swept bounding box are dropped;
    2. bounding circles; 3. the exact separating-axis test on the ego's heading and left axes
    (a pair separated there cannot overlap; the object's own axes are left to the narrow phase).
    Invalid objects and NaN rows never pass.
    """
    agents = batch.agents
    if r_e is None:  # (B, R) the ego boxes' bounding circles
        r_e = 0.5 * np.hypot(ego[..., 3], ego[..., 4])
    ex, ey = ego[..., 0], ego[..., 1]
    empty = np.zeros(0, dtype=np.int64)
    cols = _near_columns(ex, ey, float(r_e.max()) + agents.max_radius_m, batch)
    if cols is None:
        return empty, empty, empty
    n_b, n_r = ex.shape
    g_n, per = cols.shape[0], n_b // cols.shape[0]
    pad = cols < 0
    fr, cc = frame[None, :, None], np.where(pad, 0, cols)[:, None, :]  # objects gathered once per group
    ox = agents.boxes[fr, cc, 0][:, None]  # (G, 1, R, W)
    oy = agents.boxes[fr, cc, 1][:, None]
    r_o = agents.radius_m[fr, cc][:, None]
    ok = (agents.valid[fr, cc] & ~pad[:, None, :])[:, None]
    shape = (g_n, per, n_r, 1)
    with np.errstate(invalid="ignore"):
        dx = ox - ex.reshape(shape)  # (G, B/G, R, W)
        dy = oy - ey.reshape(shape)
        rs = r_e.reshape(shape) + r_o
        hit = ((dx * dx + dy * dy <= rs * rs) & ok).reshape(n_b, n_r, -1)
    flat = np.flatnonzero(hit)  # np.nonzero(hit)'s order, in a quarter of its time; dx, dy share hit's layout
    row, k = np.divmod(flat, hit.shape[2])
    b, r = np.divmod(row, n_r)
    if b.shape[0] == 0:
        return b, r, k
    n = cols[b // per, k]
    dx, dy = dx.reshape(-1).take(flat), dy.reshape(-1).take(flat)
    c, s = cos[b, r], sin[b, r]
    o = agents.boxes[frame[r], n]
    dc = np.abs(np.cos(o[:, 2]) * c + np.sin(o[:, 2]) * s)  # |cos(yaw_o - yaw_e)|
    ds = np.abs(np.sin(o[:, 2]) * c - np.cos(o[:, 2]) * s)  # |sin(yaw_o - yaw_e)|
    hl, hw = 0.5 * o[:, 3], 0.5 * o[:, 4]
    e = ego[b, r]
    sep_lon = np.abs(dx * c + dy * s) > 0.5 * e[:, 3] + hl * dc + hw * ds
    sep_lat = np.abs(-dx * s + dy * c) > 0.5 * e[:, 4] + hl * ds + hw * dc
    keep = ~(sep_lon | sep_lat)
    return b[keep], r[keep], n[keep]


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


def _object_keys(b: np.ndarray, n: np.ndarray, n_b: int, batch: SceneBatch) -> tuple[np.ndarray, int]:
    """A dense key per (proposal, object of its group) pair, and the key count."""
    width = max(batch.max_objects, 1)
    return b * width + (n - batch.obj_start[batch.obj_group[n]]), n_b * width


def _first_ignored(key_bn: np.ndarray, order: np.ndarray, ignored: np.ndarray, size: int) -> np.ndarray:
    """Per event: the order of the first event of the same (b, n) that went on the ignore list."""
    first = np.full(size, np.inf)
    np.minimum.at(first, key_bn[ignored], order[ignored].astype(np.float64))
    return first[key_bn]


def no_at_fault_collision(
    ev: CollisionEvents, geo: EgoGeometry, area: EgoArea, batch: SceneBatch, cfg: ScorerConfig
) -> np.ndarray:
    """NC per proposal ``(B,)`` in {0, 0.5, 1} (§4.1)."""
    out = np.ones(geo.boxes.shape[0])
    b, n, value = at_fault_events(ev, geo, area, batch, cfg)
    np.minimum.at(out, b, value)
    return out


def at_fault_events(
    ev: CollisionEvents, geo: EgoGeometry, area: EgoArea, batch: SceneBatch, cfg: ScorerConfig
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The collisions NC counts (§4.1): proposal ``(E,)``, object index ``(E,)`` and NC value ``(E,)``."""
    agents = batch.agents
    n_b = geo.boxes.shape[0]
    m = ev.offset_steps == 0
    b, t, n = ev.b[m], ev.t[m], ev.n[m]
    if b.shape[0] == 0:
        return b, n, np.zeros(0)
    with np.errstate(invalid="ignore"):
        stopped_ego = geo.speed_mps[b, t] <= cfg.nc_stopped_speed_mps
        stopped_track = ~agents.is_agent[n] | (agents.first_speed_mps[n] <= cfg.nc_stopped_speed_mps)
        behind = _relative_angle(geo.rear_axle[b, t], geo.boxes[b, t, 2], agents.boxes[t, n, :2]) > np.deg2rad(
            cfg.behind_angle_deg
        )
    lateral_fault = area.multiple_lanes[b, t] | area.non_drivable[b, t]
    # ACTIVE_FRONT (front edge FL -> FR touches the object) decides only the remaining events.
    front = np.zeros(b.shape[0], dtype=bool)
    need = np.flatnonzero(~stopped_ego & ~stopped_track & ~behind & ~lateral_fault)
    if need.shape[0]:
        bn, tn, nn = b[need], t[need], n[need]
        front[need] = segment_hits_box(geo.corners[bn, tn, 0], geo.corners[bn, tn, 3], agents.boxes[tn, nn])
    at_fault = ~stopped_ego & (stopped_track | (~behind & (front | lateral_fault)))
    key, size = _object_keys(b, n, n_b, batch)
    counted = at_fault & (t < _first_ignored(key, t, ~at_fault, size))
    value = np.where(agents.is_agent[n], cfg.nc_agent_value, cfg.nc_static_object_value)
    return b[counted], n[counted], value[counted]


def time_to_collision(
    ev: CollisionEvents, geo: EgoGeometry, area: EgoArea, batch: SceneBatch, cfg: ScorerConfig, last_step: int
) -> np.ndarray:
    """TTC per proposal ``(B,)`` in {0, 1} over ego steps 0..last_step (v1.1: 40, v2: 31) (§4.4)."""
    return time_to_collision_variants(ev, geo, area, batch, cfg, (last_step,))[0]


def time_to_collision_variants(
    ev: CollisionEvents,
    geo: EgoGeometry,
    area: EgoArea,
    batch: SceneBatch,
    cfg: ScorerConfig,
    last_steps: tuple[int, ...],
) -> list[np.ndarray]:
    """:func:`time_to_collision` for several ``last_steps`` sharing the event classification."""
    agents = batch.agents
    n_b = geo.boxes.shape[0]
    b, t, n, d = ev.b, ev.t, ev.n, ev.offset_steps
    if b.shape[0] == 0:
        return [np.ones(n_b) for _ in last_steps]
    moving = geo.speed_mps[b, t] >= cfg.ttc_stopped_speed_mps
    angle = _relative_angle(geo.rear_axle[b, t], geo.boxes[b, t, 2], agents.boxes[t + d, n, :2])
    with np.errstate(invalid="ignore"):
        ahead = angle < np.deg2rad(cfg.ahead_angle_deg)
        behind = angle > np.deg2rad(cfg.behind_angle_deg)
    risky = area.multiple_lanes[b, t] | area.non_drivable[b, t]
    check = moving & ~ahead & ~risky & ~behind  # only these need the rear-axle intersection test
    risky[check] = rear_axle_in_intersection(geo, batch.map, b[check], t[check])
    violation = moving & (ahead | (risky & ~behind))
    ignored = moving & ~violation
    order = t * len(cfg.ttc_offsets_steps) + ev.offset_idx
    key, size = _object_keys(b, n, n_b, batch)
    outs = []
    for last in last_steps:
        m = t <= last
        counted = violation & m & (order < _first_ignored(key, order, ignored & m, size))
        out = np.ones(n_b)
        out[b[counted]] = 0.0
        outs.append(out)
    return outs
