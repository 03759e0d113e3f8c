"""Inference latency per plan (one thread): `python -m planner.bench [--opts ssmq=off] [--n 300]`.

A synthetic scene with 32 agents and 64 polylines (20 points) around the ego; consecutive frames so the
SSM-Q memory is full (K valid entries). Times MomADv2Planner.plan (features + model + memory).
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np
import torch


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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--opts", default="")
    ap.add_argument("--n", type=int, default=300)
    a = ap.parse_args(argv)
    from planner.agent import MomADv2Planner

    torch.set_num_threads(1)
    p = MomADv2Planner.from_spec(a.opts)
    torch.set_num_threads(1)
    rng = np.random.default_rng(0)
    obs = [synthetic_obs(i, rng) for i in range(a.n + 20)]
    p.reset(None, None, 0)
    ts = []
    for i, o in enumerate(obs):
        t0 = time.perf_counter()
        p.plan(o)
        if i >= 20:
            ts.append((time.perf_counter() - t0) * 1e3)
    ts = np.array(ts)
    print(f"momadv2[{a.opts or 'full'}] plan latency, 1 thread, 32 agents / 64 polylines: "
          f"p50 {np.percentile(ts, 50):.2f} ms  p90 {np.percentile(ts, 90):.2f} ms  p99 {np.percentile(ts, 99):.2f} ms "
          f"(memory entries valid: {p.last_info.get('n_valid')})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
