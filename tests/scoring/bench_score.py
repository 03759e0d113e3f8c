"""Timing of the subscores for one frame (not a test; run ``python tests/scoring/bench_score.py``).

Scene: 2 proposals x 41 steps, 30 vehicles (a queue in the ego lane, traffic alongside, one
stopped car the ego reaches), ~340 map polygons with 4-8 vertices each (SUMO lane shapes average 5-9) (curved
lane / roadblock strips along a grid of roads), a red connector. LQR simulation is excluded.
"""

from __future__ import annotations

import cProfile
import dataclasses
import pstats
import sys
import time

import numpy as np

from cosim.control import make_state, plan_to_reference, simulate
from cosim.scoring import ScorerConfig, ScoringAgents, ScoringMap, ScoringScene, score_proposals
from cosim.scoring.comfort import extended_comfort


def _strip(y0: float, y1: float, x0: float, x1: float, n: int, wiggle: float) -> np.ndarray:
    x = np.linspace(x0, x1, n)
    dy = wiggle * np.sin(x / 15.0)
    return np.concatenate([np.stack([x, y0 + dy], 1), np.stack([x[::-1], y1 + dy[::-1]], 1)])


def build_bench_scene(n_agents: int = 30, seed: int = 0, stopped_car: bool = True) -> tuple[ScoringScene, np.ndarray]:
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
    # Ego lane (y = 0): a queue ahead and behind at ego speed, and one stopped car it reaches.
    # Adjacent lanes (y = +-3.5): traffic alongside. Far roads: the rest.
    n_far = n_agents - 8 - 10 - 1
    x0 = np.concatenate([[-60, -40, 15, 45, 65, 85, 105, 125], rng.uniform(-40, 60, 10), [35.0],
                         rng.uniform(-60, 150, n_far)])
    y0 = np.concatenate([np.zeros(8), rng.choice([-3.5, 3.5], 10), [0.0], rng.choice([36.5, 40.0, 80.0], n_far)])
    v = np.concatenate([np.full(8, 10.0), rng.uniform(6, 13, 10), [0.0], rng.uniform(0, 12, n_far)])
    if not stopped_car:
        y0[18] = 80.0  # move it to a far road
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


def _time(scene: ScoringScene, states: np.ndarray, cfg: ScorerConfig, history: np.ndarray, label: str) -> None:
    score_proposals(states, scene, cfg, history)  # warm caches
    n, reps = 200, 7
    per_rep, cpu = [], []
    for _ in range(reps):
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(n):
            score_proposals(states, scene, cfg, history)
        per_rep.append((time.perf_counter() - t0) / n * 1e3)
        cpu.append((time.process_time() - c0) / n * 1e3)
    print(
        f"{label:58s} perf_counter min {min(per_rep):.3f} / median {sorted(per_rep)[reps // 2]:.3f} ms, "
        f"process CPU min {min(cpu):.3f} ms"
    )


def main() -> None:
    scene, states = build_bench_scene()
    cfg = ScorerConfig()
    history = np.zeros((14, 11))
    history[:, 0] = -10 - 1.0 * np.arange(14, 0, -1)
    history[:, 3] = 10.0
    n_obj, n_poly = scene.agents.n_objects, scene.map.n_polygons
    print(f"score_proposals, B=2, T=41, {n_obj} agents, {n_poly} polygons, HC history 14:")
    _time(scene, states, cfg, history, "ego reaches a stopped car (24 overlaps, fcl narrow phase)")
    _time(scene, states, dataclasses.replace(cfg, collision_narrow_phase="sat"), history,
          "ego reaches a stopped car (24 overlaps, sat narrow phase)")
    scene2, states2 = build_bench_scene(stopped_car=False)
    _time(scene2, states2, cfg, history, "no overlaps")
    # The rest of score_plan besides the LQR simulation: human scored alone (B = 1), EC.
    n = 1000
    t0 = time.perf_counter()
    for _ in range(n):
        score_proposals(states[1:], scene, cfg, None)
    t1 = time.perf_counter()
    for _ in range(n):
        extended_comfort(states[1:], states[:1], 5, cfg)
    t2 = time.perf_counter()
    print(f"{'human filter: score_proposals B=1 (stopped-car scene)':58s} {(t1 - t0) / n * 1e3:.3f} ms")
    print(f"{'EC against the previous frame':58s} {(t2 - t1) / n * 1e3:.3f} ms")
    if "--profile" in sys.argv:
        pr = cProfile.Profile()
        pr.enable()
        for _ in range(100):
            score_proposals(states, scene, cfg, history)
        pr.disable()
        pstats.Stats(pr).sort_stats("cumulative").print_stats(30)


if __name__ == "__main__":
    main()
