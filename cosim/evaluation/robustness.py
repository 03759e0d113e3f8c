"""NAVSIM-v2 navhard two-stage robustness, in real closed loop with reactive traffic (issue #3).

Stage 1 is the rollout up to T1 = end − stage2_s. Stage 2 restarts the scenario from perturbed ego
states at T1: SUMO is re-run with the same seed while the recorded stage-1 ego trajectory is
replayed (so traffic at T1 is exactly what it was), the ego is displaced, and the planner drives
on for stage2_s. That the replay really reproduced stage 1 is checked, not assumed: every agent
(uid, box, yaw, speed, acceleration, type) and every traffic-light string of the restarted world
is compared with the recorded stage-1 rollout at every instant up to T1 (`replay_exact`; when it
is false, the first instant that differs and by how much). Stage-2 scores are weighted by
exp(−d²/(2σ²)), σ² = 0.1 m² (d: displacement of the start), falling back to uniform weights when
they all vanish; the reported score is stage 1 × weighted stage 2.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, replace

import numpy as np

from cosim.evaluation.frames import score_frames
from cosim.map.netmap import MapData
from cosim.random_trips import GENERATED
from cosim.rollout_log import RolloutLog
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


_AGENT_FIELDS = ("xy_m", "yaw_rad", "speed_mps", "accel_mps2", "length_m", "width_m", "kind")


def _cat(agents: list, field: str) -> np.ndarray:
    """One AgentStates field of every instant, concatenated to (rows, width)."""
    v = np.concatenate([np.asarray(getattr(a, field)) for a in agents])
    return v.reshape(len(v), -1)


def replay_difference(ref: RolloutLog, rep: RolloutLog, k1: int) -> dict:
    """Compare the world of the replayed rollout `rep` with the recorded `ref` at instants 0..k1.

    Compared exactly (with the same seed SUMO is deterministic, so any difference is real): the
    simulation time, the ego state, every agent (uid, box centre, yaw, speed, acceleration, length,
    width, type; matched by uid within each instant) and every traffic-light state string.
    Returns {"replay_exact": True}, or False with the first differing instant (step and recorded
    simulation time), what differed first, the first step of each kind of difference, and the
    largest agent pose differences over the agents present in both at the same instant.
    """
    n = min(k1 + 1, len(ref.times_s))
    m = min(n, len(rep.times_s), len(rep.agents), len(rep.tls), len(rep.ego))
    first: dict[str, int] = {}
    out: dict = {}

    def note(what: str, bad) -> None:
        idx = np.flatnonzero(bad)
        if len(idx):
            first[what] = int(idx[0])

    if m < n:
        first["replay ended early"] = m
    note("simulation time", np.asarray(ref.times_s[:m]) != np.asarray(rep.times_s[:m]))
    note("ego state", (np.asarray(ref.ego[:m]).reshape(m, -1) != np.asarray(rep.ego[:m]).reshape(m, -1)).any(axis=1))
    tls_bad = np.array([tuple(a) != tuple(b) for a, b in zip(ref.tls[:m], rep.tls[:m])], dtype=bool)
    note("traffic lights", tls_bad)
    # agents: every (instant, uid) row of either side, matched by uid within its instant
    ca = np.array([len(x) for x in ref.agents[:m]], dtype=int)
    cb = np.array([len(x) for x in rep.agents[:m]], dtype=int)
    set_bad = ca != cb
    if ca.sum() and cb.sum():
        ua, ub = _cat(ref.agents[:m], "uid")[:, 0], _cat(rep.agents[:m], "uid")[:, 0]
        span = max(ua.max(), ub.max()) - min(ua.min(), ub.min()) + 1
        lo = min(ua.min(), ub.min())
        ka = np.repeat(np.arange(m), ca) * span + (ua - lo)
        kb = np.repeat(np.arange(m), cb) * span + (ub - lo)
        _, ia, ib = np.intersect1d(ka, kb, return_indices=True)
        inst = np.repeat(np.arange(m), ca)[ia]
        set_bad |= np.bincount(inst, minlength=m) != ca  # an agent of the recording is missing
        d = {f: np.abs(_cat(ref.agents[:m], f)[ia].astype(float) - _cat(rep.agents[:m], f)[ib]) for f in _AGENT_FIELDS}
        d["yaw_rad"] = np.abs(np.angle(np.exp(1j * d["yaw_rad"])))
        row_bad = np.any([v.max(axis=1) != 0 for v in d.values()], axis=0)
        note("agent pose", np.bincount(inst[row_bad], minlength=m))
        if row_bad.any():
            out = {"replay_max_agent_position_diff_m": float(np.hypot(*d["xy_m"].T).max()),
                   "replay_max_agent_yaw_diff_rad": float(d["yaw_rad"].max()),
                   "replay_max_agent_speed_diff_mps": float(d["speed_mps"].max())}
    note("agent set", set_bad)
    if not first:
        return {"replay_exact": True}
    what, t = min(first.items(), key=lambda kv: kv[1])
    return {"replay_exact": False, "replay_first_difference_step": t,
            "replay_first_difference_s": round(float(ref.times_s[t]), 3) if t < len(ref.times_s) else None,
            "replay_first_difference": what,
            "replay_differences": dict(sorted(first.items(), key=lambda kv: kv[1])),  # kind -> its first step
            "replay_tls_instants_differing": int(tls_bad.sum()), **out}


def _mean_epdms(log: RolloutLog, m: MapData, from_step: int, to_step: int | None = None) -> float | None:
    fr = score_frames(log, m, None)
    if "closed_loop" not in fr:
        return None
    steps = fr["steps"]
    sel = (steps >= from_step) & ((steps <= to_step) if to_step is not None else True)
    v = fr["closed_loop"]["epdms"][sel]
    return float(v.mean()) if len(v) else None


def two_stage(spec: ScenarioSpec, planner_spec: str, log: RolloutLog, m: MapData, out_dir: str,
              cfg: RobustnessConfig = RobustnessConfig(), restart_seed: int | None = None) -> dict:
    """Run the stage-2 restarts of a finished stage-1 rollout `log` and combine the scores.

    restart_seed: the SUMO seed of the restarts, spec.seed (the protocol) unless a test injects
    another one to see the replay check fail.
    """
    ego = np.asarray(log.ego)
    k1 = (int(round((len(ego) - 1 - cfg.stage2_s / 0.1))) // 5) * 5  # a planning frame
    if k1 < 45:
        return {"note": "rollout too short for a two-stage evaluation"}
    stage1 = _mean_epdms(log, m, 0, k1 - 40)
    seconds = (k1 / 10.0) + cfg.stage2_s
    seed = spec.seed if restart_seed is None else restart_seed
    # the same world (SUMO inputs, begin, a taken-over ego, a scripted scenario: it triggers again on the
    # replayed ego), reseeded only when a test asks for another seed
    s2_spec = replace(spec, seed=seed)
    # the stage-1 run's generated traffic (same net, seed and seconds) is in out_dir already: no randomTrips again
    have = seed == spec.seed and os.path.isfile(os.path.join(out_dir, GENERATED[0]))
    runs = []
    for lat, lon, dyaw, vf in cfg.perturbations:
        _, _, rl = run_scenario(s2_spec, planner_spec, out_dir, m, rollout_s=seconds, ego_script=ego[: k1 + 1],
                                perturb=_perturber(lat, lon, dyaw, vf), generated_in=(lambda: out_dir) if have else None)
        replay = replay_difference(log, rl, k1)  # the restarted world up to T1 against stage 1
        d = float(np.hypot(lat, lon))
        runs.append({"lateral_m": lat, "longitudinal_m": lon, "heading_rad": dyaw, "speed_factor": vf,
                     "displacement_m": d, "weight": float(np.exp(-d * d / (2 * cfg.sigma2_m2))),
                     "epdms": _mean_epdms(rl, m, k1), "end_reason": rl.end_reason, **replay})
    scored = [r for r in runs if r["epdms"] is not None]
    w = np.array([r["weight"] for r in scored])
    if w.sum() < cfg.uniform_fallback_eps:
        w = np.ones(len(scored))
    stage2 = float((w * np.array([r["epdms"] for r in scored])).sum() / w.sum()) if scored else None
    score = stage1 * stage2 if stage1 is not None and stage2 is not None else None
    return {"stage1_epdms": stage1, "stage2_epdms": stage2, "epdms_two_stage": score,
            "t1_s": round(k1 / 10.0, 1), "replay_exact": all(r["replay_exact"] for r in runs), "restarts": runs}
