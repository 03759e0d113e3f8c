"""Inference latency per plan (one thread): `python -m planner.bench [--opts ssmq=off] [--n 300]`.

A synthetic scene with 32 agents and 64 polylines (20 points) around the ego; consecutive frames so the
SSM-Q memory is full (K valid entries). Times MomADv2Planner.plan (features + model + memory).
"""

from __future__ import annotations

import argparse
import sys
import time

from cosim.threads import single_thread

if __name__ == "__main__":  # one BLAS thread, as `cosim sim` plans (set before NumPy loads OpenBLAS)
    single_thread()

import numpy as np  # noqa: E402


def synthetic_obs(frame: int, rng, n_agents=32, n_polys=64):
    from cosim.types import AgentStates, MapPolylines, Observation

    t = 0.5 * frame
    ego = np.zeros(11)
    ego[0], ego[3] = 10.0 * t, 10.0
    a = AgentStates(np.arange(n_agents), rng.uniform(-60, 60, (n_agents, 2)) + [ego[0], 0], rng.uniform(-3, 3, n_agents),
                    rng.uniform(0, 15, n_agents), np.zeros(n_agents), np.full(n_agents, 4.5), np.full(n_agents, 1.8),
                    np.zeros(n_agents, np.int8))
    xs = np.linspace(-40, 40, 20)
    pts = np.stack([np.column_stack([xs + ego[0] + rng.uniform(-30, 30), np.full(20, rng.uniform(-40, 40))])
                    for _ in range(n_polys)])
    mp = MapPolylines(pts, rng.integers(0, 4, n_polys).astype(np.int8), np.arange(n_polys), np.full(n_polys, 13.9),
                      rng.random(n_polys) < 0.3, np.zeros(n_polys, np.int8))
    return Observation(frame, frame - 1, t, ego, ego[None].repeat(20, 0), a, mp, ("e",), 10.0 * t, 1)


def measure(opts: str = "", n: int = 300) -> dict:
    """Latency of MomADv2 on synthetic frames with 32 agents and 64 polylines, one thread: the whole plan()
    (no map here, so the learned choice) and the network alone (features to FM-Ref), p50/p90/p99 in ms."""
    from planner.agent import MomADv2Planner

    p = MomADv2Planner.from_spec(opts)  # torch sets one thread (the engine); BLAS has the process's (main)
    rng = np.random.default_rng(0)
    obs = [synthetic_obs(i, rng) for i in range(n + 20)]
    p.reset(None, None, 0)
    ts = []
    for i, o in enumerate(obs):
        t0 = time.perf_counter()
        p.plan(o)
        if i >= 20:
            ts.append((time.perf_counter() - t0) * 1e3)
    ts, net = np.array(ts), np.array(p.network_ms[20:])
    out = {f"{k}_p{q}_ms": float(np.percentile(v, q)) for k, v in (("plan", ts), ("network", net)) for q in (50, 90, 99)}
    out["n_valid"] = p.last_info.get("n_valid")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--opts", default="")
    ap.add_argument("--n", type=int, default=300)
    a = ap.parse_args(argv)
    r = measure(a.opts, a.n)
    print(f"momadv2[{a.opts or 'full'}] latency, 1 thread, 32 agents / 64 polylines: network p50 {r['network_p50_ms']:.2f} ms "
          f"p90 {r['network_p90_ms']:.2f} ms p99 {r['network_p99_ms']:.2f} ms; whole plan p50 {r['plan_p50_ms']:.2f} ms "
          f"p99 {r['plan_p99_ms']:.2f} ms (memory entries valid: {r['n_valid']})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
