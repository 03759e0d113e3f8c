"""Scoring plans as they would be executed: the one proposal-scoring API of PDM-Closed and of
MomADv2's rule selection.

Each plan is tracked from the real ego state by LQR + bicycle and scored by NAVSIM's scorer against
constant-velocity agents, red on-route connectors as obstacles (PDM-Closed's planning view); the
ranking score leaves out a map multiplier that every proposal fails.
"""

from __future__ import annotations

import numpy as np

from cosim.control import plan_to_reference, simulate
from cosim.scoring.config import ScorerConfig
from cosim.scoring.layers import constant_velocity_batch
from cosim.scoring.progress import ego_progress_v2
from cosim.scoring.scorer import score_proposal_batch
from cosim.types import Observation

SCORE_PROPOSALS = 64  # proposals per scorer call: of 15 / 30 / 64 / 128 / 240, 64 scored PDM-Closed's frames fastest

__all__ = ["score_executed", "score_executed_many", "selection_score"]


def selection_score(scores: dict, cfg: ScorerConfig, renormalise_ep: bool = False) -> np.ndarray:
    """PDM's v2 `pdm_score`, except that a map multiplier (DAC, DDC, TLC) every proposal fails is left
    out of the ranking.

    Such a multiplier carries no information about which proposal is better (e.g. all 15 clip a
    tight roundabout kerb by a few centimetres); PDM-Closed would then take proposal 0 blindly and
    this planner would brake for ever. Deviation from tuplan_garage, documented in docs/scoring.md.

    renormalise_ep: EP is normalised by the best progress among the proposals that pass the multipliers the
    ranking keeps, not NAVSIM's every multiplier (which none passes there, so NAVSIM's EP is 1 for all and a
    crawling proposal ranked with one that drives on). MomADv2's rules; PDM-Closed as before.
    """
    mult = scores["nc"].copy()  # a collision every proposal predicts is never ignored: brake
    for k in ("dac", "ddc", "tlc"):
        m = scores[k]
        if m.max() > 0.0:
            mult = mult * m
    weighted = scores["pdm_score_v2"] / np.maximum(scores["multiplicative"], 1e-12)
    w = (cfg.v2_weight_ep, cfg.v2_weight_ttc, cfg.v2_weight_lk, cfg.v2_weight_hc)
    ep = ego_progress_v2(scores["progress_m"], mult, cfg) if renormalise_ep else scores["ep"]
    plain = (w[0] * ep + w[1] * scores["ttc"] + w[2] * scores["lk"] + w[3] * scores["hc"]) / sum(w)
    weighted = np.where(scores["multiplicative"] > 0, weighted, plain)
    return mult * weighted


def score_executed(obs: Observation, poses: np.ndarray, layers, num_lanes: int, scorer: ScorerConfig,
                   plan_dt_s: float = 0.5, braking_mps2: float | None = None) -> dict:
    """NAVSIM subscores of plans as they would be executed: (N, T, 3) world poses at plan_dt_s, tracked from
    the real ego state by LQR + bicycle, against constant-velocity agents with red on-route connectors as
    obstacles (braking_mps2: agents braking harder keep braking, layers.constant_velocity_agents). Shared by
    PDM-Closed and MomADv2's rule selection."""
    return score_executed_many([obs], np.asarray(poses)[None], layers, num_lanes, scorer, plan_dt_s, braking_mps2)[0]


def score_executed_many(observations: list, poses: np.ndarray, layers, num_lanes: int, scorer: ScorerConfig,
                        plan_dt_s: float = 0.5, braking_mps2: float | None = None) -> list[dict]:
    """score_executed for many frames of one rollout at once: (F, N, T, 3) poses, one observation each.

    One LQR + bicycle call over every distinct proposal of every frame, then one scorer call per about
    SCORE_PROPOSALS of them (cosim.scoring.scorer.score_proposal_batch). A frame's proposals that are the same
    reference bit for bit (PDM-Closed's: about half, its speed factors clipped to one profile; MomADv2's stops and
    modes: one in seven) are tracked and scored once: every subscore of a proposal is its own but EP, whose
    normaliser (the group's best progress) copies do not change. Identical results to scoring frame by frame."""
    F, N = poses.shape[:2]
    horizon_s = scorer.horizon_steps * scorer.dt_s
    egos = np.stack([o.ego_state for o in observations])
    refs = plan_to_reference(np.repeat(egos, N, axis=0),  # each proposal from its frame's ego state
                             np.asarray(poses, dtype=np.float64).reshape(F * N, *poses.shape[2:]), plan_dt_s,
                             horizon_s, scorer.dt_s).reshape(F, N, -1, 3)
    first, inverse = distinct_rows(refs.reshape(F, N, -1))
    counts = [len(u) for u in first]
    init = np.repeat(egos, counts, axis=0)
    states = simulate(np.concatenate([refs[f, u] for f, u in enumerate(first)]), init, scorer.dt_s)
    start = np.concatenate([[0], np.cumsum(counts)])
    lane_states = np.zeros((F, num_lanes), np.int8)
    for f, obs in enumerate(observations):
        lane_states[f, obs.map.lane] = obs.map.tl_state
    red = layers.red_light_mask(lane_states)
    out = []
    for fs in _chunks(counts, SCORE_PROPOSALS):  # ranking: v2 only
        width = max(counts[f] for f in fs)
        # each frame's distinct proposals, padded to the chunk's widest with copies of its first (EP unchanged)
        rows = [start[f] + np.minimum(np.arange(width), counts[f] - 1) for f in fs]
        batch = constant_velocity_batch(layers.smap, [observations[f].agents for f in fs], red[fs], scorer.n_samples,
                                        braking_mps2=braking_mps2)
        got = score_proposal_batch(states[np.stack(rows)], batch, scorer, v1=False)
        out += [{k: v[g][inverse[f]] for k, v in got.items()} for g, f in enumerate(fs)]
    return out


def distinct_rows(x: np.ndarray) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """Per group of (G, N, D) rows: the indices of its distinct rows (bit for bit, first occurrences in order)
    and, per row, the position of its copy among them ((N,) each)."""
    first, inverse = [], []
    for rows in x:
        seen: dict[bytes, int] = {}
        inv = np.array([seen.setdefault(r.tobytes(), len(seen)) for r in rows])
        first.append(np.unique(inv, return_index=True)[1])
        inverse.append(inv)
    return first, inverse


def _chunks(counts: list[int], budget: int) -> list[list[int]]:
    """Consecutive frames whose padded width x count stays within budget proposals (at least one frame each)."""
    out, cur, width = [], [], 0
    for f, c in enumerate(counts):
        if cur and max(width, c) * (len(cur) + 1) > budget:
            out.append(cur)
            cur, width = [], 0
        cur.append(f)
        width = max(width, c)
    if cur:
        out.append(cur)
    return out
