"""Do SSM-Q and FM-Ref do anything? Replay one recorded observation sequence through MomADv2 variants.

    .venv/bin/python -m planner.diagnose                       # junction, 30 s recorded with PDM-Closed
    .venv/bin/python -m planner.diagnose --seconds 30 --planner idm --json /tmp/diag.json

1. One short in-process rollout (`cosim.session.run_scenario`) with a reference planner records the
   observations (a frame hook), so that every variant sees exactly the same frames in the same order.
2. Each MomADv2 variant (fresh planner, `reset` with the rollout's map / route / seed) plans every recorded
   frame; `MomADv2Planner.trace` keeps the intermediates: the command's modes before FM-Ref (f_ref output)
   and after it, SSM-Q's gates and validity masks, the learned scores and the choice.
3. Per variant: SSM-Q's injection gate g = sigma(g_global) * r_cnt * r_dist * sigma(cand_gate) (per mode,
   frames where some entry is valid), the reliability factors, |U| / |Q|, memory validity (entries of K
   that are present / command-consistent / on the frame chain / valid after all of the strategy's rules),
   FM-Ref's correction ||refined - unrefined|| per mode (mean over waypoints, and at the last waypoint, m).
4. For every pair of switches that should differ: the max difference of the network's modes (m) and of the
   chosen plan, the frames where they differ and where the choice differs; network only
   (`select=learned,retime=off`) and as shipped (rules + re-timing).
5. Dropped frames: command-aware vs + temporal-continuity on the same sequence with frames removed (the
   continuity chain and the reset rule only act when a predecessor is missing).
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile

import numpy as np
import torch

from planner.agent import MomADv2Planner

NETWORK = "select=learned,retime=off"  # the network alone: nothing downstream hides a difference
VARIANTS = ["", "ssmq=off", "fmref=off", "ssmq=off,fmref=off",
            "memory=none", "memory=naive", "memory=command", "memory=continuity", "memory=alignment",
            "K=1", "K=2", "K=6", "K=8",
            "temporal=mlp", "temporal=gru", "temporal=lstm", "temporal=transformer", "temporal=vssm",
            "solver=heun"]
# pairs the paper says differ ("" = the full model: SSM-Q full memory K = 4 selective SSM, FM-Ref Euler), and
# last one pair that is identical by construction (EXPLAINED)
PAIRS = [("", "ssmq=off"), ("", "fmref=off"), ("ssmq=off", "ssmq=off,fmref=off"), ("fmref=off", "ssmq=off,fmref=off"),
         ("", "ssmq=off,fmref=off"),
         ("memory=none", "memory=naive"), ("memory=naive", "memory=command"), ("memory=command", "memory=continuity"),
         ("memory=continuity", "memory=alignment"), ("memory=alignment", ""),
         ("K=1", "K=2"), ("K=2", ""), ("", "K=6"), ("K=6", "K=8"),
         ("", "temporal=mlp"), ("", "temporal=gru"), ("", "temporal=lstm"), ("", "temporal=transformer"),
         ("", "temporal=vssm"), ("", "solver=heun"), ("memory=none", "ssmq=off")]
DROP_VARIANTS = ["memory=naive", "memory=command", "memory=continuity", "memory=alignment", ""]


def record(net: str, routes: str | None, seconds: float, planner: str, seed: int):
    """Observations of one in-process rollout, plus the map and the route the rollout used."""
    from cosim.session import ScenarioSpec, run_scenario

    seen = []
    with tempfile.TemporaryDirectory() as tmp:
        m, _, log = run_scenario(ScenarioSpec(net, routes, seconds, seed), planner, tmp,
                                 frame_hooks=(lambda obs, plan: seen.append(obs),))
    return seen, m, log.route


def drop_frames(obs: list, drop: set[int]) -> list:
    """The sequence without the frames at the given indices: the next frame's predecessor is then missing."""
    return [o for i, o in enumerate(obs) if i not in drop]


def replay(spec: str, obs: list, m, route, seed: int) -> list[dict]:
    p = MomADv2Planner.from_spec(spec)
    p.trace = True
    p.reset(m, route, seed)
    out = []
    for o in obs:
        p.plan(o)
        out.append(dict(p.last_trace))
    return out


def _validity(tr: dict, strategy: str, K: int) -> dict | None:
    """Entries of the K memory slots: present, command-consistent, chain intact, valid (the strategy's mask)."""
    h, info = tr["hist"], tr["info"]
    if h is None:
        return None
    present = h["hist_present"][0, :K]
    cmd_ok = present & (h["hist_cmd"][0, :K] == tr["cmd"])
    chain = present & h["hist_chain"][0, :K]
    valid = info["m"][0] if "m" in info else torch.zeros(K, dtype=torch.bool)
    return dict(present=int(present.sum()), cmd_ok=int(cmd_ok.sum()), chain=int(chain.sum()),
                cmd_chain=int((cmd_ok & chain).sum()), valid=int(valid.sum()))


def _pct(x) -> dict:
    x = np.asarray(x, float)
    if x.size == 0:
        return {"n": 0}
    return {"n": int(x.size), "mean": float(x.mean()), "p5": float(np.percentile(x, 5)),
            "p50": float(np.percentile(x, 50)), "p95": float(np.percentile(x, 95)), "max": float(x.max())}


def future_local(obs: list) -> list[np.ndarray | None]:
    """The recording planner's realised future (T, 2) in each frame's ego frame (None near the end)."""
    out = []
    for i, o in enumerate(obs):
        fut = obs[i + 1:i + 13]
        ok = len(fut) == 12 and all(f.frame_id == o.frame_id + j + 1 for j, f in enumerate(fut))
        out.append(o.to_local(np.array([f.ego_state[:2] for f in fut])) if ok else None)
    return out


def summarise(spec: str, traces: list[dict], K: int, future: list | None = None) -> dict:
    g, g_top, r, rel_u, d_top, val, fm_mean, fm_last, fm_top, l2_plan, l2_best = ([] for _ in range(11))
    strategy = next((kv.split("=")[1] for kv in spec.split(",") if kv.startswith("memory=")), "full")
    for i, tr in enumerate(traces):
        info = tr["info"]
        v = _validity(tr, strategy, K)
        if v is not None:
            val.append(v)
        top = int(np.argmax(tr["logits"]))  # the most likely mode
        if info and "g" in info and float(info["n_valid"][0]) > 0:
            g.extend(info["g"][0, :, 0].tolist())
            g_top.append(float(info["g"][0, top, 0]))
            r.extend(info["r"][0].tolist())
            dk = info["d"][0, :, top][info["m"][0]]  # aligned distance of the top mode to its valid entries
            if len(dk):
                d_top.append(float(dk.min()))
            # |U| / |Q| per mode (U is clipped at rho |Q|)
            rel_u.extend((torch.linalg.norm(info["U"][0], dim=-1)
                          / torch.linalg.norm(tr["Q"], dim=-1).clamp(min=1e-9)).tolist())
        d = np.linalg.norm(tr["network"] - tr["unrefined"], axis=-1)  # (M, T) per waypoint, m
        fm_mean.extend(d.mean(1).tolist())
        fm_last.extend(d[:, -1].tolist())
        fm_top.append(float(d[top].mean()))
        if future is not None and future[i] is not None:
            l2_plan.append(float(np.linalg.norm(tr["plan"] - future[i], axis=-1).mean()))
            l2_best.append(float(np.linalg.norm(tr["network"] - future[i][None], axis=-1).mean(1).min()))
    n = len(traces)
    out = {"frames": n, "frames_with_memory_read": len(val)}
    if val:
        out["validity_mean_of_K"] = {k: float(np.mean([v[k] for v in val])) for k in val[0]}
        out["frames_with_a_valid_entry"] = float(np.mean([v["valid"] > 0 for v in val]))
    out["gate_g"] = _pct(g)
    out["gate_g_top_mode"] = _pct(g_top)
    out["aligned_distance_top_mode_m"] = _pct(d_top)
    out["reliability_r"] = _pct(r)
    out["U_over_Q"] = _pct(rel_u)
    out["fmref_correction_mean_m"] = _pct(fm_mean)
    out["fmref_correction_last_m"] = _pct(fm_last)
    out["fmref_correction_top_mode_m"] = _pct(fm_top)
    if l2_plan:  # open loop against the recording planner's (not the training expert's) future
        out["l2_plan_vs_recorded_m"] = float(np.mean(l2_plan))
        out["l2_best_mode_vs_recorded_m"] = float(np.mean(l2_best))
    return out


def compare(a: list[dict], b: list[dict]) -> dict:
    dn = [float(np.abs(x["network"] - y["network"]).max()) for x, y in zip(a, b)]
    dp = [float(np.abs(x["plan"] - y["plan"]).max()) for x, y in zip(a, b)]
    mp = [float(np.linalg.norm(x["plan"] - y["plan"], axis=-1).mean()) for x, y in zip(a, b)]
    return {"network_max_m": max(dn), "network_frames_differ": int(sum(d > 1e-6 for d in dn)),
            "plan_max_m": max(dp), "plan_mean_m": float(np.mean(mp)),
            "choice_differs": int(sum(x["choice"] != y["choice"] for x, y in zip(a, b))), "frames": len(a)}


def _name(spec: str) -> str:
    return spec or "full"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--net", default="networks/junction.net.xml")
    ap.add_argument("--routes", default="routes/junction.rou.xml")
    ap.add_argument("--seconds", type=float, default=30.0)
    ap.add_argument("--planner", default="pdm", help="the planner that drives the recorded rollout")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--drop", default="10,25,40", help="frame indices removed for the dropped-frame check")
    ap.add_argument("--json", default="", help="write every number here")
    a = ap.parse_args(argv)
    torch.set_num_threads(1)
    obs, m, route = record(a.net, a.routes or None, a.seconds, a.planner, a.seed)
    cmds = [o.command for o in obs]
    print(f"recorded {len(obs)} frames with {a.planner} ({a.net}, {a.seconds:.0f} s); commands "
          + ", ".join(f"{c}x{n}" for c, n in _runs(cmds)))
    future = future_local(obs)
    res: dict = {"frames": len(obs), "commands": cmds, "variants": {}, "pairs": {}, "dropped": {}}
    for mode, prefix in (("network", NETWORK), ("shipped", "")):
        tr = {}
        for v in VARIANTS:
            spec = ",".join(filter(None, (v, prefix)))
            tr[v] = replay(spec, obs, m, route, a.seed)
            if mode == "network":
                K = int(next((kv.split("=")[1] for kv in v.split(",") if kv.startswith("K=")), 4))
                res["variants"][_name(v)] = summarise(v, tr[v], K, future)
        res["pairs"][mode] = {f"{_name(x)} vs {_name(y)}": compare(tr[x], tr[y]) for x, y in PAIRS}
    drop = {int(i) for i in a.drop.split(",") if i}
    obs_d = drop_frames(obs, drop)
    trd = {v: replay(",".join(filter(None, (v, NETWORK))), obs_d, m, route, a.seed) for v in DROP_VARIANTS}
    res["dropped"] = {"dropped_indices": sorted(drop), "frames": len(obs_d),
                      "validity": {_name(v): summarise(v, trd[v], 4).get("validity_mean_of_K") for v in DROP_VARIANTS},
                      "pairs": {f"{_name(x)} vs {_name(y)}": compare(trd[x], trd[y])
                                for x, y in zip(DROP_VARIANTS, DROP_VARIANTS[1:])}}
    report(res)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(res, f, indent=1)
    return 0


def _runs(xs):
    out = []
    for x in xs:
        if out and out[-1][0] == x:
            out[-1][1] += 1
        else:
            out.append([x, 1])
    return out


def _f(d: dict, key="mean") -> str:
    return "-" if not d or d.get("n", 0) == 0 else f"{d[key]:.3f}"


EXPLAINED = {  # identical outputs that are not bugs
    "memory=command vs memory=continuity": "expected: consecutive frames keep the chain intact (see the dropped frames)",
    "memory=none vs ssmq=off": "by construction: no entry leaves Q unchanged (eq. 15)",
}


def _pair_line(k: str, c: dict) -> str:
    flag = ""
    if c["network_max_m"] == 0.0:
        flag = "  IDENTICAL" + (f" ({EXPLAINED[k]})" if k in EXPLAINED else " <-- BUG?")
    return (f"  {k:38s} modes {c['network_max_m']:7.3f}  plan max {c['plan_max_m']:7.3f} mean {c['plan_mean_m']:6.3f}  "
            f"{c['network_frames_differ']:3d}/{c['frames']} frames  choice {c['choice_differs']:3d}{flag}")


COLUMNS = [  # header, (summary key, statistic) or validity key
    ("valid", "valid"), ("pres", "present"), ("cmd", "cmd_ok"), ("chain", "chain"), ("f>0", None),
    ("g", ("gate_g", "mean")), ("g p95", ("gate_g", "p95")), ("g top", ("gate_g_top_mode", "mean")),
    ("r", ("reliability_r", "mean")), ("d top", ("aligned_distance_top_mode_m", "p50")), ("U/Q", ("U_over_Q", "mean")),
    ("FM", ("fmref_correction_mean_m", "mean")), ("FMp95", ("fmref_correction_mean_m", "p95")),
    ("FM6s", ("fmref_correction_last_m", "mean")), ("FMtop", ("fmref_correction_top_mode_m", "mean")),
    ("L2", "l2_plan_vs_recorded_m"), ("L2min", "l2_best_mode_vs_recorded_m")]


def _cell(s: dict, key) -> str:
    if key is None:
        return f"{s.get('frames_with_a_valid_entry', 0):.2f}"
    if isinstance(key, tuple):
        return _f(s[key[0]], key[1])
    if key.startswith("l2_"):
        return f"{s[key]:.2f}" if key in s else "-"
    return f"{s.get('validity_mean_of_K', {}).get(key, 0):.2f}"


def report(res: dict) -> None:
    print("\nper variant (network only: select=learned,retime=off). valid/pres/cmd/chain: mean entries of K per frame "
          "(valid after the strategy's rules / present / command-consistent / on the frame chain); f>0: frames with a "
          "valid entry;\ng: SSM-Q gate per mode (frames with a valid entry), top: the most likely mode, r: reliability "
          "r_cnt r_dist, d top: its aligned distance (m, p50), U/Q: |U| / |Q|;\nFM: ||FM-Ref refined - unrefined|| per "
          "mode (m, mean over waypoints; p95; at 6 s; the most likely mode); L2: chosen plan / best mode vs the "
          "recording planner's future (m)")
    print(f"{'variant':21s} " + " ".join(f"{h:>5s}" for h, _ in COLUMNS))
    for v, s in res["variants"].items():
        print(f"{v:21s} " + " ".join(f"{_cell(s, k):>5s}" for _, k in COLUMNS))
    for mode, pairs in res["pairs"].items():
        print(f"\npairs that should differ ({mode}): max |Δ| of the modes, max / mean |Δ| of the chosen plan (m)")
        for k, c in pairs.items():
            print(_pair_line(k, c))
    d = res["dropped"]
    print(f"\ndropped frames {d['dropped_indices']} ({d['frames']} frames left), network only; validity (mean of K):")
    for v, vm in d["validity"].items():
        print(f"  {v:20s} " + ("-" if vm is None else "  ".join(f"{k} {x:.2f}" for k, x in vm.items())))
    for k, c in d["pairs"].items():
        print(_pair_line(k, c))


if __name__ == "__main__":
    sys.exit(main())
