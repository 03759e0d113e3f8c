"""`make bench`: where the time goes, measured in one run on the default junction scenario.

Prints a table and writes JSON: the cost of every loop stage per 0.1 s step, end-to-end real-time
factors per planner, bare libsumo stepping of the same scenario and the evaluator's overhead over
it, scoring per frame, MomADv2 latency, peak worker memory, scaling with traffic, batch throughput.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import shutil
import sys
import tempfile
import time

from cosim.threads import blas_threads, single_thread

if __name__ == "__main__":
    # `make bench` times what `cosim sim` and the batch run: one BLAS thread, set before NumPy loads OpenBLAS
    single_thread()

import numpy as np  # noqa: E402

# (key, what, where in the results, op, target): every figure the performance issue names; a figure that
# could not be measured (its planner failed, a step was skipped) is reported as MISSED, never dropped
TARGET_SPECS = (
    ("stepping_ms_pdm", "stepping per 0.1 s step, PDM (ms)", ("planners", "pdm", "stepping_ms"), "<=", 0.25),
    ("stepping_overhead_ratio_pdm", "evaluator stepping / bare libsumo, PDM", ("planners", "pdm", "stepping_overhead_ratio"), "<=", 3.0),
    ("controller_ms_pdm", "LQR + bicycle for one ego per step (ms)", ("planners", "pdm", "controller_ms"), "<=", 0.03),
    ("score_all_ms", "scoring everything per frame (ms)", ("scoring", "score_all_ms"), "<=", 3.0),
    ("score_subscores_ms", "NAVSIM subscores per frame (ms)", ("scoring", "score_subscores_ms"), "<=", 1.0),
    ("momadv2_plan_p50_ms", "MomADv2 whole plan p50 (ms)", ("momadv2_latency", "p50_ms"), "<=", 10.0),
    ("momadv2_network_p50_ms", "MomADv2 network p50, 32 agents / 64 polylines (ms)",
     ("momadv2_latency", "synthetic_32_agents_64_polylines", "network_p50_ms"), "<=", 8.0),
    ("sim_marginal_rtf_momadv2", "cosim sim per simulated s beyond 10 s, MomADv2 (x real time)",
     ("whole_command", "momadv2", "marginal_rtf"), ">=", 40.0),
    ("sim_startup_s_momadv2", "cosim sim fixed start-up, MomADv2 (s)", ("whole_command", "momadv2", "startup_s"), "<=", 2.5),
    ("sim_startup_s_idm", "cosim sim fixed start-up, IDM (s)", ("whole_command", "idm", "startup_s"), "<=", 1.0),
    ("recording_share", "recording share of the cheapest rollout", ("recording_share_max",), "<=", 0.05),
    ("peak_rss_mb", "peak worker memory (MB)", ("peak_rss_mb",), "<=", 1536.0),
)


def _bare_sumo(net: str, routes: list[str], additional: list[str], seed: int, warmup_s: float, seconds: float,
               cold: bool = False) -> dict:
    """The same scenario stepped by bare libsumo: no ego, no readout (the world runs it). cold: sort 3 MB of
    numbers between steps, as much memory traffic as an evaluator's step, so SUMO steps with cold caches."""
    from cosim.world import bare_stepping

    data = np.random.default_rng(0).random(400_000) if cold else None
    return bare_stepping(net, routes, additional, seed, warmup_s, seconds, (lambda: np.sort(data)) if cold else None)


def _python_loop_ns(n: int = 200_000) -> float:
    """ns per iteration of a float loop shaped like the ego's tracker (cosim.control.simulate.track_float_steps)."""
    x, y, v = 0.0, 0.0, 1.0
    t0 = time.perf_counter()
    for _ in range(n):
        e = (x - 0.3) * 0.9 + (y - 0.1) * 0.2
        v = v + 0.01 * (1.0 - v) - 1e-4 * e
        x, y = x + v * 0.1, y + e * 1e-3
    return 1e9 * (time.perf_counter() - t0) / n


def _numpy_call_us(n: int = 50_000) -> float:
    """us per numpy call on an 8-element array (what the small-batch numpy paths pay per operation)."""
    a, b = np.arange(8.0), np.ones(8)
    t0 = time.perf_counter()
    for _ in range(n):
        np.add(a, b)
    return 1e6 * (time.perf_counter() - t0) / n


def machine_speed(repeat: int = 5) -> dict:
    """The machine's phase in two figures that do not depend on this project's code, median of `repeat`: its
    speed drifts by several times between days here (bare libsumo 0.08-0.64 ms a step), and with it every
    figure of the bench, so each bench records how fast the interpreter and numpy's dispatch were, at its
    start and at its end."""
    return {"python_loop_ns": float(np.median([_python_loop_ns() for _ in range(repeat)])),
            "numpy_call_us": float(np.median([_numpy_call_us() for _ in range(repeat)]))}


def _median_spread(runs: list[dict]) -> dict:
    """Per numeric figure of repeated measurements: the median, and [min, max] under `<key>_spread`."""
    out = dict(runs[-1])
    for k, v in runs[0].items():
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            vals = [float(r[k]) for r in runs]
            out[k] = float(np.median(vals))
            if len(vals) > 1:
                out[f"{k}_spread"] = [min(vals), max(vals)]
    out["repeats"] = len(runs)
    return out


def _compile_bytecode() -> bool:
    """Write the project's bytecode caches before timing `cosim sim` as a user runs it: a user's Python writes
    them on the first run and reads them after, but a machine with PYTHONDONTWRITEBYTECODE set (this
    project's CI and sandboxes) would compile every module from source in every timed run (about 0.2 s
    of start-up). Whether they could be written is reported."""
    import compileall

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    return all(compileall.compile_dir(os.path.join(root, pkg), quiet=2) for pkg in ("cosim", "planner"))


def _whole_command(net: str, routes: str, planner: str, durations: tuple[float, float], repeat: int, tmp: str) -> dict:
    """`cosim sim` as a user runs it (expert reference, scoring, recording): wall time of a short and a long
    run; the difference is what each further simulated second costs, the rest is the fixed start-up."""
    walls = {d: [] for d in durations}
    for i in range(repeat):
        for d in durations:
            out = os.path.join(tmp, f"sim-{planner.replace(':', '_')}-{d:g}-{i}")
            t0 = time.perf_counter()
            r = subprocess.run([sys.executable, "-m", "cosim", "sim", "--net", net, "--routes", routes, "--planner", planner,
                                "--seconds", f"{d:g}", "--seed", "0", "--out", out, "--quiet"], capture_output=True, text=True)
            if r.returncode != 0:
                return {"error": (r.stderr.strip().splitlines() or ["cosim sim failed"])[-1]}
            walls[d].append(time.perf_counter() - t0)
    short, long_ = durations
    # each repeat's short and long run are a pair, taken minutes apart from the others: the figures come
    # from each pair, then their median, so that the machine's drift between repeats widens the spread
    # instead of mixing a fast short run with a slow long one
    pairs = []
    for ws, wl in zip(walls[short], walls[long_]):
        per_s = max(wl - ws, 1e-9) / (long_ - short)
        pairs.append({"wall_short_s": ws, "wall_long_s": wl, "whole_rtf_long": long_ / wl, "marginal_rtf": 1.0 / per_s,
                      "startup_s": ws - short * per_s})
    return {"short_s": short, "long_s": long_, **_median_spread(pairs)}


def _stage_table(log) -> dict:
    st = log.stage_s
    steps, frames = max(st["steps"], 1), max(st["frames"], 1)
    world_io = st["world"] - st["sumo_step"]
    sim_s = log.times_s[-1] - log.times_s[0]
    return {
        "sumo_step_ms": 1000 * st["sumo_step"] / steps,
        "world_io_ms": 1000 * world_io / steps,
        "observation_ms_per_frame": 1000 * st["observation"] / frames,
        "planner_ms_per_plan": 1000 * st["planner"] / frames,
        "controller_ms": 1000 * st["controller"] / steps,  # LQR + bicycle per step
        "fit_ms_per_plan": 1000 * st.get("fit", 0.0) / frames,  # the new plan's reference profiles, per frame
        "observers_ms": 1000 * st["observers"] / steps,
        # share of the rollout's wall time without recording
        "recording_share": st.get("recording_total", st["observers"]) / max(log.wall_s - st["observers"], 1e-9),
        "recording_child_s": st.get("recording_child_s", 0.0),
        "recording_backlog_s": st.get("recording_backlog_s", 0.0),
        "stepping_ms": 1000 * (st["world"] + st["observation"] + st["controller"] + st.get("fit", 0.0) + st["observers"]) / steps,
        "wall_s": log.wall_s, "real_time_factor": sim_s / log.wall_s, "steps": steps, "frames": frames,
        "mean_agents": float(np.mean([len(a) for a in log.agents])),
    }


def _score_costs(log, m, expert) -> dict:
    from cosim.evaluation.frames import FRAME_BLOCK, frame_inputs, reference_plans, score_frames
    from cosim.evaluation.report import evaluate
    from cosim.observation import LaneLights
    from cosim.scoring.layers import agents_from_frames, scoring_map
    from cosim.scoring.config import ScorerConfig
    from cosim.scoring.scene import SceneBatch, ScoringScene
    from cosim.scoring.scorer import score_proposal_batch

    t0 = time.perf_counter()
    s = evaluate(log, m, expert)
    all_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    fr = score_frames(log, m, expert)
    frames_s = time.perf_counter() - t0
    # of which PDM-Closed re-planned at every scored frame (the EP normaliser): the same frames, planned alone
    T = ScorerConfig().n_samples
    scored = [f for f in log.frames if f.step + T - 1 < len(log.ego)][:fr["n_scored"]]
    inputs = [frame_inputs(log, f, int(f.step)) for f in scored]
    t0 = time.perf_counter()
    reference_plans(m, log.route, log.seed, inputs)
    ref_s = time.perf_counter() - t0
    # the NAVSIM subscores alone: two proposals (reference, agent) per frame, scenes given
    layers = scoring_map(m, log.route)
    lights = LaneLights(m)
    red = layers.red_light_mask(lights.lane_states_many(log.tls))
    ego = np.asarray(log.ego)
    steps = fr["steps"]
    scenes = [ScoringScene(layers.smap, agents_from_frames(log.agents[k:k + 41], red[k:k + 41])) for k in steps]
    states = [np.stack([ego[k:k + 41], ego[k:k + 41]]) for k in steps]
    hist = [ego[k - 15:k - 1] if k >= 15 else None for k in steps]
    # as the evaluation scores them: FRAME_BLOCK frames per call (cosim.evaluation.frames)
    blocks = [(np.stack(states[i:i + FRAME_BLOCK]), SceneBatch.stack(scenes[i:i + FRAME_BLOCK]), hist[i:i + FRAME_BLOCK])
              for i in range(0, len(steps), FRAME_BLOCK)]
    t0 = time.perf_counter()
    for st, batch, h in blocks:
        score_proposal_batch(st, batch, histories=h)
    sub_s = time.perf_counter() - t0
    n = max(len(steps), 1)
    return {"frames": int(n), "frames_per_call": FRAME_BLOCK, "score_subscores_ms": 1000 * sub_s / n,
            "score_frames_ms": 1000 * frames_s / n,
            "score_all_ms": 1000 * all_s / n, "score_reference_ms": 1000 * ref_s / max(len(scored), 1),
            "epdms": s.get("epdms")}


def _peak_rss_child(net: str, routes: str, planner: str, seconds: float) -> float:
    code = ("import resource, sys; from cosim.session import ScenarioSpec, run_scenario; "
            "from cosim.evaluation.report import evaluate; import shutil, tempfile; d = tempfile.mkdtemp(); "
            f"m, sc, log = run_scenario(ScenarioSpec({net!r}, {routes!r}, {seconds}, 0, 30.0), {planner!r}, d); "
            "evaluate(log, m, None); shutil.rmtree(d, ignore_errors=True); "
            "print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    try:
        return int(r.stdout.strip().splitlines()[-1]) / 1024.0
    except (ValueError, IndexError):
        return float("nan")


# a trip across the scaling grid lasts ~195 s, so a vehicle departing every SCALING_TRIP_S / n s keeps about n on the
# net after the warm-up (asked 20 / 100 / 300, measured 18 / 94 / 289; the earlier 600 s gave a third of that)
SCALING_TRIP_S = 195.0


def _scaling(tmp: str, sizes=(20, 100, 300), seconds: float = 20.0, repeat: int = 1) -> list[dict]:
    """A generated grid with about `sizes` vehicles on it: bare SUMO vs the evaluator's stepping (idm ego), `repeat`
    alternating pairs (medians, with the spread)."""
    import sumolib

    from cosim.session import ScenarioSpec, run_scenario

    net = os.path.join(tmp, "grid.net.xml")
    subprocess.run([sumolib.checkBinary("netgenerate"), "--grid", "--grid.number", "8", "--grid.length", "150",
                    "-L", "2", "--tls.guess", "true", "-o", net, "--no-turnarounds", "true"], check=True,
                   capture_output=True)
    import sumo

    out = []
    for n in sizes:
        trips = os.path.join(tmp, f"trips{n}.xml")
        period = SCALING_TRIP_S / n
        subprocess.run([sys.executable, os.path.join(sumo.SUMO_HOME, "tools", "randomTrips.py"), "-n", net, "-o", trips,
                        "--seed", "0", "-b", "0", "-e", "900", "--period", f"{period:.4f}", "--fringe-factor", "1",
                        "--min-distance", "600", "--validate"], check=True, capture_output=True,
                       env=dict(os.environ, SUMO_HOME=sumo.SUMO_HOME))
        spec = ScenarioSpec(net, trips, seconds, 0, 300.0)
        pairs = []
        for _ in range(max(repeat, 1)):  # bare and evaluator in turn: the ratio is taken pair by pair (the phase drifts)
            bare = _bare_sumo(net, [trips], [], 0, 300.0, seconds)
            st = _stage_table(run_scenario(spec, "idm", tmp)[2])
            pairs.append({"vehicles": bare["vehicles_at_end"], "bare_step_ms": bare["step_ms"],
                          "evaluator_stepping_ms": st["stepping_ms"], "ratio": st["stepping_ms"] / bare["step_ms"],
                          "agents_read_per_step": st["mean_agents"]})
        out.append({"target_vehicles": n, **_median_spread(pairs)})
    return out


def batch_worker_counts(cpus: int | None) -> list[int]:
    """1, 2, 4, 8, 16 workers, as many as the machine has cores for (at least 1 and 2)."""
    n = max(int(cpus or 1), 2)
    return [w for w in (1, 2, 4, 8, 16) if w <= n]


def _batch_throughput(tmp: str, root: str) -> dict:
    """The same suite with 1, 2, 4, ... workers (up to the cores): wall time, speed-up over one worker,
    identical results run by run. Two runs per worker of the largest count (at least 4)."""
    counts = batch_worker_counts(os.cpu_count())
    n_seeds = max(2, counts[-1])  # x 2 networks
    suite = os.path.join(tmp, "bench_suite.toml")
    with open(suite, "w") as f:
        f.write(f"""name = "bench"
seconds = 30
warmup_s = 30
seeds = {list(range(2000, 2000 + n_seeds))}
human = false
planners = ["pdm"]

[[scenarios]]
nets = ["{root}/networks/junction.net.xml", "{root}/networks/arterial.net.xml"]
routes = ["generated"]
""")
    from cosim.batch.results import RESULTS, read_records

    out: dict = {"worker_counts": counts}
    recs = {}
    for w in counts:
        d = os.path.join(tmp, f"batch{w}")
        t0 = time.perf_counter()
        r = subprocess.run([sys.executable, "-m", "cosim", "batch", "--suite", suite, "--workers", str(w), "--out", d,
                            "--quiet"], capture_output=True, text=True)
        out[f"workers_{w}_s"] = time.perf_counter() - t0
        out[f"workers_{w}_rc"] = r.returncode
        path = os.path.join(d, RESULTS)
        if not os.path.isfile(path):
            raise OSError(f"the {w}-worker batch wrote no {RESULTS} (exit code {r.returncode})")
        recs[w] = read_records(path)
        out[f"workers_{w}_epdms"] = {rec["id"]: (rec.get("metrics") or {}).get("epdms") for rec in recs[w]}
        out[f"speedup_{w}"] = out["workers_1_s"] / out[f"workers_{w}_s"]
    out["speedup"] = out["speedup_2"]
    cmps = {w: compare_results(recs[1], recs[w]) for w in counts[1:]}
    out["identical"] = all(c["identical"] for c in cmps.values())
    out["differences"] = {w: {k: v for k, v in c.items() if k != "identical" and v} for w, c in cmps.items()
                          if not c["identical"]}
    out["runs"] = 2 * n_seeds
    return out


_NOT_COMPARED = ("timing",)  # wall times: the only part of a record that may differ between two batches


def _canonical(rec: dict) -> str:
    # JSON text, so that NaN equals NaN and key order does not matter
    return json.dumps({k: v for k, v in rec.items() if k not in _NOT_COMPARED}, sort_keys=True, default=str)


def compare_results(a: list[dict], b: list[dict]) -> dict:
    """Are two batches' results.jsonl records the same, run by run?

    Records are matched by run id (the last record of an id wins, as the reports read them; the
    order of the lines is the order runs finished, which depends on the workers) and compared
    field by field, metrics, status and end reason included, everything but the wall times.
    """
    from cosim.batch.results import latest

    da, db = latest(a), latest(b)
    differing = sorted(i for i in da.keys() & db.keys() if _canonical(da[i]) != _canonical(db[i]))
    only_a, only_b = sorted(da.keys() - db.keys()), sorted(db.keys() - da.keys())
    return {"identical": bool(da) and not (differing or only_a or only_b), "runs_compared": len(da.keys() & db.keys()),
            "differing": differing, "only_in_first": only_a, "only_in_second": only_b}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="cosim-bench", description=__doc__)
    ap.add_argument("--net", default="networks/junction.net.xml")
    ap.add_argument("--routes", default="routes/junction.rou.xml")
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--planners", default="expert,idm,pdm,momadv2")
    ap.add_argument("--out", default="runs/bench/bench.json")
    ap.add_argument("--no-scaling", action="store_true", help="skip the traffic-scaling and batch-throughput parts")
    ap.add_argument("--repeat", type=int, default=3, help="measurements per figure; the median is reported (default 3)")
    ap.add_argument("--whole-seconds", default="10,60",
                    help="the short and long `cosim sim` durations of the whole-command figures (default 10,60)")
    a = ap.parse_args(argv)
    # MomADv2 plans on numpy (planner.numpy_net): torch is never imported here (as in `cosim sim`, the recorder's
    # fork is cheaper in a process without it)
    res: dict = {"scenario": {"net": a.net, "routes": a.routes, "seconds": a.seconds, "seed": 0},
                 "machine": {"cpus": os.cpu_count(), "blas_threads": blas_threads()}, "planners": {}}
    tmp = tempfile.mkdtemp(prefix="cosim-bench-")
    try:
        return _bench(a, res, tmp)
    finally:  # the rollouts, recordings and generated nets of the bench are not kept
        shutil.rmtree(tmp, ignore_errors=True)


def _bench(a: argparse.Namespace, res: dict, tmp: str) -> int:
    from cosim.errors import InputError
    from cosim.map import load_map
    from cosim.session import ScenarioSpec

    res["machine"]["speed_at_start"] = machine_speed()
    m = load_map(a.net)
    spec = ScenarioSpec(a.net, a.routes, a.seconds, 0, 30.0)
    res["bare_libsumo"] = _bare_sumo(a.net, [a.routes], [], 0, 30.0, a.seconds)
    from cosim.recording import Recorder

    t0 = time.perf_counter()  # one-time cost per process: hashing the net and the road mesh of this map
    Recorder(os.path.join(tmp, "warm.mcap"), m, spec, "warm").close()
    res["recording_first_open_s"] = time.perf_counter() - t0
    logs, bares = {}, [res["bare_libsumo"]]
    for p in a.planners.split(","):
        try:
            from cosim.planners import make_planner
            make_planner(p)
        except InputError as e:
            res["planners"][p] = {"error": str(e)}
            continue
        tables = []
        try:
            for i in range(max(a.repeat, 1)):
                # the overhead over bare libsumo pair by pair, the bare run just before the rollout: the machine's
                # speed drifts by up to 2x within a bench (bare 0.145-0.273 ms a step in one, twenty-fifth session)
                bares.append(_bare_sumo(a.net, [a.routes], [], 0, 30.0, a.seconds))
                log = _recorded_rollout(spec, p, tmp, m, i)
                t = _stage_table(log)
                t["bare_step_ms"] = bares[-1]["step_ms"]
                t["stepping_overhead_ratio"] = t["stepping_ms"] / t["bare_step_ms"]
                tables.append(t)
        except Exception as e:  # noqa: BLE001 - a planner that fails shows its targets as MISSED
            res["planners"][p] = {"error": f"{type(e).__name__}: {e}"}
            continue
        logs[p] = log
        res["planners"][p] = _median_spread(tables)
        res["planners"][p]["stepping_bare_pairs_ms"] = [[t["stepping_ms"], t["bare_step_ms"]] for t in tables]
    res["bare_libsumo"] = _median_spread(bares)
    res["bare_libsumo_cold"] = _median_spread([_bare_sumo(a.net, [a.routes], [], 0, 30.0, a.seconds, cold=True)
                                               for _ in range(max(a.repeat, 1))])
    shares = [(r["recording_share"], r.get("recording_share_spread")) for r in res["planners"].values()
              if "recording_share" in r]
    if shares:
        res["recording_share_max"], spread = max(shares, key=lambda x: x[0])
        if spread:
            res["recording_share_max_spread"] = spread
    else:
        res["recording_share_max"] = None
    if "pdm" in logs:
        res["scoring"] = _median_spread([_score_costs(logs["pdm"], m, logs.get("expert")) for _ in range(max(a.repeat, 1))])
    if "momadv2" in logs:
        res["momadv2_latency"] = _latency(logs["momadv2"], m, a.repeat)
        from planner.bench import measure

        res["momadv2_latency"]["synthetic_32_agents_64_polylines"] = _median_spread(
            [measure("", 200) for _ in range(max(a.repeat, 1))])
    rss = _median_spread([{"peak_rss_mb": _peak_rss_child(a.net, a.routes, "momadv2" if "momadv2" in logs else "pdm",
                                                          a.seconds)} for _ in range(max(a.repeat, 1))])
    res["peak_rss_mb"], res["peak_rss_mb_spread"] = rss["peak_rss_mb"], rss.get("peak_rss_mb_spread")
    short, long_ = (float(x) for x in a.whole_seconds.split(","))
    res["bytecode_compiled"] = _compile_bytecode()
    res["whole_command"] = {p: _whole_command(a.net, a.routes, p, (short, long_), max(a.repeat, 1), tmp)
                            for p in ("momadv2", "idm") if p in a.planners.split(",")}
    if not a.no_scaling:
        res["scaling"] = _scaling(tmp, repeat=max(a.repeat, 1))
        try:
            res["batch"] = _batch_throughput(tmp, os.path.abspath("."))
        except (OSError, KeyError, ValueError) as e:
            res["batch"] = {"error": str(e)}
    res["machine"]["speed_at_end"] = machine_speed()
    res["targets"] = _check(res)
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out, "w") as f:
        json.dump(res, f, indent=2)
    print(format_bench(res))
    print(f"written: {a.out}")
    return 0


def _recorded_rollout(spec, p: str, tmp: str, m, i: int):
    """One rollout with recording on, as in `cosim sim`; the recording's cost in the rollout's process."""
    from cosim.recording import make_recorder
    from cosim.session import run_scenario

    t0 = time.perf_counter()
    rec = make_recorder(os.path.join(tmp, f"{p.replace(':', '_')}-{i}.mcap"), m, spec, p)
    t_open = time.perf_counter() - t0
    try:
        _, _, log = run_scenario(spec, p, tmp, m, observers=(rec,))
    except BaseException:
        rec.close()  # the recorder's child process must not outlive a failed rollout
        raise
    if log.error:
        rec.close()
        raise RuntimeError(log.error)
    t0 = time.perf_counter()
    rec.end_rollout(log)
    t_end = time.perf_counter() - t0
    # the child's backlog when the rollout ends (its start-up: hashing the net, the road mesh; then
    # encoding lag) overlaps with the expert run and the scoring that follow in `cosim sim`
    backlog = rec.sync() if hasattr(rec, "sync") else 0.0
    t0 = time.perf_counter()
    rec.close()
    # recording = what the rollout's process spends on it: starting the recorder, the per-step observer
    # (packing and shipping each second to the child), the end record, closing the file
    log.stage_s["recording_total"] = t_open + log.stage_s["observers"] + t_end + time.perf_counter() - t0
    log.stage_s["recording_backlog_s"] = backlog
    log.stage_s["recording_child_s"] = getattr(rec, "flush_s", 0.0)
    return log


def _latency(log, m, repeat: int = 1) -> dict:
    """MomADv2 latency per plan, one thread, replanning the rollout's recorded frames (`repeat` passes, each
    from a reset: the median of their percentiles, with the spread)."""
    return _median_spread([_latency_pass(log, m) for _ in range(max(repeat, 1))])


def _latency_pass(log, m) -> dict:
    from cosim.observation import ObservationBuilder
    from cosim.planners import make_planner

    p = make_planner("momadv2")
    p.reset(m, log.route, 0)
    b = ObservationBuilder(m, log.route)
    ego = np.asarray(log.ego)
    times = []
    for f in log.frames:
        k = f.step
        obs = b.build(f.frame_id, f.prev_frame_id, log.times_s[k], ego[k], ego[max(0, k - 19):k + 1], log.agents[k],
                      log.tls[k], log.progress_m[k])
        t0 = time.perf_counter()
        p.plan(obs)
        times.append(1000 * (time.perf_counter() - t0))
    t = np.array(times)
    net = np.array(getattr(p, "network_ms", [np.nan]))
    return {"p50_ms": float(np.percentile(t, 50)), "p99_ms": float(np.percentile(t, 99)), "n": len(t),
            "network_p50_ms": float(np.percentile(net, 50)), "network_p99_ms": float(np.percentile(net, 99)),
            "mean_agents": float(np.mean([len(a) for a in log.agents]))}


def _lookup(res: dict, path: tuple):
    v = res
    for k in path:
        if not isinstance(v, dict) or k not in v:
            return None
        v = v[k]
    return v if isinstance(v, (int, float)) and not isinstance(v, bool) and np.isfinite(v) else None


def _check(res: dict) -> dict:
    """Every target with its value (None: not measured) and met / MISSED."""
    out = {}
    for key, what, path, op, target in TARGET_SPECS:
        v = _lookup(res, path)
        met = v is not None and (v <= target if op == "<=" else v >= target)
        why = None
        if v is None:
            owner = res.get(path[0], {}).get(path[1]) if path[0] in ("planners", "whole_command") and len(path) > 1 else None
            why = (owner or {}).get("error") if isinstance(owner, dict) else None
            why = why or "not measured"
        spread = None
        parent = res
        for k in path[:-1]:
            parent = parent.get(k, {}) if isinstance(parent, dict) else {}
        if isinstance(parent, dict):
            spread = parent.get(f"{path[-1]}_spread")
        out[key] = {"what": what, "value": v, "spread": spread, "target": f"{op} {target}", "met": bool(met), "why": why}
    return out


def format_bench(res: dict) -> str:
    bare = res["bare_libsumo"]
    spread = bare.get("step_ms_spread")
    L = [f"bench: {res['scenario']['net']} {res['scenario']['seconds']:.0f} s; bare libsumo "
         f"{bare['step_ms']:.3f} ms/step" + (f" [{spread[0]:.3f}, {spread[1]:.3f}] over {bare['repeats']} runs, each "
                                             "planner's overhead taken against the run just before its own"
                                             if spread else "") + f" ({bare['vehicles_at_end']:g} vehicles at the end)"]
    sp = [res.get("machine", {}).get(k) for k in ("speed_at_start", "speed_at_end")]
    if all(sp):
        L.append("  machine's phase (start / end of the bench): a Python float loop "
                 f"{sp[0]['python_loop_ns']:.0f} / {sp[1]['python_loop_ns']:.0f} ns an iteration, a numpy call on 8 elements "
                 f"{sp[0]['numpy_call_us']:.2f} / {sp[1]['numpy_call_us']:.2f} us; NumPy's BLAS on "
                 f"{res['machine'].get('blas_threads') or '?'} thread(s)")
    L.append(f"  {'planner':<10}{'sumo':>7}{'io':>7}{'obs/fr':>8}{'plan':>8}{'ctrl':>7}{'rec':>7}{'step':>7}{'x bare':>8}{'RTF':>8}")
    for p, r in res["planners"].items():
        if "error" in r:
            L.append(f"  {p:<10}{r['error']}")
            continue
        L.append(f"  {p:<10}{r['sumo_step_ms']:7.3f}{r['world_io_ms']:7.3f}{r['observation_ms_per_frame']:8.3f}"
                 f"{r['planner_ms_per_plan']:8.2f}{r['controller_ms']:7.3f}{r['observers_ms']:7.3f}"
                 f"{r['stepping_ms']:7.3f}{r['stepping_overhead_ratio']:8.2f}{r['real_time_factor']:8.1f}")
    L.append("  (ms per 0.1 s step; obs/plan per 2 Hz frame; step = world + observation + control + recording)")
    cold = res.get("bare_libsumo_cold")
    if cold:
        L.append(f"  bare libsumo with 3 MB of other work between steps (caches cold, as in any evaluator): "
                 f"{cold['step_ms']:.3f} ms/step ({cold['step_ms'] / res['bare_libsumo']['step_ms']:.1f}x the hot figure)")
    fits = {p: r["fit_ms_per_plan"] for p, r in res["planners"].items() if "fit_ms_per_plan" in r and r["fit_ms_per_plan"] > 0}
    if fits:
        L.append("  fitting each new plan's reference profiles (once per frame, in 'step'): "
                 + ", ".join(f"{p} {v:.3f} ms" for p, v in fits.items()))
    if "scoring" in res:
        s = res["scoring"]
        L.append(f"  scoring per frame: subscores {s['score_subscores_ms']:.2f} ms ({s.get('frames_per_call', 16):g} frames a call), both views + PDM reference "
                 f"{s['score_frames_ms']:.2f} ms (of which re-planning PDM-Closed for the EP reference "
                 f"{s.get('score_reference_ms', float('nan')):.2f} ms), everything {s['score_all_ms']:.2f} ms ({s['frames']} frames)")
    if "momadv2_latency" in res:
        q = res["momadv2_latency"]
        L.append(f"  MomADv2 latency (1 thread): network p50 {q.get('network_p50_ms', float('nan')):.2f} ms  "
                 f"p99 {q.get('network_p99_ms', float('nan')):.2f} ms; whole plan incl. post-processing and rule "
                 f"selection p50 {q['p50_ms']:.2f} ms  p99 {q['p99_ms']:.2f} ms (this scenario, {q['mean_agents']:.0f} agents)")
        syn = q.get("synthetic_32_agents_64_polylines")
        if syn:
            L.append(f"  MomADv2 latency, 32 agents / 64 polylines: network p50 {syn['network_p50_ms']:.2f} ms  "
                     f"p99 {syn['network_p99_ms']:.2f} ms")
    L.append(f"  recording: {100 * max(r.get('recording_share', 0) for r in res['planners'].values()):.1f} % of a rollout "
             f"(worst planner; encoding runs in a child process on another core; the child's backlog when a rollout ends, "
             f"absorbed by the expert run and scoring in `cosim sim`: up to "
             f"{max(r.get('recording_backlog_s', 0) for r in res['planners'].values()):.2f} s), plus "
             f"{res.get('recording_first_open_s', 0):.2f} s once per process for an in-process recorder (hashing the net, the road mesh)")
    L.append(f"  peak worker memory {res['peak_rss_mb']:.0f} MB")
    for r in res.get("scaling", []):
        spr = r.get("ratio_spread")
        L.append(f"  traffic {r['vehicles']:>5.0f} vehicles: bare {r['bare_step_ms']:.3f} ms/step, evaluator stepping "
                 f"{r['evaluator_stepping_ms']:.3f} ms/step ({r['ratio']:.2f}x" + (f" [{spr[0]:.2f}, {spr[1]:.2f}]" if spr else "")
                 + f"), {r['agents_read_per_step']:.0f} agents read")
    b = res.get("batch")
    if b and "speedup" in b:
        per = ", ".join(f"{w} workers {b[f'workers_{w}_s']:.1f} s (x{b[f'speedup_{w}']:.2f})"
                        for w in b.get("worker_counts", [1, 2])[1:])
        L.append(f"  batch of {b['runs']} runs: 1 worker {b['workers_1_s']:.1f} s, {per}; identical results: {b['identical']}")
    if res.get("whole_command") and not res.get("bytecode_compiled", True):
        L.append("  cosim sim: the bytecode caches could not be written; its start-up includes compiling the sources")
    for p, w in res.get("whole_command", {}).items():
        if "error" in w:
            L.append(f"  cosim sim, {p}: {w['error']}")
            continue
        L.append(f"  cosim sim, {p} (whole command: expert reference, scoring, recording): {w['short_s']:g} s in "
                 f"{w['wall_short_s']:.2f} s, {w['long_s']:g} s in {w['wall_long_s']:.2f} s ({w['whole_rtf_long']:.1f}x real time); "
                 f"each further simulated second {w['marginal_rtf']:.1f}x real time; fixed start-up {w['startup_s']:.2f} s")
    L.append(f"  targets (median of {max(r.get('repeats', 1) for r in res['planners'].values() if isinstance(r, dict)) if res['planners'] else 1}"
             " measurements; [min, max]):")
    for k, v in res["targets"].items():
        val = "        –" if v["value"] is None else f"{v['value']:9.3f}"
        spr = f"[{v['spread'][0]:.3f}, {v['spread'][1]:.3f}]" if v.get("spread") else ""
        verdict = "met" if v["met"] else ("MISSED" + (f" ({v['why']})" if v.get("why") else ""))
        L.append(f"    {v['what']:<58} {val} {spr:<18} {v['target']:<8} {verdict}")
    return "\n".join(L)


if __name__ == "__main__":
    sys.exit(main())
