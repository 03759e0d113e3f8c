"""Per-frame scoring of a finished rollout, in NAVSIM's two views (issue #3).

1. pseudo-simulation: each 2 Hz frame's plan is tracked by LQR + bicycle for 4 s from that frame's
   ego state and scored against what the agents actually did in the rollout over those 4 s;
2. closed loop: the same subscores over what the ego actually executed in the 4 s after the frame.

The EP normaliser of both is PDM-Closed's plan from the same state, re-planned here from the
recorded frame (so re-scoring needs no SUMO). The human for the penalty filter is the `expert`
rollout of the same scenario and seed, matched by route progress and rebased onto the ego's pose.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.control import plan_to_reference, simulate
from cosim.evaluation.layers import agents_from_frames, scoring_map
from cosim.map.netmap import MapData
from cosim.observation import LaneLights, ObservationBuilder
from cosim.planners.pdm import PDMClosedPlanner
from cosim.rollout import RolloutLog
from cosim.scoring.comfort import extended_comfort
from cosim.scoring.config import ScorerConfig
from cosim.scoring.scene import ScoringScene
from cosim.scoring.progress import ego_progress_v1, ego_progress_v2
from cosim.scoring.scorer import EPDMS_KEYS, score_proposals

HISTORY_STEPS = 15  # NAVSIM's past trajectory: states at -1.5 ... -0.2 s (14 of them)
PLAN_STRIDE = 5  # steps between planning frames


@dataclass(frozen=True)
class FrameScores:
    """Per-frame subscores of one view, (F,) arrays keyed like NAVSIM's columns."""

    time_s: np.ndarray
    values: dict


def executed_plans(ego: np.ndarray, steps: np.ndarray, n_poses: int) -> tuple[np.ndarray, np.ndarray]:
    """What the ego did after each frame, as plans: (F, n_poses, 3) poses at 0.5 s and (F, n_poses) validity."""
    idx = steps[:, None] + PLAN_STRIDE * np.arange(1, n_poses + 1)[None]
    valid = idx < len(ego)
    return ego[np.minimum(idx, len(ego) - 1)][..., :3], valid


def human_plans(log: RolloutLog, expert: RolloutLog, steps: np.ndarray, n_poses: int = 8) -> np.ndarray | None:
    """(F, n_poses, 3) the expert's future from where it was at the ego's route progress, rebased on the ego."""
    pe = np.asarray(expert.progress_m)
    ee = np.asarray(expert.ego)
    p = np.asarray(log.progress_m)[steps]
    j = np.minimum(np.searchsorted(pe, p), len(pe) - 1)
    fut, _ = executed_plans(ee, j, n_poses)
    o_e, o = ee[j, :3], np.asarray(log.ego)[steps, :3]
    c, s = np.cos(o_e[:, 2]), np.sin(o_e[:, 2])
    d = fut[..., :2] - o_e[:, None, :2]
    lx, ly = c[:, None] * d[..., 0] + s[:, None] * d[..., 1], -s[:, None] * d[..., 0] + c[:, None] * d[..., 1]
    c2, s2 = np.cos(o[:, 2]), np.sin(o[:, 2])
    wx = o[:, None, 0] + c2[:, None] * lx - s2[:, None] * ly
    wy = o[:, None, 1] + s2[:, None] * lx + c2[:, None] * ly
    return np.stack([wx, wy, fut[..., 2] - o_e[:, None, 2] + o[:, None, 2]], -1)


def _aggregate(sub: dict, ec: np.ndarray, has_ec: np.ndarray, cfg: ScorerConfig) -> np.ndarray:
    """EPDMS per frame: NC·DAC·DDC·TLC·(5EP+5TTC+2LK+2HC+2EC)/16, EC dropped (/14) where undefined."""
    w = cfg.v2_weight_ep * sub["ep"] + cfg.v2_weight_ttc * sub["ttc"] + cfg.v2_weight_lk * sub["lk"] + cfg.v2_weight_hc * sub["hc"]
    den = cfg.v2_weight_ep + cfg.v2_weight_ttc + cfg.v2_weight_lk + cfg.v2_weight_hc
    w = np.where(has_ec, w + cfg.v2_weight_ec * np.nan_to_num(ec), w)
    den = np.where(has_ec, den + cfg.v2_weight_ec, den)
    return sub["nc"] * sub["dac"] * sub["ddc"] * sub["tlc"] * w / den


def _pairwise_progress(view: dict, i: int, out: dict, j: int, cfg: ScorerConfig) -> None:
    """EP (v2 and v1.1) and the v1.1 PDMS of proposal j normalised against the reference (index 0) alone."""
    pair = [0, j]
    view["ep"][i] = ego_progress_v2(out["progress_m"][pair], out["multiplicative"][pair], cfg)[1]
    ep1 = ego_progress_v1(out["progress_m"][pair], out["multiplicative_v1"][pair], cfg)[1]
    view["ep_v1"][i] = ep1
    w = (cfg.v1_weight_ep, cfg.v1_weight_ttc, cfg.v1_weight_c, cfg.v1_weight_ddc)
    weighted = w[0] * ep1 + w[1] * out["ttc_v1"][j] + w[2] * out["c"][j] + w[3] * out["ddc_v1"][j]
    view["pdm_score_v1"][i] = out["multiplicative_v1"][j] * weighted / sum(w)


def score_frames(log: RolloutLog, m: MapData, expert: RolloutLog | None = None,
                 cfg: ScorerConfig = ScorerConfig(), references: np.ndarray | None = None) -> dict:
    """Both views for every planning frame that has 4 s of rollout after it.

    references: (F, 8, 3) PDM-Closed plans of these frames from an earlier scoring of the same
    rollout (a recording stores them), so that re-scoring need not re-plan; None plans them here.
    """
    route = log.route
    layers = scoring_map(m, route)
    ego = np.asarray(log.ego)
    S, T = len(ego), cfg.n_samples
    lights = LaneLights(m)
    lane_states = np.stack([lights.lane_states(t) for t in log.tls])
    red = layers.red_light_mask(lane_states)
    frames = [f for f in log.frames if f.step + T - 1 < S]
    if not frames:
        return {"n_frames": 0}
    steps = np.array([f.step for f in frames])
    is_expert = frames[0].plan_poses is None
    plans = executed_plans(ego, steps, 8)[0] if is_expert else [f.plan_poses for f in frames]

    if references is not None and len(references) == len(frames):
        refs = list(np.asarray(references, dtype=float))
    else:
        pdm = PDMClosedPlanner(scorer=cfg, plan_steps=cfg.horizon_steps)  # the EP reference needs only 4 s
        pdm.reset(m, route, log.seed)
        builder = ObservationBuilder(m, route)
        refs = []
        for f, k in zip(frames, steps):
            obs = builder.build(f.frame_id, f.prev_frame_id, log.times_s[k], ego[k], ego[max(0, k - 19):k + 1],
                                log.agents[k], log.tls[k], log.progress_m[k])
            refs.append(pdm.plan(obs).poses)
    humans = human_plans(log, expert, steps) if expert is not None and not is_expert else None

    horizon = cfg.horizon_steps * cfg.dt_s
    groups = [refs, plans] + ([list(humans)] if humans is not None else [])
    init = np.concatenate([ego[steps]] * len(groups))
    ref_poses = np.stack([plan_to_reference(ego[k], p, 0.5, horizon, cfg.dt_s) for g in groups for k, p in zip(steps, g)])
    sim = simulate(ref_poses, init, cfg.dt_s).reshape(len(groups), len(frames), T, -1)

    keys = EPDMS_KEYS + ("c", "ep_v1", "ttc_v1", "pdm_score_v1", "progress_m")
    ps = {k: np.zeros(len(frames)) for k in keys}
    cl = {k: np.zeros(len(frames)) for k in keys}
    hum = {k: np.ones(len(frames)) for k in EPDMS_KEYS}
    for i, k in enumerate(steps):
        scene = ScoringScene(layers.smap, agents_from_frames(log.agents[k:k + T], red[k:k + T], T))
        hist = ego[max(0, k - HISTORY_STEPS):max(0, k - 1)] if k >= HISTORY_STEPS else None
        # one scorer call for [reference, tracked plan, executed, (human)]: only EP couples proposals,
        # so it is re-normalised per pair (reference, candidate) exactly as NAVSIM scores two at a time
        group = [sim[0, i], sim[1, i], ego[k:k + T]] + ([sim[2, i]] if humans is not None else [])
        out = score_proposals(np.stack(group), scene, cfg, hist)
        for view, j in ((ps, 1), (cl, 2)):
            for key in keys:
                view[key][i] = out[key][j]
            _pairwise_progress(view, i, out, j, cfg)
        if humans is not None:
            for key in EPDMS_KEYS:
                hum[key][i] = out[key][3]
            hum["hc"][i] = 1.0  # the human is scored without a past (NAVSIM): its HC is 1
    # EC between consecutive frames' simulated plans (both views share it: the executed trajectory
    # of two overlapping windows is one trajectory, so its own EC would always be 1)
    consecutive = np.r_[False, np.diff(steps) == PLAN_STRIDE]
    ec = np.full(len(frames), np.nan)
    if consecutive.any():
        i = np.flatnonzero(consecutive)
        ec[i] = extended_comfort(sim[1, i], sim[1, i - 1], PLAN_STRIDE, cfg)
    out = {"time_s": np.asarray(log.times_s)[steps], "steps": steps, "consecutive": consecutive}
    for name, view in (("pseudo_sim", ps), ("closed_loop", cl)):
        raw = {k: view[k].copy() for k in EPDMS_KEYS}
        filt = {k: np.where(hum[k] == 0.0, 1.0, raw[k]) for k in EPDMS_KEYS} if humans is not None else raw
        v = dict(filt)
        v["ec"] = ec
        v["epdms"] = _aggregate(filt, ec, consecutive, cfg)
        v["pdms"] = view["pdm_score_v1"]
        v["c"], v["ep_v1"], v["ttc_v1"], v["progress_m"] = view["c"], view["ep_v1"], view["ttc_v1"], view["progress_m"]
        v["raw"] = raw
        out[name] = v
    out["human"] = hum if humans is not None else None
    out["plans"] = np.asarray(plans)
    out["layers"], out["red"] = layers, red  # reused by the scenario-level red-light count
    out["reference_plans"] = np.asarray(refs)
    return out
