"""Closed-loop check of planner variants: `python -m planner.evaluate --specs '' 'ssmq=off' --seconds 60`.

For every (network, seed) it runs one rollout per spec and reports route completion, collisions
(python-fcl box overlaps, any fault), and plan consistency between consecutive frames:
TPC = mean L2 between the current plan and the previous plan over their common future times (the
previous plan shifted by one 0.5 s waypoint, world frame), and TPC_idx = the same-index variant (MomAD).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_SCEN = [("junction", 0, True), ("junction", 1001, False), ("t_junction", 1000, False),
                ("arterial", 1000, False), ("roundabout", 1000, False), ("highway_merge", 1000, False)]


def consistency(frames) -> tuple[float, float]:
    tpc, tpc_idx = [], []
    for a, b in zip(frames[:-1], frames[1:]):
        if a.plan_poses is None or b.plan_poses is None or b.prev_frame_id != a.frame_id:
            continue
        pa, pb = a.plan_poses[:, :2], b.plan_poses[:, :2]
        n = min(len(pa) - 1, len(pb))
        tpc.append(np.linalg.norm(pa[1:1 + n] - pb[:n], axis=1).mean())
        tpc_idx.append(np.linalg.norm(pa[:n] - pb[:n], axis=1).mean())
    return (float(np.mean(tpc)) if tpc else float("nan"), float(np.mean(tpc_idx)) if tpc_idx else float("nan"))


def epdms(log, m, netp, rou, seconds, seed, tmp) -> dict:
    """Closed-loop EPDMS and its subscores from cosim's scorer (None when the scorer is unavailable)."""
    try:
        from cosim.evaluation.report import HEADLINE, evaluate
        from cosim.session import ScenarioSpec, run_scenario

        _, _, expert = run_scenario(ScenarioSpec(netp, rou, seconds, seed), "expert", tmp, m)
        sc = evaluate(log, m, expert)
        return {"epdms": sc.get("epdms"), **{k: sc.get(k) for k in HEADLINE}}
    except Exception as e:  # the scorer is another issue's work in progress
        return {"epdms": None, "score_error": f"{type(e).__name__}: {e}"[:200]}


def run_one(net: str, seed: int, use_routes: bool, spec: str, seconds: float, score: bool = True) -> dict:
    from cosim.map import load_map
    from cosim.map.route import build_route, continuation
    from cosim.rollout import RolloutConfig, run_rollout
    from cosim.summary import summarize
    from cosim.traffic import prepare_scenario
    from cosim.world import World, WorldConfig
    from planner.agent import MomADv2Planner

    planner = MomADv2Planner.from_spec(spec)
    netp = os.path.join(ROOT, "networks", f"{net}.net.xml")
    m = load_map(netp)
    with tempfile.TemporaryDirectory() as tmp:
        rou = os.path.join(ROOT, "routes", f"{net}.rou.xml") if use_routes else None
        scen = prepare_scenario(m, rou, tmp, seed, seconds)
        route = build_route(m, list(scen.ego_route))
        world = World(WorldConfig(netp, scen.route_files, scen.additional_files, seed=seed), m.tls_ids,
                      continuation=lambda e: continuation(m, e))
        world.start()
        try:
            log = run_rollout(world, m, route, planner, seed, RolloutConfig(seconds=seconds))
        finally:
            world.close()
        sc = epdms(log, m, netp, rou, seconds, seed, tmp) if score else {}
    s = summarize(log, log.route or route)
    tpc, tpc_idx = consistency(log.frames)
    steps = max(1, len(log.ego) - 1)
    t = np.array(planner.timings_ms[1:]) if len(planner.timings_ms) > 1 else np.zeros(1)
    return dict(net=net, seed=seed, spec=spec or "full", end=s["end_reason"], completion=s["route_completion"],
                collisions=s["collisions"], collision_frac=s["collision_steps"] / steps, tpc=tpc, tpc_idx=tpc_idx,
                speed=s["mean_speed_mps"], plan_ms_p50=float(np.percentile(t, 50)), **sc)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--specs", nargs="*", default=[""])
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--scenarios", default="", help="net:seed[:rou],... (default: junction + held-out seeds)")
    ap.add_argument("--out", default="")
    a = ap.parse_args(argv)
    scen = DEFAULT_SCEN
    if a.scenarios:
        scen = []
        for s in a.scenarios.split(","):
            p = s.split(":")
            scen.append((p[0], int(p[1]), len(p) > 2 and p[2] == "rou"))
    rows = []
    for net, seed, rou in scen:
        for spec in a.specs:
            r = run_one(net, seed, rou, spec, a.seconds)
            rows.append(r)
            print(json.dumps(r), flush=True)
    for spec in a.specs:
        rs = [r for r in rows if r["spec"] == (spec or "full")]
        ep = [r["epdms"] for r in rs if r.get("epdms") is not None]
        print(f"[{spec or 'full'}] EPDMS {np.mean(ep) if ep else float('nan'):.3f}  EC "
              f"{np.mean([r['ec'] for r in rs if r.get('ec') is not None] or [np.nan]):.3f}  completion {np.mean([r['completion'] for r in rs]):.3f}  collisions "
              f"{sum(r['collisions'] for r in rs)}  collision-frame frac {np.mean([r['collision_frac'] for r in rs]):.4f}  "
              f"TPC {np.nanmean([r['tpc'] for r in rs]):.3f}  TPC_idx {np.nanmean([r['tpc_idx'] for r in rs]):.3f}  "
              f"speed {np.mean([r['speed'] for r in rs]):.2f}")
    if a.out:
        with open(a.out, "w") as f:
            json.dump(rows, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
