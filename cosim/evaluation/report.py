"""scores.json for a finished rollout: headline NAVSIM numbers, both views per frame, scenario-level,
closed-loop (CLS, Bench2Drive) and open-loop results; and the NAVSIM-style table `cosim sim` prints."""

from __future__ import annotations

import numpy as np

from cosim.evaluation.closedloop import ClosedLoopConfig, bench2drive, nuplan_cls, segment_comfort, speed_limit_compliance
from cosim.evaluation.frames import human_plans, score_frames
from cosim.evaluation.layers import scoring_map
from cosim.evaluation.openloop import diversity, l2_at, plan_collision_rate, to_local, tpc, tpc_time_aligned
from cosim.geometry.boxes import box_corners_and_center
from cosim.map.netmap import MapData
from cosim.observation import LaneLights
from cosim.rollout import RolloutLog, agent_table
from cosim.scoring.config import ScorerConfig
from cosim.summary import collisions, summarize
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
        lights = LaneLights(m)
        red = layers.red_light_mask(np.stack([lights.lane_states(t) for t in log.tls]))
    ego = np.asarray(log.ego)
    c = rear_axle_to_center(ego[:, :2], ego[:, 2])
    pts = box_corners_and_center(c[:, 0], c[:, 1], ego[:, 2], PACIFICA.length_m, PACIFICA.width_m)  # (S, 5, 2)
    q, p = layers.smap.index.query(pts.reshape(-1, 2))
    hit = red[q // 5, p]
    return int(len(np.unique(p[hit])))


def evaluate(log: RolloutLog, m: MapData, expert: RolloutLog | None = None,
             cfg: ScorerConfig = ScorerConfig(), cl_cfg: ClosedLoopConfig = ClosedLoopConfig(),
             references: np.ndarray | None = None, artefacts: dict | None = None) -> dict:
    """scores.json of a finished rollout. references: the EP reference plans of an earlier scoring
    (see score_frames); artefacts, when given, receives them ("reference_plans") for the recording."""
    route = log.route
    fr = score_frames(log, m, expert, cfg, references)
    if artefacts is not None and "reference_plans" in fr:
        artefacts["reference_plans"] = fr["reference_plans"]
    summary = summarize(log, route)
    ego = np.asarray(log.ego)
    out: dict = {"planner": log.planner, "seed": log.seed, "network": log.network, "n_frames": fr["n_frames"] if "n_frames" in fr else len(fr["steps"])}
    if "closed_loop" not in fr:
        out.update({k: None for k in ("epdms", "pdms") + HEADLINE})
        out["note"] = "rollout shorter than one 4 s scoring window"
        return out
    cl, ps = fr["closed_loop"], fr["pseudo_sim"]
    out["epdms"], out["pdms"] = _mean(cl["epdms"]), _mean(cl["pdms"])
    for k in HEADLINE:
        out[k] = _mean(cl[k])
    out["human_filter"] = expert is not None and log.planner != "expert"
    out["closed_loop_pdms_cols"] = {"ttc_v1": _mean(cl["ttc_v1"]), "ep_v1": _mean(cl["ep_v1"])}

    def per_frame(v: dict) -> dict:
        d = {k: np.asarray(v[k]).round(6).tolist() for k in ("epdms", "pdms") + HEADLINE + ("ep_v1", "ttc_v1", "progress_m")}
        d["raw"] = {k: np.asarray(x).round(6).tolist() for k, x in v["raw"].items()}
        return d

    out["pseudo_sim"] = {"epdms": _mean(ps["epdms"]), "pdms": _mean(ps["pdms"]),
                         **{k: _mean(ps[k]) for k in HEADLINE}, "per_frame": per_frame(ps)}
    out["closed_loop"] = {"per_frame": per_frame(cl), "time_s": np.round(fr["time_s"], 2).tolist()}

    # scenario level
    col = collisions(log)
    kinds = {}
    for a in log.agents:
        kinds.update(zip(a.uid.tolist(), a.kind.tolist()))
    runs = red_light_runs(log, m, fr.get("layers"), fr.get("red"))
    raw = cl["raw"]
    out["scenario"] = {
        "at_fault_collision": bool((raw["nc"] < 1).any()), "collisions": col["agents_hit"],
        "left_drivable_area": bool((raw["dac"] < 1).any()), "red_light_violations": runs,
        "route_completion": summary["route_completion"], "end_reason": log.end_reason,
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
    out["nuplan"] = nuplan_cls(at_fault_nc=float(raw["nc"].min()), dac=float(raw["dac"].min()), ddc=float(raw["ddc"].min()),
                               ego_progress_m=prog, expert_progress_m=exp_prog, ttc=float(raw["ttc"].min()),
                               speed_limit=slc, comfort=1.0 if comf is None or comf >= 1.0 else 0.0, cfg=cl_cfg)
    boxes, uid = agent_table(log)
    speeds = np.concatenate([a.speed_mps for a in log.agents]) if log.agents else np.zeros(0)
    kinds_all = np.concatenate([a.kind for a in log.agents]) if log.agents else np.zeros(0)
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
        n = min(len(f.plan_poses) for f in frames)
        plans = np.stack([f.plan_poses[:n] for f in frames])
        if expert is not None:
            truth = human_plans(log, expert, steps, n)
            # the expert's future exists only while its rollout lasts
            pe = np.asarray(expert.progress_m)
            j = np.minimum(np.searchsorted(pe, np.asarray(log.progress_m)[steps]), len(pe) - 1)
            valid = (j[:, None] + 5 * np.arange(1, n + 1)[None]) < len(pe)
            ol.update(l2_at(plans, truth, valid))
        ol.update(plan_collision_rate(plans, steps, boxes, uid >= 0))
        local = to_local(plans, ego[steps])
        consecutive = np.r_[False, np.diff(steps) == 5]
        ol.update(tpc(local, consecutive))
        ol["tpc_time_aligned_m"] = tpc_time_aligned(plans, consecutive)
        cands = [f.candidates for f in frames]
        if all(c is not None for c in cands) and len({c.shape for c in cands}) == 1:
            ol.update(diversity(to_local(np.stack(cands), ego[steps][:, None])))
    out["open_loop"] = ol
    out["summary"] = summary
    return out


def format_table(s: dict) -> str:
    """NAVSIM-style tables: EPDMS with its subscores, then PDMS."""
    def f(x):
        return "  -  " if x is None else f"{x:5.3f}"
    cols = ("nc", "dac", "ddc", "tlc", "ep", "ttc", "lk", "hc", "ec")
    head = " ".join(f"{c.upper():>5}" for c in cols) + "  EPDMS"
    row = " ".join(f(s.get(c)) for c in cols) + "  " + f(s.get("epdms"))
    head2 = " ".join(f"{c:>5}" for c in ("NC", "DAC", "TTC", "C", "EP")) + "   PDMS"
    ps = s.get("closed_loop_pdms_cols") or {}
    row2 = " ".join(f(x) for x in (s.get("nc"), s.get("dac"), ps.get("ttc_v1"), s.get("c"), ps.get("ep_v1"))) + "  " + f(s.get("pdms"))
    lines = ["closed loop (4 s windows every 0.5 s):", "  " + head, "  " + row, "  " + head2, "  " + row2]
    p = s.get("pseudo_sim") or {}
    if p:
        lines.append(f"pseudo-simulation (NAVSIM view): EPDMS {f(p.get('epdms'))}  PDMS {f(p.get('pdms'))}")
    sc, nu, b2d = s.get("scenario", {}), s.get("nuplan", {}), s.get("bench2drive", {})
    if sc:
        lines.append(f"scenario: at-fault collision {sc['at_fault_collision']}, left drivable area {sc['left_drivable_area']}, "
                     f"red-light violations {sc['red_light_violations']}, route completion {100 * sc['route_completion']:.1f} %")
    if nu:
        lines.append(f"nuPlan CLS {nu['cls']:.3f}   Bench2Drive DS {b2d['driving_score']:.1f}  success {b2d['success']}")
    return "\n".join(lines)
