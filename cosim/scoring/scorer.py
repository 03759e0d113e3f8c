"""Per-proposal scoring (NAVSIM ``PDMScorer.score_proposals``) and one-frame plan scoring.

* :func:`score_proposals`: all subscores of B simulated proposals scored together (EP is
  normalised over the B proposals jointly), the v1.1 PDMS and the v2 ``pdm_score`` (no EC, /14).
* :func:`score_plan`: one frame as NAVSIM evaluates it: reference (index 0) + agent (index 1)
  plans tracked by LQR + bicycle from the ego's initial state, scored together; optional human
  penalty filter (§5.8, v2.2 with recompute), EC against the previous frame's simulated plan
  (§5.5; dropped with weights renormalised to 14 when there is none), EPDMS and PDMS.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.control.simulate import plan_to_reference, simulate
from cosim.scoring.collisions import at_fault_events, collision_events, no_at_fault_collision, time_to_collision_variants
from cosim.scoring.comfort import comfort_v1, extended_comfort, history_comfort_groups
from cosim.scoring.compliance import (
    centerline_distance_m,
    drivable_area_compliance,
    driving_direction_variants,
    lane_keeping,
    traffic_light_compliance,
)
from cosim.scoring.config import ScorerConfig
from cosim.scoring.ego_area import compute_ego_area, ego_geometry
from cosim.scoring.progress import ego_progress_v1, ego_progress_v2, raw_progress_m
from cosim.scoring.scene import SceneBatch, ScoringScene

__all__ = ["EPDMS_KEYS", "HUMAN_FILTERED_KEYS", "PDMS_KEYS", "Plan", "PreviousFrame", "at_fault_objects", "score_plan",
           "score_proposal_batch", "score_proposals"]

AREA_CHUNK_STATES = 2048  # states per map query in a batch (its cost is per point; larger ones run out of cache)
EPDMS_KEYS = ("nc", "dac", "ddc", "tlc", "ep", "ttc", "lk", "hc")
PDMS_KEYS = ("nc", "dac", "ep_v1", "ttc_v1", "c", "ddc_v1")
# Columns the human filter may overwrite (everything but the aggregates; EC is never filtered).
HUMAN_FILTERED_KEYS = EPDMS_KEYS


@dataclass(frozen=True, eq=False)
class Plan:
    """Planned rear-axle poses ``(N, 3)`` (x, y, heading; world frame) at t = dt_s·(1..N)."""

    poses: np.ndarray
    dt_s: float


@dataclass(frozen=True, eq=False)
class PreviousFrame:
    """The agent's plan at the previous frame, ``offset_s`` (0 < offset < 0.55 s) earlier, with the
    ego state ``(11,)`` it was tracked from."""

    ego_state: np.ndarray
    plan: Plan
    offset_s: float = 0.5


def score_proposals(
    states: np.ndarray,
    scene: ScoringScene,
    cfg: ScorerConfig = ScorerConfig(),
    history: np.ndarray | None = None,
    v1: bool = True,
) -> dict[str, np.ndarray]:
    """Score B simulated proposals together.

    Args:
        states: ``(B, 41, 11)`` simulated rear-axle states.
        scene: map, objects and red lights.
        history: ``(H, 11)`` past ego states for HC (None: HC = 1).
        v1: also the PDMS v1.1 entries (False: the v2 entries only, all a ranking by ``pdm_score_v2``
            needs; v1's comfort check is a tenth of the call).

    Returns: ``(B,)`` float64 arrays: ``nc dac ddc tlc ep ttc lk hc`` (EPDMS subscores),
    ``multiplicative`` (NC·DAC·DDC·TLC), ``pdm_score_v2`` (= multiplicative·(5EP+5TTC+2LK+2HC)/14),
    ``ep_v1 ttc_v1 c ddc_v1`` (PDMS v1.1 variants), ``multiplicative_v1`` (NC·DAC),
    ``pdm_score_v1`` (= NC·DAC·(5EP+5TTC+2C)/12) and ``progress_m`` (raw centre progress).
    """
    states = np.asarray(states, dtype=np.float64)
    if states.ndim != 3 or states.shape[1:] != (cfg.n_samples, 11):
        raise ValueError(f"states must be (B, {cfg.n_samples}, 11), got {states.shape}")
    out = score_proposal_batch(states[None], SceneBatch.stack([scene]), cfg, [history], v1)
    return {k: v[0] for k, v in out.items()}


def score_proposal_batch(
    states: np.ndarray,
    batch: SceneBatch,
    cfg: ScorerConfig = ScorerConfig(),
    histories: list | None = None,
    v1: bool = True,
) -> dict[str, np.ndarray]:
    """:func:`score_proposals` of G groups at once (each frame of a rollout is one group): the same numbers
    in a few calls instead of G.

    Args:
        states: ``(G, B, 41, 11)``; group g is scored against ``batch``'s scene g, with EP normalised over
            its own B proposals.
        histories: G entries ``(H, 11)`` or None (HC = 1); None: none at all.

    Returns: the keys of :func:`score_proposals`, each ``(G, B)``.
    """
    states = np.asarray(states, dtype=np.float64)
    if states.ndim != 4 or states.shape[2:] != (cfg.n_samples, 11):
        raise ValueError(f"states must be (G, B, {cfg.n_samples}, 11), got {states.shape}")
    n_g, n_b = states.shape[:2]
    if n_g != batch.n_groups:
        raise ValueError(f"{n_g} groups of states for {batch.n_groups} scenes")
    flat = states.reshape(n_g * n_b, *states.shape[2:])
    geo = ego_geometry(flat, cfg)
    area = compute_ego_area(geo, batch.map, AREA_CHUNK_STATES)
    events = collision_events(geo, batch, cfg)
    s_m, dev_m = centerline_distance_m(geo.center, batch.map, n_g)

    out: dict[str, np.ndarray] = {}
    out["nc"] = no_at_fault_collision(events, geo, area, batch, cfg)
    out["dac"] = drivable_area_compliance(area)
    out["ddc"], out["ddc_v1"] = driving_direction_variants(geo, area, cfg)
    out["tlc"] = traffic_light_compliance(geo, area, batch)
    out["ttc"], out["ttc_v1"] = time_to_collision_variants(
        events, geo, area, batch, cfg, (cfg.ttc_v2_last_step, cfg.horizon_steps)
    )
    out["lk"] = lane_keeping(geo, area, dev_m, cfg)
    out["hc"] = history_comfort_groups(flat, [None] * n_g if histories is None else list(histories), cfg)
    out["progress_m"] = raw_progress_m(s_m)
    if v1:
        out["c"] = comfort_v1(flat, cfg)
    out = {k: v.reshape(n_g, n_b) for k, v in out.items()}
    out["multiplicative"] = out["nc"] * out["dac"] * out["ddc"] * out["tlc"]
    out["ep"] = ego_progress_v2(out["progress_m"], out["multiplicative"], cfg)
    w = (cfg.v2_weight_ep, cfg.v2_weight_ttc, cfg.v2_weight_lk, cfg.v2_weight_hc)
    weighted = w[0] * out["ep"] + w[1] * out["ttc"] + w[2] * out["lk"] + w[3] * out["hc"]
    out["pdm_score_v2"] = out["multiplicative"] * weighted / sum(w)
    if not v1:
        return out

    out["multiplicative_v1"] = out["nc"] * out["dac"]
    out["ep_v1"] = ego_progress_v1(out["progress_m"], out["multiplicative_v1"], cfg)
    w1 = (cfg.v1_weight_ep, cfg.v1_weight_ttc, cfg.v1_weight_c, cfg.v1_weight_ddc)
    weighted1 = w1[0] * out["ep_v1"] + w1[1] * out["ttc_v1"] + w1[2] * out["c"] + w1[3] * out["ddc_v1"]
    out["pdm_score_v1"] = out["multiplicative_v1"] * weighted1 / sum(w1)
    return out


def at_fault_objects(states: np.ndarray, scene: ScoringScene, cfg: ScorerConfig = ScorerConfig()) -> list[tuple[str, ...]]:
    """Per proposal of ``(B, 41, 11)`` states: the ids of the objects NC counts an at-fault collision with."""
    states = np.asarray(states, dtype=np.float64)
    geo = ego_geometry(states, cfg)
    area = compute_ego_area(geo, scene.map)
    batch = SceneBatch.stack([scene])
    b, n, _ = at_fault_events(collision_events(geo, batch, cfg), geo, area, batch, cfg)
    return [tuple(sorted({scene.agents.ids[j] for j in n[b == i]})) for i in range(len(states))]


def _simulate_plans(ego_state: np.ndarray, plans: list[Plan], cfg: ScorerConfig) -> np.ndarray:
    """Plans -> ``(len(plans), 41, 11)`` tracked states from ``ego_state``."""
    horizon_s = cfg.horizon_steps * cfg.dt_s
    refs = np.stack([plan_to_reference(ego_state, p.poses, p.dt_s, horizon_s, cfg.dt_s) for p in plans])
    return simulate(refs, ego_state, cfg.dt_s)


def _check_plan(name: str, plan: Plan) -> None:
    poses = np.asarray(plan.poses)
    if poses.ndim != 2 or poses.shape[1] != 3 or poses.shape[0] < 1 or not np.isfinite(poses).all():
        raise ValueError(f"{name}: poses must be a finite (N >= 1, 3) array, got shape {poses.shape}")
    if not plan.dt_s > 0:
        raise ValueError(f"{name}: dt_s must be > 0, got {plan.dt_s}")


def _row(scores: dict[str, np.ndarray], i: int, keys: tuple[str, ...]) -> dict[str, float]:
    return {k: float(scores[k][i]) for k in keys}


def score_plan(
    scene: ScoringScene,
    ego_state: np.ndarray,
    plan: Plan,
    reference: Plan,
    *,
    human: Plan | None = None,
    previous: PreviousFrame | None = None,
    history: np.ndarray | None = None,
    cfg: ScorerConfig = ScorerConfig(),
) -> dict:
    """Score one frame's agent plan like NAVSIM's ``pdm_score`` (B = 2: reference, agent).

    Args:
        ego_state: ``(11,)`` initial rear-axle state (steering, yaw rate, yaw accel normally 0).
        plan / reference / human: see :class:`Plan`; the reference sets the EP normaliser.
        previous: the previous frame's plan for EC (None: EC dropped, denominator 14).
        history: ``(H, 11)`` past ego states for HC.

    Returns: a JSON-able dict (see docs/score-plan.md): ``epdms``, ``pdms``, ``subscores``
    (filtered), ``subscores_raw``, ``pdms_subscores``, ``reference``, ``human``, ``human_filter``,
    ``ec``, ``weights``, ``progress_m``, ``pdm_score_v2``.
    """
    ego = np.asarray(ego_state, dtype=np.float64)
    if ego.shape != (11,) or not np.isfinite(ego).all():
        raise ValueError(f"ego_state must be a finite (11,) state, got shape {ego.shape}")
    _check_plan("plan", plan)
    _check_plan("reference", reference)
    states = _simulate_plans(ego, [reference, plan], cfg)
    scores = score_proposals(states, scene, cfg, history)
    raw = _row(scores, 1, EPDMS_KEYS)
    sub = dict(raw)

    human_out = None
    forgiven: list[str] = []
    if human is not None:
        _check_plan("human", human)
        h_scores = score_proposals(_simulate_plans(ego, [human], cfg), scene, cfg, None)
        human_out = _row(h_scores, 0, EPDMS_KEYS + ("pdm_score_v2", "progress_m"))
        if cfg.human_filter:
            for k in HUMAN_FILTERED_KEYS:
                if human_out[k] == 0.0:
                    sub[k] = 1.0
                    if raw[k] != 1.0:
                        forgiven.append(k)

    ec = None
    if previous is not None:
        _check_plan("previous.plan", previous.plan)
        if not 0.0 < previous.offset_s < cfg.ec_max_frame_offset_s:
            raise ValueError(f"previous.offset_s must be in (0, {cfg.ec_max_frame_offset_s}), got {previous.offset_s}")
        prev_ego = np.asarray(previous.ego_state, dtype=np.float64)
        prev_states = _simulate_plans(prev_ego, [previous.plan], cfg)
        k = int(round(previous.offset_s / cfg.dt_s))
        ec = float(extended_comfort(states[1:2], prev_states, k, cfg)[0])

    weights = {"ep": cfg.v2_weight_ep, "ttc": cfg.v2_weight_ttc, "lk": cfg.v2_weight_lk, "hc": cfg.v2_weight_hc}
    values = {k: sub[k] for k in weights}
    if ec is not None:
        weights["ec"] = cfg.v2_weight_ec
        values["ec"] = ec
    multiplicative = sub["nc"] * sub["dac"] * sub["ddc"] * sub["tlc"]
    epdms = multiplicative * sum(weights[k] * values[k] for k in weights) / sum(weights.values())

    return {
        "epdms": float(epdms),
        "pdms": float(scores["pdm_score_v1"][1]),
        "subscores": {**sub, "ec": ec, "multiplicative": float(multiplicative)},
        "subscores_raw": {**raw, "multiplicative": float(scores["multiplicative"][1])},
        "pdms_subscores": _row(scores, 1, PDMS_KEYS + ("multiplicative_v1",)),
        "pdm_score_v2": float(scores["pdm_score_v2"][1]),
        "reference": _row(scores, 0, EPDMS_KEYS + PDMS_KEYS[2:] + ("pdm_score_v2", "pdm_score_v1")),
        "human": human_out,
        "human_filter": {"applied": human is not None and cfg.human_filter, "forgiven": forgiven},
        "ec": {"computed": ec is not None, "denominator": float(sum(weights.values()))},
        "weights": weights,
        "progress_m": {"agent": float(scores["progress_m"][1]), "reference": float(scores["progress_m"][0])},
    }
