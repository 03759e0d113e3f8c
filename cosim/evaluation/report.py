"""scores.json for a finished rollout: headline NAVSIM numbers, both views per frame, scenario-level,
closed-loop (CLS, Bench2Drive) and open-loop results; and the NAVSIM-style table `cosim sim` prints."""

from __future__ import annotations

import numpy as np

from cosim.arrays import unique
from cosim.evaluation.closedloop import ClosedLoopConfig, bench2drive, nuplan_cls, segment_comfort, speed_limit_compliance
from cosim.evaluation.frames import expert_index, human_plans, red_mask, run_failed, score_frames
from cosim.scoring.layers import scoring_map
from cosim.evaluation.openloop import at_plan_dt, diversity, l2_at, plan_collision_rate, to_local, tpc, tpc_time_aligned
from cosim.geometry.boxes import box_corners_and_center
from cosim.map.netmap import MapData
from cosim.rollout_log import RolloutLog, agent_table
from cosim.scenarios.outcome import scenario_outcome
from cosim.scoring.config import ScorerConfig
from cosim.scoring.ego_area import compute_ego_area, ego_geometry
from cosim.summary import summarize
from cosim.types import AgentType
from cosim.vehicle import PACIFICA, rear_axle_to_center

HEADLINE = ("nc", "dac", "ddc", "tlc", "ep", "ttc", "c", "lk", "hc", "ec")


def _mean(a) -> float | None:
    a = np.asarray(a, float)
    a = a[np.isfinite(a)]
    return float(a.mean()) if len(a) else None


def red_light_runs(log: RolloutLog, m: MapData, layers=None, red: np.ndarray | None = None) -> int:
    """Distinct on-route red connectors the ego's box (corners or centre) entered while red.

    layers / red: the SumoScoringMap and (S, P) red mask of this rollout when already built.
    """
    if layers is None or red is None:
        layers = scoring_map(m, log.route)
        red = red_mask(log, m, layers)
    ego = np.asarray(log.ego)
    c = rear_axle_to_center(ego[:, :2], ego[:, 2])
    pts = box_corners_and_center(c[:, 0], c[:, 1], ego[:, 2], PACIFICA.length_m, PACIFICA.width_m)  # (S, 5, 2)
    q, p = layers.smap.index.query(pts.reshape(-1, 2))
    hit = red[q // 5, p]
    return int(len(unique(p[hit])))


def off_road_events(log: RolloutLog, layers, cfg: ScorerConfig = ScorerConfig()) -> int:
    """Times the executed ego box left the drivable area (entries into non-drivable ground)."""
    ego = np.asarray(log.ego)
    if not len(ego):
        return 0
    off = compute_ego_area(ego_geometry(ego[None], cfg), layers.smap).non_drivable[0]
    return int(off[0]) + int((off[1:] & ~off[:-1]).sum())


def evaluate(log: RolloutLog, m: MapData, expert: RolloutLog | None = None,
             cfg: ScorerConfig = ScorerConfig(), cl_cfg: ClosedLoopConfig = ClosedLoopConfig(),
             references: np.ndarray | None = None, artefacts: dict | None = None, human: str = "expert",
             verdicts: tuple | None = None, blocks: dict | None = None) -> dict:
    """scores.json of a finished rollout. references: the EP reference plans of an earlier scoring
    (see score_frames); artefacts, when given, receives them ("reference_plans") for the recording;
    human: the penalty filter's human ("expert" | "rebased" | "none", see cosim.evaluation.frames);
    verdicts, blocks: the expert's verdicts and both views of the scored frames, computed beside the rollout
    (see score_frames)."""
    route = log.route
    fr = score_frames(log, m, expert, cfg, references, human, verdicts, blocks)
    if artefacts is not None and "reference_plans" in fr:
        artefacts["reference_plans"] = fr["reference_plans"]
    table = agent_table(log)  # the collisions' and the open-loop metrics' boxes, built once
    summary = summarize(log, route, table)
    ego = np.asarray(log.ego)
    out: dict = {"planner": log.planner, "seed": log.seed, "network": log.network, "n_frames": fr["n_frames"] if "n_frames" in fr else len(fr["steps"])}
    if "closed_loop" not in fr:
        out.update({k: None for k in ("epdms", "pdms") + HEADLINE})
        out["note"] = "the nominal duration is shorter than one 4 s scoring window"
        return out
    cl, ps = fr["closed_loop"], fr["pseudo_sim"]
    out["epdms"], out["pdms"] = _mean(cl["epdms"]), _mean(cl["pdms"])
    for k in HEADLINE:
        out[k] = _mean(cl[k])
    col = {"agents_hit": summary["collisions"], "first_contact_s": summary["first_contact_s"]}  # summarize's fcl pass
    runs = red_light_runs(log, m, fr.get("layers"), fr.get("red"))
    raw = cl["raw"]
    # failures in the headline, beside EPDMS
    out["at_fault_collisions"] = len(fr["at_fault_agents"])
    out["off_road"] = off_road_events(log, fr["layers"], cfg)
    out["red_lights"] = runs
    out["route_completion"] = summary["route_completion"]
    out["failed_run"] = run_failed(log)
    out["frames"] = {"nominal": int(len(fr["steps"])), "scored": fr["n_scored"], "failed": fr["n_failed"],
                     "end_reason": log.end_reason}
    out["human_filter"] = {
        "mode": fr["human_mode"], "frames_with_human": int(np.sum(fr["human_window"])),
        "forgiven_frames": {"closed_loop": cl["forgiven"], "pseudo_sim": ps["forgiven"]}}
    out["closed_loop_pdms_cols"] = {"ttc_v1": _mean(cl["ttc_v1"]), "ep_v1": _mean(cl["ep_v1"])}

    def per_frame(v: dict) -> dict:
        d = {k: np.asarray(v[k]).round(6).tolist() for k in ("epdms", "pdms") + HEADLINE + ("ep_v1", "ttc_v1", "progress_m")}
        d["raw"] = {k: np.asarray(x).round(6).tolist() for k, x in v["raw"].items()}
        return d

    out["pseudo_sim"] = {"epdms": _mean(ps["epdms"]), "pdms": _mean(ps["pdms"]),
                         **{k: _mean(ps[k]) for k in HEADLINE}, "per_frame": per_frame(ps)}
    out["closed_loop"] = {"per_frame": per_frame(cl), "time_s": np.round(fr["time_s"], 2).tolist(),
                          "failed_frame": fr["failed"].tolist()}

    # scenario level
    uids_all = np.concatenate([a.uid for a in log.agents]) if log.agents else np.zeros(0, int)
    kinds_all = np.concatenate([a.kind for a in log.agents]) if log.agents else np.zeros(0)
    kinds = dict(zip(uids_all.tolist(), kinds_all.tolist()))  # each uid's last kind, as instant after instant
    out["scenario"] = {
        "at_fault_collision": bool(out["at_fault_collisions"] or (raw["nc"][~fr["failed"]] < 1).any()),
        "at_fault_agents": [int(u) for u in fr["at_fault_agents"]], "collisions": col["agents_hit"],
        "left_drivable_area": bool(out["off_road"] or (raw["dac"][~fr["failed"]] < 1).any()),
        "off_road_events": out["off_road"], "red_light_violations": runs,
        "route_completion": summary["route_completion"], "end_reason": log.end_reason, "failed_run": out["failed_run"],
        "distance_m": summary["distance_m"],
    }
    # nuPlan CLS
    prog = float(log.progress_m[-1] - log.progress_m[0])
    exp_prog = None
    if expert is not None and log.planner != "expert":
        n = min(len(expert.progress_m), len(log.progress_m)) - 1
        exp_prog = float(expert.progress_m[n] - expert.progress_m[0])
    limits = route.speed_limit_at(np.asarray(log.progress_m))
    slc = speed_limit_compliance(ego[:, 3], limits, 0.1, cl_cfg)
    comf = segment_comfort(ego, cl_cfg, cfg)
    lived = ~fr["failed"]
    worst = {k: float(raw[k][lived].min()) if lived.any() else 0.0 for k in ("nc", "dac", "ddc", "ttc")}
    out["nuplan"] = nuplan_cls(at_fault_nc=worst["nc"], dac=worst["dac"], ddc=worst["ddc"],
                               ego_progress_m=prog, expert_progress_m=exp_prog, ttc=worst["ttc"],
                               speed_limit=slc, comfort=1.0 if comf is None or comf >= 1.0 else 0.0, cfg=cl_cfg)
    if out["failed_run"]:  # the run did not finish: nuPlan would have had no score for it
        out["nuplan"]["cls"] = 0.0
    boxes, uid = table
    speeds = np.concatenate([a.speed_mps for a in log.agents]) if log.agents else np.zeros(0)
    others = speeds[np.isin(kinds_all, (int(AgentType.CAR), int(AgentType.TRUCK)))]
    out["bench2drive"] = bench2drive(route_completion=summary["route_completion"],
                                     collided_kinds=[kinds.get(u, 0) for u in col["first_contact_s"]],
                                     red_light_runs=runs, ego_speed_mps=ego[:, 3], others_speed_mps=others,
                                     comfort=comf, cfg=cl_cfg)
    # open loop against the expert
    ol: dict = {}
    if log.planner != "expert" and log.frames and log.frames[0].plan_poses is not None:
        frames = [f for f in log.frames if f.plan_poses is not None]
        steps = np.array([f.step for f in frames])
        own = [at_plan_dt(f.plan_poses, f.plan_dt_s, ego[f.step]) for f in frames]  # at 0.5 s, whatever the planner's dt
        n = min(len(p) for p in own)
        plans = np.stack([p[:n] for p in own])
        if expert is not None:
            truth = human_plans(log, expert, steps, n)
            # the expert's future exists only while its rollout lasts
            j = expert_index(log, expert, steps)
            valid = (j[:, None] + 5 * np.arange(1, n + 1)[None]) < len(expert.progress_m)
            ol.update(l2_at(plans, truth, valid))
        ol.update(plan_collision_rate(plans, steps, boxes, uid >= 0))
        local = to_local(plans, ego[steps])
        consecutive = np.r_[False, np.diff(steps) == 5]
        ol.update(tpc(local, consecutive))
        ol["tpc_time_aligned_m"] = tpc_time_aligned(plans, consecutive)
        cands = [None if f.candidates is None else np.stack([at_plan_dt(c, f.plan_dt_s, ego[f.step]) for c in f.candidates])
                 for f in frames]
        if all(c is not None for c in cands) and len({c.shape for c in cands}) == 1:
            ol.update(diversity(to_local(np.stack(cands), ego[steps][:, None])))
    out["open_loop"] = ol
    out["summary"] = summary
    if log.scenario:
        out["hard_scenario"] = scenario_outcome(log, out)
    return out


def format_headline(s: dict) -> str:
    """EPDMS with the failures beside it: one line a reader cannot miss."""
    if s.get("epdms") is None:
        return "EPDMS  -   (the nominal duration is shorter than one 4 s scoring window)"
    fr = s.get("frames") or {}
    failed = f", {fr['failed']} of {fr['nominal']} frames failed ({fr['end_reason']})" if fr.get("failed") else ""
    return (f"EPDMS {s['epdms']:.3f}   at-fault collisions {s['at_fault_collisions']}   off-road {s['off_road']}   "
            f"red lights {s['red_lights']}   route completion {100 * s['route_completion']:.1f} %{failed}")


def format_forgiven(s: dict) -> str | None:
    """Per subscore, how many frames the human filter forgave (closed loop / pseudo-simulation)."""
    h = s.get("human_filter") or {}
    if h.get("mode", "none") == "none":
        return "human filter: off"
    cl, ps = h["forgiven_frames"]["closed_loop"], h["forgiven_frames"]["pseudo_sim"]
    cells = "  ".join(f"{k.upper()} {cl[k]}/{ps[k]}" for k in cl)
    what = {"expert": "the expert's own rollout at the same route progress",
            "rebased": "the expert's future rebased onto the ego"}.get(h["mode"], h["mode"])
    return (f"human filter ({what}, {h['frames_with_human']} frames): forgiven frames closed loop/pseudo-sim  {cells}")


def format_table(s: dict) -> str:
    """The headline with failures, then NAVSIM-style tables: EPDMS with its subscores, then PDMS."""
    def f(x):
        return "  -  " if x is None else f"{x:5.3f}"
    cols = ("nc", "dac", "ddc", "tlc", "ep", "ttc", "lk", "hc", "ec")
    head = " ".join(f"{c.upper():>5}" for c in cols) + "  EPDMS"
    row = " ".join(f(s.get(c)) for c in cols) + "  " + f(s.get("epdms"))
    head2 = " ".join(f"{c:>5}" for c in ("NC", "DAC", "TTC", "C", "EP")) + "   PDMS"
    ps = s.get("closed_loop_pdms_cols") or {}
    row2 = " ".join(f(x) for x in (s.get("nc"), s.get("dac"), ps.get("ttc_v1"), s.get("c"), ps.get("ep_v1"))) + "  " + f(s.get("pdms"))
    lines = [format_headline(s), "closed loop (4 s windows every 0.5 s):", "  " + head, "  " + row, "  " + head2, "  " + row2]
    if s.get("human_filter"):
        lines.append(format_forgiven(s))
    p = s.get("pseudo_sim") or {}
    if p:
        lines.append(f"pseudo-simulation (NAVSIM view): EPDMS {f(p.get('epdms'))}  PDMS {f(p.get('pdms'))}")
    sc, nu, b2d = s.get("scenario", {}), s.get("nuplan", {}), s.get("bench2drive", {})
    if sc:
        lines.append(f"scenario: at-fault collision {sc['at_fault_collision']}, left drivable area {sc['left_drivable_area']}, "
                     f"red-light violations {sc['red_light_violations']}, route completion {100 * sc['route_completion']:.1f} %")
    hs = s.get("hard_scenario")
    if hs:
        lines.append(f"scenario {hs['type']}: {'PASSED' if hs['passed'] else 'FAILED'} ({hs['reason']})")
    if nu:
        lines.append(f"nuPlan CLS {nu['cls']:.3f}   Bench2Drive DS {b2d['driving_score']:.1f}  success {b2d['success']}")
    return "\n".join(lines)
