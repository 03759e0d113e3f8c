"""Per-frame scoring of a finished rollout, in NAVSIM's two views.

1. pseudo-simulation: each 2 Hz frame's plan is tracked by LQR + bicycle for 4 s from that frame's
   ego state and scored against what the agents actually did in the rollout over those 4 s;
2. closed loop: the same subscores over what the ego actually executed in the 4 s after the frame.

The EP normaliser of both is PDM-Closed's plan from the same state, re-planned here from the
recorded frame (so re-scoring needs no SUMO).

The human for the penalty filter (``human="expert"``, the default) is the `expert` rollout of the
same scenario and seed at the same route progress, with its own states in its own world: a
subscore is forgiven only where the expert itself failed it at that place (a map artefact, a queue
it also waited in). Closed-loop NC is never forgiven: a contact the ego really had is not a false
positive. ``human="rebased"`` is the earlier human (the expert's future rebased onto the ego's
pose and tracked from the ego's state), kept as an explicit option; ``human="none"`` scores raw.

Every rollout is judged over its whole nominal duration: when a run fails (it left the road, SUMO
removed the ego, the planner failed) every planning frame of the nominal duration that has no
complete 4 s window is a failed frame (every subscore 0). A run that completed its route simply
has no frames after its end.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cosim.control import plans_to_reference, simulate
from cosim.scoring.layers import RolloutAgents, scoring_map
from cosim.map.netmap import MapData
from cosim.observation import LaneLights, ObservationBuilder
from cosim.planners.pdm import PDMClosedPlanner
from cosim.rollout_log import RolloutLog
from cosim.scoring.comfort import extended_comfort
from cosim.scoring.config import ScorerConfig
from cosim.scoring.progress import ego_progress_v1, ego_progress_v2
from cosim.scoring.scene import ScoringScene
from cosim.scoring.scorer import EPDMS_KEYS, at_fault_objects, score_proposal_batch

HISTORY_STEPS = 15  # NAVSIM's past trajectory: states at -1.5 ... -0.2 s (14 of them)
PLAN_STRIDE = 5  # steps between planning frames
PLAN_DT_S = 0.5  # spacing of the reference's, the expert's executed and the rebased human's poses
HUMAN_MODES = ("expert", "rebased", "none")
COMPLETED_ENDS = ("time limit reached", "route completed")  # every other end of a rollout is a failure
CLOSED_LOOP_UNFILTERED = ("nc",)  # never forgiven in the closed-loop view
FRAME_KEYS = EPDMS_KEYS + ("c", "ep_v1", "ttc_v1", "pdm_score_v1", "progress_m")


@dataclass(frozen=True)
class FrameScores:
    """Per-frame subscores of one view, (F,) arrays keyed like NAVSIM's columns."""

    time_s: np.ndarray
    values: dict


def run_failed(log: RolloutLog) -> bool:
    """True when the rollout ended before its nominal duration for any reason but completing its route."""
    return log.end_reason not in COMPLETED_ENDS


def nominal_frame_steps(log: RolloutLog, cfg: ScorerConfig = ScorerConfig()) -> np.ndarray:
    """Steps of every planning frame whose 4 s window fits in the run's nominal duration."""
    n = int(round(log.nominal_s / cfg.dt_s)) if log.nominal_s else len(log.ego) - 1
    return np.arange(0, n - cfg.horizon_steps + 1, PLAN_STRIDE)


def executed_plans(ego: np.ndarray, steps: np.ndarray, n_poses: int) -> tuple[np.ndarray, np.ndarray]:
    """What the ego did after each frame, as plans: (F, n_poses, 3) poses at 0.5 s and (F, n_poses) validity."""
    idx = steps[:, None] + PLAN_STRIDE * np.arange(1, n_poses + 1)[None]
    valid = idx < len(ego)
    return ego[np.minimum(idx, len(ego) - 1)][..., :3], valid


def expert_index(log: RolloutLog, expert: RolloutLog, steps: np.ndarray) -> np.ndarray:
    """(F,) the first instant of the expert rollout at or beyond the ego's route progress at each step."""
    return expert_index_at(expert, np.asarray(log.progress_m)[steps])


def expert_index_at(expert: RolloutLog, progress_m: np.ndarray) -> np.ndarray:
    """(F,) the first instant of the expert rollout at or beyond each route progress."""
    return np.searchsorted(np.asarray(expert.progress_m), np.asarray(progress_m))


def human_plans(log: RolloutLog, expert: RolloutLog, steps: np.ndarray, n_poses: int = 8) -> np.ndarray:
    """(F, n_poses, 3) the expert's future from where it was at the ego's route progress, rebased on the ego."""
    ee = np.asarray(expert.ego)
    j = np.minimum(expert_index(log, expert, steps), len(ee) - 1)
    fut, _ = executed_plans(ee, j, n_poses)
    o_e, o = ee[j, :3], np.asarray(log.ego)[steps, :3]
    c, s = np.cos(o_e[:, 2]), np.sin(o_e[:, 2])
    d = fut[..., :2] - o_e[:, None, :2]
    lx, ly = c[:, None] * d[..., 0] + s[:, None] * d[..., 1], -s[:, None] * d[..., 0] + c[:, None] * d[..., 1]
    c2, s2 = np.cos(o[:, 2]), np.sin(o[:, 2])
    wx = o[:, None, 0] + c2[:, None] * lx - s2[:, None] * ly
    wy = o[:, None, 1] + s2[:, None] * lx + c2[:, None] * ly
    return np.stack([wx, wy, fut[..., 2] - o_e[:, None, 2] + o[:, None, 2]], -1)


def red_mask(log: RolloutLog, m: MapData, layers, k0: int = 0, k1: int | None = None) -> np.ndarray:
    """(S, P) red on-route connector polygons of this rollout at every instant (instants k0 .. k1 - 1 only, when
    given: the rows are per instant)."""
    return layers.red_light_mask(LaneLights(m).lane_states_many(log.tls[k0:k1]))


class ExpertVerdicts:
    """What the expert itself scored at a route progress: its own executed 4 s window in its own world,
    scored alone and without a past (NAVSIM's human: EP = HC = 1). Each expert instant is scored once
    (the ego often waits where the expert passed once), so frames may be asked for in any number of calls."""

    def __init__(self, expert: RolloutLog, m: MapData, route, cfg: ScorerConfig = ScorerConfig()):
        self.expert, self.m, self.route, self.cfg = expert, m, route, cfg
        self.ee = np.asarray(expert.ego)
        self._scene = None
        self._cache: dict[int, dict] = {}

    def at(self, progress_m: np.ndarray) -> tuple[dict, np.ndarray]:
        """(F,) subscores at these route progresses and (F,) whether the expert had a whole window there
        (elsewhere nothing is forgiven)."""
        T, ee = self.cfg.n_samples, self.ee
        j = expert_index_at(self.expert, progress_m)
        has = j + T - 1 < len(ee)
        hum = {k: np.ones(len(j)) for k in EPDMS_KEYS}
        if not has.any():
            return hum, has
        if self._scene is None:  # a salvaged recording may lack the expert's route
            layers = scoring_map(self.m, self.expert.route or self.route)
            self._scene = (layers, red_mask(self.expert, self.m, layers), RolloutAgents(self.expert.agents))
        layers, red, table = self._scene
        new = sorted({int(k) for k in j[has]} - set(self._cache))
        for c in range(0, len(new), 32):  # one scorer call per 32 instants
            ks = new[c:c + 32]
            batch = table.window_batch(layers.smap, np.array(ks), red, 0, T)
            out = score_proposal_batch(np.stack([ee[k:k + T] for k in ks])[:, None], batch, self.cfg)
            for g, k in enumerate(ks):
                self._cache[k] = {key: float(out[key][g, 0]) for key in EPDMS_KEYS}
        for i in np.flatnonzero(has):
            k = int(j[i])
            for key in EPDMS_KEYS:
                hum[key][i] = self._cache[k][key]
        hum["ep"][:] = 1.0  # scored alone: its own progress is the normaliser
        hum["hc"][:] = 1.0  # no past
        return hum, has


def expert_verdicts(log: RolloutLog, expert: RolloutLog, m: MapData, steps: np.ndarray,
                    cfg: ScorerConfig) -> tuple[dict, np.ndarray]:
    """ExpertVerdicts at the ego's route progress of each step: (F,) subscores and (F,) has-a-window."""
    return ExpertVerdicts(expert, m, log.route, cfg).at(np.asarray(log.progress_m)[steps])


def concat_verdicts(parts: list) -> tuple[dict, np.ndarray]:
    """ExpertVerdicts.at results of consecutive chunks of frames, as one."""
    if not parts:
        return {k: np.ones(0) for k in EPDMS_KEYS}, np.zeros(0, bool)
    return {k: np.concatenate([p[0][k] for p in parts]) for k in EPDMS_KEYS}, np.concatenate([p[1] for p in parts])


def _aggregate(sub: dict, ec: np.ndarray, has_ec: np.ndarray, cfg: ScorerConfig) -> np.ndarray:
    """EPDMS per frame: NC·DAC·DDC·TLC·(5EP+5TTC+2LK+2HC+2EC)/16, EC dropped (/14) where undefined."""
    w = cfg.v2_weight_ep * sub["ep"] + cfg.v2_weight_ttc * sub["ttc"] + cfg.v2_weight_lk * sub["lk"] + cfg.v2_weight_hc * sub["hc"]
    den = cfg.v2_weight_ep + cfg.v2_weight_ttc + cfg.v2_weight_lk + cfg.v2_weight_hc
    w = np.where(has_ec, w + cfg.v2_weight_ec * np.nan_to_num(ec), w)
    den = np.where(has_ec, den + cfg.v2_weight_ec, den)
    return sub["nc"] * sub["dac"] * sub["ddc"] * sub["tlc"] * w / den


def _pairwise_progress(view: dict, out: dict, j: int, cfg: ScorerConfig) -> None:
    """EP (v2 and v1.1) and the v1.1 PDMS of proposal j of every frame ((F, B) scores) normalised against
    the frame's reference (index 0) alone."""
    pair = [0, j]
    view["ep"] = ego_progress_v2(out["progress_m"][:, pair], out["multiplicative"][:, pair], cfg)[:, 1]
    ep1 = ego_progress_v1(out["progress_m"][:, pair], out["multiplicative_v1"][:, pair], cfg)[:, 1]
    view["ep_v1"] = ep1
    w = (cfg.v1_weight_ep, cfg.v1_weight_ttc, cfg.v1_weight_c, cfg.v1_weight_ddc)
    weighted = w[0] * ep1 + w[1] * out["ttc_v1"][:, j] + w[2] * out["c"][:, j] + w[3] * out["ddc_v1"][:, j]
    view["pdm_score_v1"] = out["multiplicative_v1"][:, j] * weighted / sum(w)


FRAME_BLOCK = 64  # frames scored together here (one PDM-Closed call for their EP reference); any batching gives the
# same bits (every batched computation is row by row: cosim.arrays.row_product; tests/evaluation/test_rollout_scores.py).
# The tracker's ~100 numpy calls a step cost the same for 240 proposals as for 960: a 60 s junction rollout's scoring,
# in process, 3.9 ms a frame in blocks of 16, 3.6 in 32, 3.3 in 64 and 128 (min of 4 rounds)


def frame_inputs(log: RolloutLog, frame, k: int) -> tuple:
    """What an observation of planning frame `frame` (at step k) is built from, as the rollout built it."""
    ego = log.ego
    return (frame.frame_id, frame.prev_frame_id, log.times_s[k], np.asarray(ego[k]),
            np.asarray(ego[max(0, k - 19):k + 1]), log.agents[k], log.tls[k], log.progress_m[k])


class ReferencePlanner:
    """PDM-Closed's 4 s plan from each frame's inputs (:func:`frame_inputs`), FRAME_BLOCK frames per call (each
    frame's plan the same bits however the frames are batched: the expert reference's process plans them as
    the rollout streams them, cosim.expert_reference). Built once for many calls (its scoring map: ~3 ms)."""

    def __init__(self, m: MapData, route, seed: int, cfg: ScorerConfig = ScorerConfig()):
        self.pdm = PDMClosedPlanner(scorer=cfg, plan_steps=cfg.horizon_steps)
        self.pdm.reset(m, route, seed)
        self.builder = ObservationBuilder(m, route)

    def __call__(self, inputs: list) -> list:
        out = []
        for i in range(0, len(inputs), FRAME_BLOCK):
            obs = [self.builder.build(*x) for x in inputs[i:i + FRAME_BLOCK]]
            out += [p.poses for p in self.pdm.plan_many(obs)]  # every frame's proposals tracked and mapped at once
        return out


def reference_plans(m: MapData, route, seed: int, inputs: list, cfg: ScorerConfig = ScorerConfig()) -> list:
    """ReferencePlanner's plans, for one call."""
    return ReferencePlanner(m, route, seed, cfg)(inputs)


def _reference_plans(log: RolloutLog, m: MapData, frames: list, steps: np.ndarray, cfg: ScorerConfig) -> list:
    """PDM-Closed's 4 s plan re-planned from each recorded frame (the EP normaliser)."""
    return reference_plans(m, log.route, log.seed, [frame_inputs(log, f, int(k)) for f, k in zip(frames, steps)], cfg)


def _append_failed(view: dict, n: int) -> None:
    for k in list(view):
        view[k] = np.concatenate([view[k], np.zeros(n)])


def score_frame_block(log: RolloutLog, m: MapData, layers, frames: list, plans: list, refs: list, cfg: ScorerConfig,
                      rebased: np.ndarray | None = None, red: np.ndarray | None = None) -> dict:
    """Both views of consecutive scored frames (each with its whole 4 s window in `log`): what score_frames
    computes frame by frame, for any number of frames at once (FRAME_BLOCK here; beside the rollout whatever the
    stream brings, cosim.expert_reference: the same bits either way).

    plans / refs / rebased: the frames' plan poses, EP reference plans and (rebased human) plans at their own
    spacing; red: (S, P) red connectors of the whole log (None: computed for the block's instants).
    Returns ps / cl (FRAME_KEYS -> (F,)), human ((F,) rebased human's subscores, or None), plan_states
    (F, T, 11) the tracked plans (for EC), at_fault (set of agent ids the ego really hit, at fault)."""
    T, n = cfg.n_samples, len(frames)
    ego = np.asarray(log.ego)
    steps = np.array([f.step for f in frames], int)
    k0, k1 = int(steps[0]), int(steps[-1]) + T  # the block's instants
    off = 0
    if red is None:
        red, off = red_mask(log, m, layers, k0, k1), k0
    is_expert = frames[0].plan_poses is None
    horizon = cfg.horizon_steps * cfg.dt_s
    groups = [refs, plans] + ([list(rebased)] if rebased is not None else [])
    init = np.concatenate([ego[steps]] * len(groups))
    dts = [[PLAN_DT_S] * n, [PLAN_DT_S if is_expert else f.plan_dt_s for f in frames]] + \
        ([[PLAN_DT_S] * n] if rebased is not None else [])  # each plan at its own spacing
    ref_poses = plans_to_reference(init, [p for g in groups for p in g],
                                   [dt for gd in dts for dt in gd], horizon, cfg.dt_s)
    sim = simulate(ref_poses, init, cfg.dt_s).reshape(len(groups), n, T, -1)
    table = RolloutAgents(log.agents[k0:k1])  # one scatter per instant; each window is a slice
    scenes = table.window_batch(layers.smap, steps - k0, red, k0 - off, T)
    hist = [ego[k - HISTORY_STEPS:k - 1] if k >= HISTORY_STEPS else None for k in steps]
    # one scorer call for every frame's [reference, tracked plan, executed, (rebased human)]: only EP couples
    # proposals, so it is re-normalised per pair (reference, candidate) as NAVSIM scores two at a time
    executed = np.stack([ego[k:k + T] for k in steps])
    group = np.concatenate([sim[0][:, None], sim[1][:, None], executed[:, None]]
                           + ([sim[2][:, None]] if rebased is not None else []), axis=1)
    out = score_proposal_batch(group, scenes, cfg, hist)
    ps = {k: out[k][:, 1].copy() for k in FRAME_KEYS}
    cl = {k: out[k][:, 2].copy() for k in FRAME_KEYS}
    for view, j in ((ps, 1), (cl, 2)):
        _pairwise_progress(view, out, j, cfg)
    at_fault: set[str] = set()
    for i in np.flatnonzero(out["nc"][:, 2] < 1.0):  # who the ego really hit, at fault
        k = int(steps[i])
        scene = ScoringScene(layers.smap, table.window(k - k0, red[k - off:k - off + T], T))
        at_fault.update(at_fault_objects(executed[i][None], scene, cfg)[0])
    hum = None
    if rebased is not None:
        hum = {k: out[k][:, 3].copy() for k in EPDMS_KEYS}
        hum["hc"][:] = 1.0  # the human is scored without a past (NAVSIM): its HC is 1
    return {"ps": ps, "cl": cl, "human": hum, "plan_states": sim[1], "at_fault": at_fault}


def concat_blocks(blocks: list) -> dict:
    """score_frame_block results of consecutive blocks, as one."""
    cat = np.concatenate
    out = {v: {k: cat([b[v][k] for b in blocks]) for k in FRAME_KEYS} for v in ("ps", "cl")}
    out["human"] = None if blocks[0]["human"] is None else {k: cat([b["human"][k] for b in blocks]) for k in EPDMS_KEYS}
    out["plan_states"] = cat([b["plan_states"] for b in blocks])
    out["at_fault"] = set().union(*(b["at_fault"] for b in blocks))
    return out


def score_frames(log: RolloutLog, m: MapData, expert: RolloutLog | None = None,
                 cfg: ScorerConfig = ScorerConfig(), references: np.ndarray | None = None,
                 human: str = "expert", verdicts: tuple | None = None, blocks: dict | None = None) -> dict:
    """Both views for every planning frame of the nominal duration (see the module docstring).

    references: (F, 8, 3) PDM-Closed plans of the scored frames from an earlier scoring of the same
    rollout (a recording stores them), so that re-scoring need not re-plan; None plans them here.
    human: "expert" | "rebased" | "none" (the penalty filter's human; needs `expert`).
    verdicts: the expert's (subscores, has-a-window) at the scored frames, already computed (ExpertVerdicts
    beside the rollout); None or another length: computed here.
    blocks: both views of the scored frames, already computed (concat_blocks of score_frame_block, beside the
    rollout, from the same references); None, another length or a rebased human: computed here.
    """
    if human not in HUMAN_MODES:
        raise ValueError(f"human must be one of {HUMAN_MODES}, got {human!r}")
    route = log.route
    layers = scoring_map(m, route)
    ego = np.asarray(log.ego)
    S, T = len(ego), cfg.n_samples
    red = red_mask(log, m, layers)
    frames = [f for f in log.frames if f.step + T - 1 < S]
    failed = run_failed(log)
    nominal = nominal_frame_steps(log, cfg)
    steps = np.array([f.step for f in frames], int)
    failed_steps = nominal[nominal > (steps.max() if len(steps) else -1)] if failed else np.zeros(0, int)
    if not frames and not len(failed_steps):
        return {"n_frames": 0}
    is_expert = bool(log.frames) and log.frames[0].plan_poses is None
    use_human = expert is not None and not is_expert and human != "none" and cfg.human_filter
    keys = FRAME_KEYS
    ps = {k: np.zeros(len(frames)) for k in keys}
    cl = {k: np.zeros(len(frames)) for k in keys}
    hum = {k: np.ones(len(frames)) for k in EPDMS_KEYS}
    has_human = np.zeros(len(frames), bool)
    plans, refs = [], []
    ec = np.full(len(frames), np.nan)
    at_fault: set[str] = set()
    consecutive = np.r_[False, np.diff(steps) == PLAN_STRIDE] if len(steps) else np.zeros(0, bool)
    if frames:
        plans = executed_plans(ego, steps, 8)[0] if is_expert else [f.plan_poses for f in frames]
        if references is not None and len(references) == len(frames):
            refs = list(np.asarray(references, dtype=float))
        else:
            refs = _reference_plans(log, m, frames, steps, cfg)
        rebased = human_plans(log, expert, steps) if use_human and human == "rebased" else None
        if use_human and human == "expert":
            if verdicts is not None and len(verdicts[1]) == len(frames):
                hum, has_human = verdicts
            else:
                hum, has_human = expert_verdicts(log, expert, m, steps, cfg)

        if blocks is not None and rebased is None and len(blocks["ps"]["nc"]) == len(frames):
            block = blocks
        else:
            block = concat_blocks([score_frame_block(
                log, m, layers, frames[i:i + FRAME_BLOCK], plans[i:i + FRAME_BLOCK], refs[i:i + FRAME_BLOCK],
                cfg, None if rebased is None else rebased[i:i + FRAME_BLOCK], red)
                for i in range(0, len(frames), FRAME_BLOCK)])
        ps, cl, plan_states, at_fault = block["ps"], block["cl"], block["plan_states"], block["at_fault"]
        if rebased is not None:
            hum, has_human = block["human"], np.ones(len(frames), bool)
        # EC between consecutive frames' simulated plans (both views share it: the executed trajectory
        # of two overlapping windows is one trajectory, so its own EC would always be 1)
        if consecutive.any():
            i = np.flatnonzero(consecutive)
            ec[i] = extended_comfort(plan_states[i], plan_states[i - 1], PLAN_STRIDE, cfg)

    n_failed = len(failed_steps)
    all_steps = np.r_[steps, failed_steps].astype(int)
    is_failed = np.r_[np.zeros(len(frames), bool), np.ones(n_failed, bool)]
    for view in (ps, cl):
        _append_failed(view, n_failed)
    for k in hum:
        hum[k] = np.r_[hum[k], np.ones(n_failed)]
    has_human = np.r_[has_human, np.zeros(n_failed, bool)]
    ec = np.r_[ec, np.zeros(n_failed)]
    has_ec = np.r_[consecutive, np.ones(n_failed, bool)]
    t0 = float(log.times_s[0]) if log.times_s else 0.0
    times = np.r_[np.asarray(log.times_s, float)[steps], t0 + failed_steps * cfg.dt_s]
    out = {"time_s": times, "steps": all_steps, "consecutive": has_ec, "failed": is_failed,
           "n_scored": len(frames), "n_failed": n_failed, "human_mode": human if use_human else "none",
           "human_window": has_human}
    for name, view in (("pseudo_sim", ps), ("closed_loop", cl)):
        raw = {k: view[k].copy() for k in EPDMS_KEYS}
        filt, forgiven = dict(raw), {}
        for k in EPDMS_KEYS:
            if not use_human or (name == "closed_loop" and k in CLOSED_LOOP_UNFILTERED):
                forgiven[k] = 0
                continue
            human_failed = hum[k] == 0.0
            filt[k] = np.where(human_failed, 1.0, raw[k])
            forgiven[k] = int((human_failed & (raw[k] != 1.0)).sum())
        v = dict(filt)
        v["ec"] = ec
        v["epdms"] = _aggregate(filt, ec, has_ec, cfg)
        v["pdms"] = view["pdm_score_v1"]
        v["c"], v["ep_v1"], v["ttc_v1"], v["progress_m"] = view["c"], view["ep_v1"], view["ttc_v1"], view["progress_m"]
        v["raw"] = raw
        v["forgiven"] = forgiven
        out[name] = v
    out["human"] = hum if use_human else None
    out["at_fault_agents"] = sorted(at_fault, key=lambda u: int(u) if u.lstrip("-").isdigit() else u)
    out["layers"], out["red"] = layers, red  # reused by the scenario-level red-light count
    out["reference_plans"] = np.asarray(refs)
    return out
