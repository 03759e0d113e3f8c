"""IDM proposals along the route centre line (PDM-Closed's generator, planner-notes §5, navsim-metrics §7).

Everything is batched over proposals (lateral offset × target speed), frames and agents; the only loop is
over the 40 time steps of the 4 s horizon (for a single proposal, on Python floats: `_idm_floats`). Agents are
forecast at constant velocity; red lights on the route are static obstacles at the stop line
(cosim.planners.forecast).
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass

import numpy as np

from cosim.map.route import Route
from cosim.planners import forecast
from cosim.planners.forecast import AgentColumns
from cosim.types import Observation
from cosim.vehicle import PACIFICA


@dataclass(frozen=True)
class IDMConfig:
    min_gap_m: float = 2.0  # PDM uses 1.0; the LQR tracker overshoots a stop by up to ~1 m (navsim-metrics §2.4)
    headway_s: float = 1.5
    accel_max_mps2: float = 1.5
    decel_max_mps2: float = 3.0
    exponent: float = 10.0  # hard-coded in PDM's BatchIDMPolicy
    fallback_speed_mps: float = 15.0
    lead_update_steps: int = 2  # the leading object is re-searched every 2 steps, as in PDM
    corridor_margin_m: float = 0.0


def idm_accel(v: np.ndarray, v0: np.ndarray, gap_m: np.ndarray, v_lead: np.ndarray, cfg: IDMConfig) -> np.ndarray:
    a, b = cfg.accel_max_mps2, cfg.decel_max_mps2
    s_star = cfg.min_gap_m + v * cfg.headway_s + v * (v - v_lead) / (2.0 * np.sqrt(a * b))
    gap = np.maximum(gap_m, cfg.min_gap_m)
    acc = a * (1.0 - (v / np.maximum(v0, 0.1)) ** cfg.exponent - (s_star / gap) ** 2)
    return np.minimum(np.maximum(acc, -b), a)  # np.clip's dispatch costs more than the IDM step


def idm_proposals(route: Route, obs: Observation, s_start_m: float, lateral_offsets_m: np.ndarray,
                  speed_fractions: np.ndarray, steps: int = 40, dt_s: float = 0.1,
                  cfg: IDMConfig = IDMConfig()) -> np.ndarray:
    """(len(offsets) * len(fractions), steps + 1, 3) rear-axle poses at dt_s, offsets major.

    Each proposal follows the centre line shifted by its lateral offset, with IDM speed control
    towards fraction × speed limit behind the nearest obstacle in its corridor.
    """
    return idm_proposals_many(route, [obs], [s_start_m], lateral_offsets_m, speed_fractions, steps, dt_s, cfg)[0]


def idm_proposals_many(route: Route, observations: list[Observation], s_starts_m, lateral_offsets_m: np.ndarray,
                       speed_fractions: np.ndarray, steps: int = 40, dt_s: float = 0.1,
                       cfg: IDMConfig = IDMConfig()) -> np.ndarray:
    """idm_proposals for F independent frames of one route in one time loop: ``(F, Q, steps + 1, 3)``.

    The frames' obstacles are padded to the largest count with obstacles in no corridor; each
    proposal's arithmetic is the one-frame arithmetic (identical poses)."""
    offs1 = np.repeat(np.asarray(lateral_offsets_m, float), len(speed_fractions))
    fracs1 = np.tile(np.asarray(speed_fractions, float), len(lateral_offsets_m))
    F, Q1 = len(observations), len(offs1)
    every = cfg.lead_update_steps
    s_starts = np.asarray(s_starts_m, float).reshape(F)
    v0s = np.array([max(float(o.ego_state[3]), 0.0) for o in observations])
    reach_m = float(np.max(np.abs(offs1))) + PACIFICA.width_m / 2 + cfg.corridor_margin_m
    # each frame's window: 20 m behind the ego to its horizon
    lo = np.maximum(s_starts - 20.0, 0.0)
    hi = s_starts + (np.maximum(v0s, 15.0) * steps * dt_s + 60.0)
    agents = AgentColumns.of([o.agents for o in observations])
    agents = agents.select(forecast.may_reach(route.centerline, *route.centerline.windows(lo, hi), agents, steps * dt_s,
                                              reach_m))
    # the lead is searched at every lead_update_steps-th step only: the obstacles at those instants alone; the
    # padding is an obstacle infinitely far to the side, in no proposal's corridor
    ob_s, ob_lat, ob_hl, ob_hw, ob_v = forecast.forecast_obstacles_many(route, observations, lo, hi, agents, steps, dt_s,
                                                                        every)
    n_max = ob_s.shape[2]
    half_w = PACIFICA.width_m / 2 + cfg.corridor_margin_m
    # agents overlapping the ego now are ignored, as PDM ignores tracks it already collides with
    ego_front0 = (s_starts + PACIFICA.front_length_m)[:, None]
    ego_rear0 = (s_starts - PACIFICA.rear_length_m)[:, None]
    overlapping0 = (np.abs(ob_lat[:, 0]) < half_w + ob_hw[:, 0]) & \
                   (ob_s[:, 0] + ob_hl[:, 0] > ego_rear0) & (ob_s[:, 0] - ob_hl[:, 0] < ego_front0)  # (F, N)
    if F * Q1 <= FLOAT_LOOP_MAX_PROPOSALS:  # one proposal (the IDM planner's): the loop's arithmetic on floats
        s_hist = np.array([_idm_floats(route, float(s_starts[f]), float(v0s[f]), float(offs1[q]), float(fracs1[q]),
                                       (ob_s[f], ob_lat[f], ob_hl[f], ob_hw[f], ob_v[f]), ~overlapping0[f], steps,
                                       dt_s, cfg, half_w) for f in range(F) for q in range(Q1)]).T
        return _poses(route, s_hist, np.tile(offs1, F), F, Q1)
    # (frame, proposal, obstacle) broadcasting: a frame's obstacles are shared by its proposals
    offs, fracs = offs1[None, :, None], fracs1[None, :]
    not_overlapping = ~overlapping0[:, None, :]  # (F, 1, N)
    v = np.repeat(v0s[:, None], Q1, axis=1)  # (F, Q1)
    s = np.repeat(s_starts[:, None], Q1, axis=1)
    s_hist = np.empty((steps + 1, F, Q1))
    s_hist[0] = s
    gap = np.full((F, Q1), np.inf)
    v_lead = np.zeros((F, Q1))
    fi, qi = np.arange(F)[:, None], np.arange(Q1)[None, :]
    for k in range(steps):
        if k % every == 0:
            if n_max == 0:
                gap, v_lead = np.full((F, Q1), np.inf), np.zeros((F, Q1))
            else:
                i = k // every  # the obstacles' instant of step k
                s_k = ob_s[:, None, i]  # (F, 1, N)
                in_corr = np.abs(ob_lat[:, None, i] - offs) < half_w + ob_hw[:, None, i]
                cand = in_corr & (s_k > s[..., None]) & not_overlapping
                g = np.where(cand, (s_k - ob_hl[:, None, i]) - (s[..., None] + PACIFICA.front_length_m), np.inf)
                j = np.argmin(g, axis=2)  # (F, Q1)
                gap = g[fi, qi, j]
                v_lead = np.where(np.isfinite(gap), np.maximum(ob_v[fi, i, j], 0.0), 0.0)
        v0 = fracs * route.speed_limit_at(s)
        a = idm_accel(v, v0, np.where(np.isfinite(gap), gap, 1e6), v_lead, cfg)
        v_new = np.maximum(v + a * dt_s, 0.0)
        s = s + 0.5 * (v + v_new) * dt_s
        v = v_new
        s_hist[k + 1] = s
    return _poses(route, s_hist, np.tile(offs1, F), F, Q1)


def _poses(route: Route, s_hist: np.ndarray, offs: np.ndarray, F: int, Q1: int) -> np.ndarray:
    """(T+1, F, Q1) or (T+1, F * Q1) arc lengths -> (F, Q1, T+1, 3) poses on the centre line shifted by offs."""
    t1 = s_hist.shape[0]
    poses, n = route.centerline.interpolate_with_normals(s_hist.reshape(t1, F * Q1).T)  # (F * Q1, T+1, 3)
    poses[..., :2] += offs[:, None, None] * n
    return poses.reshape(F, Q1, t1, 3)


# up to this many proposals the time loop runs on Python floats: the same operations in the same order, so the same
# bits (tests/test_idm_floats.py). Measured on the junction replay: the IDM planner's one proposal 8.1-9.6 -> 3.0-5.4
# ms a plan; PDM-Closed's 15 on floats would be slower (38 against 26 ms a plan: numpy's step costs per call)
FLOAT_LOOP_MAX_PROPOSALS = 1


def _idm_floats(route: Route, s: float, v: float, off: float, frac: float, obstacles: tuple, not_overlapping: np.ndarray,
                steps: int, dt_s: float, cfg: IDMConfig, half_w: float) -> list:
    """idm_proposals_many's time loop for one proposal on floats: its arc lengths at the steps+1 instants.
    obstacles: its frame's s, lat, half_long, half_lat, v_long at every lead_update_steps-th step ((T, N) each);
    not_overlapping (N,)."""
    ob_s, ob_lat, ob_hl, ob_hw, ob_v = obstacles
    n_ob = ob_s.shape[1]
    free = not_overlapping.tolist()
    lane_s, lane_v = route.lane_s_m.tolist(), route.lane_speed_mps.tolist()
    last_lane = len(lane_s) - 1
    a, b, every = cfg.accel_max_mps2, cfg.decel_max_mps2, cfg.lead_update_steps
    neg_b = -b
    root = 2.0 * np.sqrt(a * b)  # idm_accel's grouping
    min_gap, headway, expo, front = cfg.min_gap_m, cfg.headway_s, cfg.exponent, PACIFICA.front_length_m
    inf, power = float("inf"), np.power  # numpy's own power, as idm_accel's array call rounds
    gap, v_lead = inf, 0.0
    out = [s]
    for k in range(steps):
        if k % every == 0:
            gap, j, i_ob = inf, 0, k // every
            if n_ob:
                sk, lat, hl, hw = ob_s[i_ob].tolist(), ob_lat[i_ob].tolist(), ob_hl[i_ob].tolist(), ob_hw[i_ob].tolist()
                ahead = s + front
                for i in range(n_ob):  # np.argmin: the first of the smallest gaps
                    if free[i] and sk[i] > s and abs(lat[i] - off) < half_w + hw[i]:
                        g = (sk[i] - hl[i]) - ahead
                        if g < gap:
                            gap, j = g, i
            v_lead = max(float(ob_v[i_ob, j]), 0.0) if gap != inf else 0.0
        # each clip as builtin min / max decide it (max(x, lo) keeps x unless lo > x), without their calls
        i_lane = bisect.bisect_right(lane_s, s) - 1
        if 0 > i_lane:
            i_lane = 0
        if last_lane < i_lane:
            i_lane = last_lane
        v0 = frac * lane_v[i_lane]
        if 0.1 > v0:
            v0 = 0.1
        g_m = gap if gap != inf else 1e6
        if min_gap > g_m:
            g_m = min_gap
        s_star = min_gap + v * headway + v * (v - v_lead) / root
        q = s_star / g_m
        acc = a * (1.0 - float(power(v / v0, expo)) - q * q)
        if neg_b > acc:
            acc = neg_b
        if a < acc:
            acc = a
        v_new = v + acc * dt_s
        if 0.0 > v_new:
            v_new = 0.0
        s = s + 0.5 * (v + v_new) * dt_s
        v = v_new
        out.append(s)
    return out
