"""One batch run, executed in a worker process (local pool or Ray): the same code for every backend.

`execute(payload, reference)` runs a planner (or the expert reference) on one scenario in a scratch
folder and returns a picklable outcome; it never raises. Inputs are either paths (local) or file
contents shipped with the payload (Ray: a cluster worker needs nothing but the installed package).
Results depend only on the payload: the rollout is seeded, and numeric libraries run single-threaded
so that the numbers do not depend on how many workers share the machine.
"""

from __future__ import annotations

import os
import pickle
import shutil
import tempfile
import time
import traceback

from cosim.threads import single_thread
from cosim.errors import InputError
from cosim.inputs import net_name
from cosim.random_trips import GENERATED

# imported here so that a forked worker finds them loaded (the local pool preloads this module)
from cosim.evaluation.report import evaluate  # noqa: E402
from cosim.map import load_map  # noqa: E402
from cosim.session import ScenarioSpec, run_scenario  # noqa: E402

VOLATILE_SUMMARY = ("wall_s", "real_time_factor")


def _close_leftover_simulation() -> None:
    """A reused worker (Ray) must not inherit a simulation that an earlier run left loaded."""
    from cosim.world import close_leftover_simulation

    close_leftover_simulation()


def _materialize(payload: dict, tmp: str) -> tuple[str, str | tuple[str, ...] | None, tuple[str, ...]]:
    """net, routes (one path, several, or None) and additional files, on this machine."""
    files = payload.get("files")
    if not files:
        return payload["net"], payload["routes"], tuple(payload.get("additional") or ())
    os.makedirs(os.path.join(tmp, "inputs"), exist_ok=True)
    paths = {}
    for i, (key, (name, data)) in enumerate(files.items()):
        p = os.path.join(tmp, "inputs", name if key == "net" else f"{i}_{name}")  # same names from different folders
        with open(p, "wb") as f:
            f.write(data)
        paths[key] = p
    routes = tuple(v for k, v in paths.items() if k.startswith("routes"))
    additional = tuple(v for k, v in paths.items() if k.startswith("additional"))
    return paths["net"], (routes[0] if len(routes) == 1 and isinstance(payload["routes"], str) else routes or None), additional


def _normalize(scores: dict, net_name: str, timing: dict) -> dict:
    """Scores that do not depend on where or how fast the run went: no scratch paths, no wall times."""
    scores["network"] = net_name
    summ = scores.get("summary")
    if summ:
        summ["network"] = net_name
        for k in VOLATILE_SUMMARY:
            if k in summ:
                timing[f"rollout_{k}"] = summ.pop(k)
    return scores


def _read_traffic(folder: str) -> dict:
    """The generated traffic's files (cosim.random_trips.GENERATED) of a run folder, as texts."""
    out = {}
    for name in GENERATED:
        with open(os.path.join(folder, name)) as f:
            out[name] = f.read()
    return out


def _traffic_folder(texts: dict | None, tmp: str):
    """prepare_scenario's generated_in for the traffic shipped with the payload (from the scenario's reference
    run: the same net, seed and seconds, so randomTrips' own files), or None (generate it here)."""
    if not texts or set(texts) != set(GENERATED):
        return None
    folder = os.path.join(tmp, "run")  # the run's own folder: prepare_scenario finds them there, nothing to copy
    os.makedirs(folder, exist_ok=True)
    for name in GENERATED:
        with open(os.path.join(folder, name), "w") as f:
            f.write(texts[name])
    return lambda: folder


def execute(payload: dict, reference: bytes | None = None) -> dict:
    """payload: kind ('reference' | 'run'), planner, net, routes, seed, seconds, warmup_s, score (reference
    jobs: also score the expert as a planner), optional files (shipped inputs), optional scratch (a folder
    for the run's scratch files, which the batch removes even when it had to kill the run), optional traffic (the
    generated traffic's files as texts, from the scenario's reference run). reference: the pickled expert
    RolloutLog of this scenario (the human), or None.
    Returns {ok, reason, scores, reference, traffic (reference runs of generated traffic), timing, traceback}."""
    t0 = time.perf_counter()
    single_thread()
    _close_leftover_simulation()
    out = {"ok": False, "reason": None, "scores": None, "reference": None, "traceback": None,
           "timing": {"pid": os.getpid(), "host": os.uname().nodename}}
    timing = out["timing"]
    scratch = payload.get("scratch")  # the batch's own folder (local), else the system's temp folder (Ray)
    if scratch:
        os.makedirs(scratch, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="cosim-batch-", dir=scratch or None)
    try:
        net, routes, additional = _materialize(payload, tmp)
        spec = ScenarioSpec(net, routes, float(payload["seconds"]), int(payload["seed"]), float(payload["warmup_s"]),
                            payload.get("scenario"), additional, float(payload.get("begin_s") or 0.0))
        m = load_map(net)
        is_ref = payload["kind"] == "reference"
        planner = "expert" if is_ref else payload["planner"]
        expert = pickle.loads(reference) if reference is not None and not is_ref else None
        t1 = time.perf_counter()
        generated_in = _traffic_folder(payload.get("traffic"), tmp)
        _, scenario, log = run_scenario(spec, planner, os.path.join(tmp, "run"), m, generated_in=generated_in)
        t2 = time.perf_counter()
        timing["rollout_s"] = round(t2 - t1, 3)
        if scenario.generated:  # randomTrips ran here, or its files came from the scenario's reference run
            timing["traffic"] = "copied" if generated_in is not None else "generated"
        out["end_reason"] = log.end_reason
        out["simulated_s"] = round(float(log.times_s[-1] - log.times_s[0]), 2) if log.times_s else 0.0
        if log.error and is_ref:
            out["reason"] = log.error
            return out
        out["planner_error"] = log.error  # a planner that fails is scored: its missing frames count as failed
        out["traceback"] = log.error_traceback  # a planner that raised: its traceback goes to the run's error.txt
        if is_ref:
            out["reference"] = pickle.dumps(log, protocol=pickle.HIGHEST_PROTOCOL)
            if scenario.generated:  # the runs of this scenario copy it instead of running randomTrips again
                out["traffic"] = _read_traffic(os.path.join(tmp, "run"))
        if not is_ref or payload.get("score"):
            scores = evaluate(log, m, expert)
            timing["scoring_s"] = round(time.perf_counter() - t2, 3)
            out["scores"] = _normalize(scores, net_name(payload["net"]), timing)
        out["ok"] = True
    except InputError as e:
        out["reason"] = str(e)
    except Exception as e:  # a crash of this run is recorded; the batch goes on
        out["reason"] = f"{type(e).__name__}: {e}"
        out["traceback"] = traceback.format_exc()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
        timing["worker_s"] = round(time.perf_counter() - t0, 3)
    return out
