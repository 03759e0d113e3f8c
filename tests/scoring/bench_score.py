"""Timing of the subscores for one frame (not a test; run ``python tests/scoring/bench_score.py``).

Scene: 2 proposals x 41 steps, 30 vehicles, ~340 map polygons with 4-8 vertices each (SUMO lane shapes average 5-9) (curved
lane / roadblock strips along a grid of roads), a red connector. LQR simulation is excluded.
"""

from __future__ import annotations

import cProfile
import pstats
import sys
import time

import numpy as np

from cosim.control import make_state, plan_to_reference, simulate
from cosim.scoring import ScorerConfig, ScoringAgents, ScoringMap, ScoringScene, score_proposals


def _strip(y0: float, y1: float, x0: float, x1: float, n: int, wiggle: float) -> np.ndarray:
    x = np.linspace(x0, x1, n)
    dy = wiggle * np.sin(x / 15.0)
    return np.concatenate([np.stack([x, y0 + dy], 1), np.stack([x[::-1], y1 + dy[::-1]], 1)])


def build_bench_scene(n_agents: int = 30, seed: int = 0) -> tuple[ScoringScene, np.ndarray]:
    rng = np.random.default_rng(seed)
    polys, types, ids, route = [], [], [], []
    # 10 parallel east-west roads (3 lanes each + roadblock) split into 8 pieces of 40 m.
    for r in range(10):
        yc = 40.0 * (r - 2)
        for k in range(8):
            x0, x1 = -100.0 + 40.0 * k, -60.0 + 40.0 * k
            polys.append(_strip(yc - 5.25, yc + 5.25, x0, x1, 4, 0.3))
            types.append("ROADBLOCK")
            ids.append(f"rb{r}_{k}")
            for lane in range(3):
                polys.append(_strip(yc - 5.25 + 3.5 * lane, yc - 1.75 + 3.5 * lane, x0, x1, 4, 0.3))
                types.append("LANE")
                ids.append(f"l{r}_{k}_{lane}")
                if r == 2:
                    route.append(ids[-1])
    # junction areas and connectors
    for j in range(12):
        cx = -80.0 + 30.0 * j
        polys.append(np.array([[cx - 6, -6.0], [cx + 6, -6.0], [cx + 6, 6.0], [cx - 6, 6.0]]))
        types.append("INTERSECTION")
        ids.append(f"j{j}")
        polys.append(_strip(-5.25, -1.75, cx - 6, cx + 6, 4, 0.1))
        types.append("LANE_CONNECTOR")
        ids.append(f"c{j}")
        route.append(ids[-1])
    centerline = np.stack([np.linspace(-100, 220, 161), np.zeros(161)], 1)
    smap = ScoringMap.build(polys, types, ids, route, centerline)

    t = 0.1 * np.arange(41)
    x0 = rng.uniform(-60, 150, n_agents)
    y0 = rng.choice([-3.5, 0.0, 3.5, 36.5, 40.0], n_agents)
    v = rng.uniform(0, 12, n_agents)
    boxes = np.zeros((41, n_agents, 5))
    boxes[..., 0] = x0 + v * t[:, None]
    boxes[..., 1] = y0
    boxes[..., 3], boxes[..., 4] = 4.6, 1.9
    red = np.zeros((41, smap.n_polygons), bool)
    red[:, ids.index("c5")] = True
    agents = ScoringAgents.build(boxes, np.ones((41, n_agents), bool), np.broadcast_to(v, (41, n_agents)),
                                 np.ones(n_agents, bool), red)
    ego = make_state(-10.0, 0.0, 0.0, 10.0)
    plans = np.stack([
        np.stack([-10 + 10 * t[1:], np.zeros(40), np.zeros(40)], 1),
        np.stack([-10 + 11 * t[1:], 0.8 * np.sin(t[1:]), 0.05 * np.ones(40)], 1),
    ])
    states = simulate(plan_to_reference(ego, plans, 0.1, 4.0, 0.1), ego)
    return ScoringScene(smap, agents), states


def main() -> None:
    scene, states = build_bench_scene()
    cfg = ScorerConfig()
    history = np.zeros((14, 11))
    history[:, 0] = -10 - 1.0 * np.arange(14, 0, -1)
    history[:, 3] = 10.0
    score_proposals(states, scene, cfg, history)  # warm caches
    n = 300
    t0 = time.perf_counter()
    for _ in range(n):
        score_proposals(states, scene, cfg, history)
    ms = (time.perf_counter() - t0) / n * 1e3
    print(f"score_proposals (B=2, T=41, 30 agents, {scene.map.n_polygons} polygons): {ms:.3f} ms/frame")
    if "--profile" in sys.argv:
        pr = cProfile.Profile()
        pr.enable()
        for _ in range(100):
            score_proposals(states, scene, cfg, history)
        pr.disable()
        pstats.Stats(pr).sort_stats("cumulative").print_stats(30)


if __name__ == "__main__":
    main()
