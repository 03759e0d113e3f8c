"""Expert demonstrations from SUMO: `python -m planner.data --out data/ [--workers 2] [--quick]`.

The expert is SUMO's own driver on the ego's route (ExpertPlanner, controls_ego False). Every 0.1 s
step becomes a frame (features of the Observation the planner would see) with the expert's actual
6 s future at 2 Hz from the RolloutLog. One .npz per scenario, written atomically, so a rerun skips
finished scenarios (resumable). Scenarios: the project networks (with their routes files and with
generated traffic) plus procedurally generated nets (netgenerate grid/spider/rand). Validation
holds out whole generated networks and seeds.

Recovery: the stored frames are re-framed at train time around perturbed ego states (planner.train,
PlanTF-style), with the target's first seconds blended from the perturbed pose back onto the expert path.
"""

from __future__ import annotations

import argparse
import glob
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

from planner.features import T_FUT, build_features, se2_inv_apply

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STEPS_PER_WP = 5  # 0.5 s waypoints from 0.1 s states

GEN_NETS = {  # name: netgenerate args (train) ; held-out ones end with _val
    "grid3": ["--grid", "--grid.number", "3", "--grid.length", "120", "--default.lanenumber", "2"],
    "grid4": ["--grid", "--grid.number", "4", "--grid.length", "90", "--default.lanenumber", "1"],
    "spider": ["--spider", "--spider.arm-number", "5", "--spider.circle-number", "3", "--spider.space-radius", "70"],
    "rand1": ["--rand", "--rand.iterations", "40", "--seed", "1", "--default.lanenumber", "2"],
    "rand2": ["--rand", "--rand.iterations", "30", "--seed", "2"],
    "grid_val": ["--grid", "--grid.number", "3", "--grid.length", "100", "--default.lanenumber", "1"],
    "rand_val": ["--rand", "--rand.iterations", "35", "--seed", "7", "--default.lanenumber", "2"],
}
PROJECT_NETS = ["junction", "t_junction", "arterial", "roundabout", "highway_merge"]


def make_gen_net(out_dir: str, name: str) -> str:
    path = os.path.join(out_dir, "nets", f"{name}.net.xml")
    if os.path.isfile(path):
        return path
    os.makedirs(os.path.dirname(path), exist_ok=True)
    exe = os.path.join(os.path.dirname(sys.executable), "netgenerate")
    tmp = path + ".tmp.net.xml"
    subprocess.run([exe, *GEN_NETS[name], "--tls.guess", "true", "--no-turnarounds", "true",
                    "--default.speed", "13.89", "-o", tmp], check=True, capture_output=True)
    os.replace(tmp, path)
    return path


def scenarios(out_dir: str, quick: bool = False) -> list[dict]:
    """The scenario list: (net, routes or None, seed, seconds, split)."""
    sc = []
    n_seeds = 2 if quick else 24
    secs = 60.0 if quick else 120.0
    for net in PROJECT_NETS:
        netp = os.path.join(ROOT, "networks", f"{net}.net.xml")
        rou = os.path.join(ROOT, "routes", f"{net}.rou.xml")
        for s in range(n_seeds):
            sc.append(dict(net=netp, routes=rou if s % 3 == 0 else None, seed=s, seconds=secs, split="train"))
        for s in (1000, 1001):  # held-out seeds
            sc.append(dict(net=netp, routes=None, seed=s, seconds=secs, split="val"))
    for name in GEN_NETS:
        val = name.endswith("_val")
        for s in range(3 if val else (2 if quick else 8)):
            sc.append(dict(net=("gen", name), routes=None, seed=100 + s, seconds=secs, split="val" if val else "train"))
    for i, s in enumerate(sc):
        netname = s["net"][1] if isinstance(s["net"], tuple) else os.path.basename(s["net"]).removesuffix(".net.xml")
        s["id"] = f"{s['split']}-{netname}-{'rou' if s['routes'] else 'gen'}-s{s['seed']}"
    return sc


def run_scenario(sc: dict, out_dir: str) -> tuple[str, int, str]:
    from cosim.map import load_map
    from cosim.map.route import build_route, continuation
    from cosim.planners.simple import ExpertPlanner
    from cosim.rollout import RolloutConfig, run_rollout
    from cosim.traffic import prepare_scenario
    from cosim.world import World, WorldConfig

    dst = os.path.join(out_dir, sc["split"], sc["id"] + ".npz")
    if os.path.isfile(dst):
        return sc["id"], -1, "cached"
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    net = make_gen_net(out_dir, sc["net"][1]) if isinstance(sc["net"], tuple) else sc["net"]
    t0 = time.time()
    try:
        m = load_map(net)
        with tempfile.TemporaryDirectory() as tmp:
            scen = prepare_scenario(m, sc["routes"], tmp, sc["seed"], sc["seconds"])
            route = build_route(m, list(scen.ego_route))
            planner = ExpertPlanner()
            world = World(WorldConfig(net, scen.route_files, scen.additional_files, seed=sc["seed"], warmup_s=20.0,
                                      controlled_ego=False), m.tls_ids, continuation=lambda e: continuation(m, e))
            feats = []
            world.start()
            try:
                log = run_rollout(world, m, route, planner, sc["seed"],
                                  RolloutConfig(seconds=sc["seconds"], plan_every_steps=1),
                                  frame_hooks=(lambda obs, plan: feats.append(build_features(obs)),))
            finally:
                world.close()
    except Exception as e:  # a scenario SUMO refuses is skipped, not fatal
        return sc["id"], 0, f"skipped: {type(e).__name__}: {str(e)[:120]}"
    ego = np.array(log.ego)
    n_ok = len(ego) - 1 - T_FUT * STEPS_PER_WP
    steps = np.array([f.step for f in log.frames])
    keep = np.flatnonzero(steps <= n_ok)
    if len(keep) < 20:
        np.savez(dst, n=0)
        return sc["id"], 0, "too short"
    fut = np.zeros((len(keep), T_FUT, 3), np.float32)
    for j, i in enumerate(keep):
        st = steps[i]
        x, y, h = ego[st, :3]
        f = ego[st + STEPS_PER_WP * np.arange(1, T_FUT + 1)]
        fut[j, :, :2] = se2_inv_apply(f[:, :2], x, y, h)
        fut[j, :, 2] = np.arctan2(np.sin(f[:, 2] - h), np.cos(f[:, 2] - h))
    out = {k: np.stack([feats[i][k] for i in keep]) for k in feats[0]}
    out["future"] = fut
    out["frame_id"] = np.array([log.frames[i].frame_id for i in keep])
    tmpf = dst + ".tmp.npz"
    np.savez_compressed(tmpf, **out)
    os.replace(tmpf, dst)
    return sc["id"], len(keep), f"{time.time() - t0:.0f}s ({log.end_reason})"


def _work(args):
    return run_scenario(*args)


def load_split(out_dir: str, split: str) -> list[dict]:
    """All scenario arrays of a split (each a dict of per-frame arrays, frames in time order)."""
    res = []
    for p in sorted(glob.glob(os.path.join(out_dir, split, "*.npz"))):
        with np.load(p) as z:
            if "future" in z:
                res.append({k: z[k] for k in z.files})
    return res


def run_pool(work, jobs: list, workers: int, out_dir: str) -> int:
    """Run work(job) -> (scenario id, frames, message) over jobs on a process pool with a progress bar;
    the total of new frames. The generated nets are built first (workers must not race to build one)."""
    from multiprocessing import Pool

    from tqdm import tqdm

    for name in GEN_NETS:  # netgenerate is quick
        make_gen_net(out_dir, name)
    total = 0
    with Pool(workers) as pool:
        bar = tqdm(pool.imap_unordered(work, jobs), total=len(jobs), unit="scen")
        for sid, n, msg in bar:
            total += max(n, 0)
            bar.write(f"{sid}: {n} frames, {msg}")
    return total


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default="data")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="fewer seeds (smoke test)")
    a = ap.parse_args(argv)
    total = run_pool(_work, [(s, a.out) for s in scenarios(a.out, a.quick)], a.workers, a.out)
    print(f"done: {total} new frames in {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
