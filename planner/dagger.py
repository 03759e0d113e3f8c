"""Closed-loop data aggregation (DAgger): `python -m planner.dagger --data data --round R [--workers 2] [--quick]`.

Round R rolls out the current MomADv2 (`--planner`, default the shipped checkpoint) in SUMO on the
training scenarios of planner.data (new seeds per round, one in three with a hard-scenario type of
cosim/scenarios; the held-out networks and seeds stay out, and no network shipped inside the
eclipse-sumo package is ever used) and labels every planning frame
it visits with the teacher, PDM-Closed, planning its 6 s from the same observation: the teacher can
act from any state, so the states the learner drifts into get a label that leads back. As in
DAgger, the executed plan is the teacher's with probability beta = BETA0 ** R (round 0: pure
teacher), else the learner's; with probability PERTURB_P a frame starts a lateral push (a ramp to
±PUSH_M over 2 s) of the executed plan, to visit recovery states. The learner plans every frame, so
its memory (SSM-Q) sees the rollout it drives.

Output: data/dagger/r<R>/<scenario>.npz in planner.data's format (`future` = the teacher's 6 s at
2 Hz in the ego frame); `planner.train` trains on data/train plus every data/dagger/r*/ round. One
file per scenario, written atomically: a rerun skips finished scenarios.
"""

from __future__ import annotations

import argparse
import glob
import os
import sys
import tempfile
import time

import numpy as np

from planner.data import T_FUT, load_split, make_gen_net, run_pool, scenarios

BETA0 = 0.5
PERTURB_P = 0.05  # per planning frame
PUSH_M = 1.0
PUSH_S = 2.0
SEED_OFFSET = 5000  # round R uses the training scenarios' seeds + SEED_OFFSET * (R + 1)
HARD_EVERY = 3  # one training scenario in 3 also runs a hard-scenario type (cosim/scenarios)


class DaggerPlanner:
    """Runs learner and teacher on every observation, records (features, teacher label), executes a mix."""

    name = "dagger"
    controls_ego = True

    def __init__(self, learner, teacher, beta: float, seed: int, perturb_p: float = PERTURB_P):
        self.learner, self.teacher, self.beta, self.perturb_p = learner, teacher, beta, perturb_p
        self.rng = np.random.default_rng(seed)
        self.rows: list[dict] = []
        self.push: tuple[float, float] | None = None  # (start time, offset) of a running lateral push

    def reset(self, m, route, seed: int) -> None:
        self.learner.reset(m, route, seed)
        self.teacher.reset(m, route, seed)

    def plan(self, obs):
        from planner.features import build_features

        t = self.teacher.plan(obs)
        mine = self.learner.plan(obs)
        if len(t.poses) >= T_FUT and abs(t.dt_s - 0.5) < 1e-9:
            loc = obs.to_local(t.poses[:T_FUT, :2])
            dh = np.arctan2(np.sin(t.poses[:T_FUT, 2] - obs.ego_state[2]), np.cos(t.poses[:T_FUT, 2] - obs.ego_state[2]))
            self.rows.append({**build_features(obs), "future": np.concatenate([loc, dh[:, None]], 1).astype(np.float32),
                              "frame_id": obs.frame_id})
        out = t if self.rng.random() < self.beta else mine
        return self._pushed(obs, out)

    def _pushed(self, obs, plan):
        if self.push is None and self.rng.random() < self.perturb_p:
            self.push = (obs.time_s, float(self.rng.uniform(-PUSH_M, PUSH_M)))
        if self.push is None:
            return plan
        t0, off = self.push
        if obs.time_s - t0 > 2 * PUSH_S:
            self.push = None  # held for PUSH_S after the ramp, then the learner / teacher is on its own again
            return plan
        from dataclasses import replace

        tau = obs.time_s - t0 + plan.dt_s * np.arange(1, len(plan.poses) + 1)
        d = off * np.clip(tau / PUSH_S, 0.0, 1.0)
        p = plan.poses.copy()
        p[:, 0] -= d * np.sin(p[:, 2])
        p[:, 1] += d * np.cos(p[:, 2])
        return replace(plan, poses=p)


def collect(sc: dict, out_dir: str, rnd: int, learner_spec: str) -> tuple[str, int, str]:
    """One scenario of round `rnd`: roll out, label, write data/dagger/r<rnd>/<id>.npz."""
    from cosim.map import load_map
    from cosim.planners import make_planner
    from cosim.scenarios import NoPlace
    from cosim.session import ScenarioSpec, run_scenario

    dst = os.path.join(out_dir, "dagger", f"r{rnd}", sc["id"] + ".npz")
    if os.path.isfile(dst):
        return sc["id"], -1, "cached"
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    net = make_gen_net(out_dir, sc["net"][1]) if isinstance(sc["net"], tuple) else sc["net"]
    t0 = time.time()
    planner = DaggerPlanner(make_planner(learner_spec), make_planner("pdm"), BETA0 ** rnd, sc["seed"])
    try:
        m = load_map(net)
        with tempfile.TemporaryDirectory() as tmp:
            spec = ScenarioSpec(net, sc["routes"], sc["seconds"], sc["seed"], 20.0, sc.get("hard"))
            try:
                log = run_scenario(spec, planner, tmp, m)[2]
            except NoPlace:  # this net has no place for the hard type: its free traffic instead
                planner.rows.clear()
                log = run_scenario(ScenarioSpec(net, sc["routes"], sc["seconds"], sc["seed"], 20.0), planner, tmp, m)[2]
    except Exception as e:  # a scenario SUMO refuses is skipped, not fatal
        return sc["id"], 0, f"skipped: {type(e).__name__}: {str(e)[:120]}"
    rows = planner.rows
    if len(rows) < 10:
        np.savez(dst, n=0)
        return sc["id"], 0, "too short"
    out = {k: np.stack([r[k] for r in rows]) for k in rows[0]}
    tmpf = dst + ".tmp.npz"
    np.savez_compressed(tmpf, **out)
    os.replace(tmpf, dst)
    return sc["id"], len(rows), f"{time.time() - t0:.0f}s ({log.end_reason})"


def round_scenarios(out_dir: str, rnd: int, quick: bool = False) -> list[dict]:
    """planner.data's training scenarios with this round's seeds (validation networks and seeds
    excluded); every HARD_EVERY-th one also runs a hard-scenario type of the catalogue, in turn."""
    from cosim.scenarios import CATALOGUE

    types = list(CATALOGUE)
    res = []
    for i, s in enumerate(x for x in scenarios(out_dir, quick) if x["split"] == "train"):
        s = dict(s, seed=s["seed"] + SEED_OFFSET * (rnd + 1))
        if i % HARD_EVERY == 0:
            s["hard"] = types[(i // HARD_EVERY + rnd) % len(types)]
        s["id"] = s["id"].rsplit("-s", 1)[0] + (f"-{s['hard']}" if s.get("hard") else "") + f"-s{s['seed']}"
        res.append(s)
    return res


def load_rounds(out_dir: str) -> list[dict]:
    """Every aggregated round's scenario arrays (planner.train adds them to the training split)."""
    res = []
    for d in sorted(glob.glob(os.path.join(out_dir, "dagger", "r*"))):
        # planning frames, 0.5 s apart (the expert's data has a frame every 0.1 s): SSM-Q's history
        # windows step one frame per planning interval here
        res += [dict(s, frame_stride=1) for s in load_split(os.path.dirname(d), os.path.basename(d))]
    return res


def _work(args):
    return collect(*args)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", default="data")
    ap.add_argument("--round", type=int, default=1, help="round R: beta = %g ** R (default 1)" % BETA0)
    ap.add_argument("--planner", default="momadv2", help="the learner (default: the shipped MomADv2; momadv2:ckpt=PATH)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="fewer scenarios, 60 s each (smoke test)")
    ap.add_argument("--limit", type=int, default=0, help="only the first N scenarios")
    a = ap.parse_args(argv)
    sc = round_scenarios(a.data, a.round, a.quick)
    if a.limit:
        sc = sc[: a.limit]
    total = run_pool(_work, [(s, a.data, a.round, a.planner) for s in sc], a.workers, a.data)
    print(f"round {a.round} (beta {BETA0 ** a.round:g}): {total} new frames in {os.path.join(a.data, 'dagger', f'r{a.round}')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
