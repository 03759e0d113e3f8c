"""The batch driver: turns a suite into jobs, runs them on a backend, records each finished run at once.

Jobs: with `human = true`, each scenario first gets one expert run (the human reference of the
penalty filter, EP and open-loop L2), cached in cache/reference/<scenario>.pkl and shared by every
planner of that scenario; it doubles as the `expert` planner's own run. The reference is a pure
function of the scenario (seeded), so sharing it changes no number, whatever the worker count.
Without `human`, every run is independent. The driver alone writes the output folder:
results.jsonl (one line per run), runs/<scenario>/<planner>/scores.json (per-frame detail), the cache.
"""

from __future__ import annotations

import json
import os
import pickle
import shutil
import signal
import sys
import time
from collections import deque
from dataclasses import dataclass, field

from cosim.batch.results import RESULTS, ResultsWriter, latest, read_records, rewrite
from cosim.batch.suite import ScenarioKey, Suite, Task
from cosim.errors import InputError
from cosim.runio import write_json

EXPERT = "expert"
_DROP = ("per_frame",)


@dataclass
class Job:
    key: str
    kind: str  # 'reference' | 'run'
    scenario: ScenarioKey
    task: Task | None  # the run this job records (None: a reference only)
    dependents: list[Task] = field(default_factory=list)  # runs waiting for this reference
    needs_reference: bool = False

    def payload(self) -> dict:
        s = self.scenario
        return {"kind": self.kind, "planner": self.task.planner.make_spec if self.task else EXPERT, "net": s.net,
                "routes": s.routes, "seed": s.seed, "seconds": s.seconds, "warmup_s": s.warmup_s,
                "scenario": s.scenario, "score": self.task is not None, "additional": list(s.additional),
                "begin_s": s.begin_s}

    @property
    def label(self) -> str:
        return self.task.id if self.task else f"{self.scenario.id}/(expert reference)"


def compact(scores: dict | None) -> dict | None:
    """The scores of a run without the per-frame arrays (those stay in runs/…/scores.json)."""
    if scores is None:
        return None
    out = {}
    for k, v in scores.items():
        if k == "closed_loop":
            continue
        if isinstance(v, dict):
            v = {kk: vv for kk, vv in v.items() if kk not in _DROP}
        out[k] = v
    return out


def make_record(task: Task, res: dict, human: bool) -> dict:
    s = task.scenario
    return {"id": task.id, "scenario": s.id, "net": s.net_name, "routes": s.routes_name, "seed": s.seed,
            "seconds": s.seconds, "warmup_s": s.warmup_s, "hard": s.scenario, "hard_type": s.scenario_type,
            "planner": task.planner.spec, "label": task.planner.label,
            "group": task.planner.group, "status": "ok" if res.get("ok") else "failed", "reason": res.get("reason"),
            "end_reason": res.get("end_reason"), "planner_error": res.get("planner_error"), "simulated_s": res.get("simulated_s"),
            "human_reference": human and task.planner.spec != EXPERT, "metrics": compact(res.get("scores")),
            "timing": res.get("timing") or {}}


def _run_dir(out: str, task: Task) -> str:
    return os.path.join(out, "runs", task.scenario.id, task.planner.slug)


def _ref_path(out: str, s: ScenarioKey) -> str:
    return os.path.join(out, "cache", "reference", f"{s.id}.pkl")


def _traffic_path(ref_path: str) -> str:
    return ref_path[:-len(".pkl")] + ".traffic.json"


def _load_traffic(ref_path: str) -> dict | None:
    """The generated traffic cached beside a reference (None: none, or a cache from before it was kept)."""
    try:
        with open(_traffic_path(ref_path)) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _load_reference(path: str, validate: bool = False) -> bytes | None:
    try:
        with open(path, "rb") as f:
            data = f.read()
        if validate:
            pickle.loads(data)
        return data
    except Exception:
        return None


def plan_jobs(suite: Suite, out: str, done: set[str]) -> tuple[list[Job], set[str]]:
    """Jobs for the runs not yet done, and the scenarios whose cached expert reference is reused."""
    jobs: list[Job] = []
    cached: set[str] = set()
    by_scenario: dict[ScenarioKey, list[Task]] = {}
    for t in suite.tasks:
        if t.id not in done:
            by_scenario.setdefault(t.scenario, []).append(t)
    for s in suite.scenarios:
        todo = by_scenario.get(s)
        if not todo:
            continue
        expert = next((t for t in todo if t.planner.spec == EXPERT), None)
        others = [t for t in todo if t.planner.spec != EXPERT]
        if not (suite.human and others):
            jobs.extend(Job(t.id, "run", s, t) for t in todo)
            continue
        have = _load_reference(_ref_path(out, s), validate=True) is not None
        if have:
            cached.add(s.id)
        if not have or expert is not None:
            jobs.append(Job(f"ref:{s.id}", "reference", s, expert, dependents=[] if have else others))
        jobs.extend(Job(t.id, "run", s, t, needs_reference=True) for t in others if have)
    return jobs, cached


class Progress:
    """A tqdm bar with ETA on a terminal; plain lines otherwise."""

    def __init__(self, total: int, stream=None, tty: bool | None = None):
        self.stream = stream or sys.stderr
        self.total, self.done, self.failed = total, 0, 0
        self.t0 = time.monotonic()
        tty = self.stream.isatty() if tty is None else tty
        self.bar = None
        if tty and total:
            from tqdm import tqdm

            try:
                sized = os.get_terminal_size(self.stream.fileno()).columns > 0
            except (OSError, ValueError, AttributeError):
                sized = False
            # a terminal that reports no size (some CI ptys) gets a fixed-width bar
            self.bar = tqdm(total=total, unit="run", file=self.stream, dynamic_ncols=sized, ncols=None if sized else 100,
                            smoothing=0.1)

    def update(self, label: str, ok: bool, reason: str | None, secs: float | None) -> None:
        self.done += 1
        self.failed += 0 if ok else 1
        if self.bar is not None:
            if not ok:
                self.bar.write(f"failed: {label}: {reason}", file=self.stream)
            self.bar.set_postfix(failed=self.failed, refresh=False)
            self.bar.update(1)
            return
        el = time.monotonic() - self.t0
        eta = el / self.done * (self.total - self.done)
        w = len(str(self.total))
        msg = f"[{self.done:>{w}}/{self.total}] {'ok    ' if ok else 'FAILED'} {label}"
        if secs is not None:
            msg += f" ({secs:.1f} s)"
        msg += f"  elapsed {_hms(el)}, eta {_hms(eta)}"
        if not ok:
            msg += f"\n    reason: {reason}"
        print(msg, file=self.stream, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _hms(s: float) -> str:
    s = int(round(s))
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60}:{s % 60:02d}"


def run_batch(suite: Suite, out: str, backend, resume: bool = False, retry_failed: bool = False,
              progress: bool = True, tty: bool | None = None, stream=None) -> dict:
    """Run what the suite still lacks in `out`; returns counts. Ctrl-C / SIGTERM stop it cleanly (KeyboardInterrupt)."""
    os.makedirs(out, exist_ok=True)
    lock = _lock(out)
    try:
        return _run_batch(suite, out, backend, resume, retry_failed, progress, tty, stream)
    finally:
        lock.close()


def _lock(out: str):
    """One batch per output folder at a time."""
    import fcntl

    f = open(os.path.join(out, ".lock"), "w")
    try:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        f.close()
        raise InputError(f"another cosim batch is writing to {out}") from None
    return f


def _run_batch(suite: Suite, out: str, backend, resume: bool, retry_failed: bool, progress: bool, tty, stream) -> dict:
    results = os.path.join(out, RESULTS)
    done = _done_runs(suite, out, results, resume, retry_failed)
    jobs, cached = plan_jobs(suite, out, done)
    n_runs = sum(1 for t in suite.tasks if t.id not in done)
    _write_session(out, suite, backend, resume, n_runs, len(jobs), stream)
    drv = _Driver(suite, out, backend, jobs, cached, ResultsWriter(results),
                  Progress(len(jobs) + sum(len(j.dependents) for j in jobs), stream, tty) if progress else None,
                  {"ok": 0, "failed": 0, "skipped": len(done & {t.id for t in suite.tasks}), "runs": n_runs})
    old = signal.getsignal(signal.SIGTERM)

    def on_term(signum, frame):
        raise KeyboardInterrupt

    in_main = _in_main_thread()
    if in_main:
        signal.signal(signal.SIGTERM, on_term)
    try:
        while drv.ready or drv.running:
            drv.submit_ready()
            for key, res in backend.poll(0.5):
                drv.collect(key, res)
    except BaseException:
        backend.shutdown()  # no run outlives the batch (Ctrl-C, SIGTERM, or a bug here)
        raise
    finally:
        if in_main:
            signal.signal(signal.SIGTERM, old)
        drv.close()
    drv.counts["wall_s"] = round(time.monotonic() - drv.t_start, 2)
    _finish_session(out, drv.counts)
    return drv.counts


def _done_runs(suite: Suite, out: str, results: str, resume: bool, retry_failed: bool) -> set[str]:
    """The run ids already in results.jsonl (after dropping failed ones with retry_failed)."""
    records = read_records(results)
    if records and not resume:
        raise InputError(f"{out} already holds results ({len(records)} runs); pass --resume to continue it "
                         "or choose another --out")
    if resume:
        _check_resume(out, suite)
    if retry_failed:
        kept = [r for r in records if r["status"] == "ok"]
        if len(kept) != len(records):
            rewrite(results, kept)
        records = kept
    return set(latest(records))


class _Driver:
    """Submits ready jobs as the backend has room, records results as they come, and releases each
    expert reference to the runs that wait for it."""

    def __init__(self, suite: Suite, out: str, backend, jobs: list, cached: set, writer, prog, counts: dict):
        self.suite, self.out, self.backend, self.writer, self.prog, self.counts = suite, out, backend, writer, prog, counts
        self.scratch = os.path.join(out, ".scratch")  # runs' scratch files; a killed run's are removed here
        shutil.rmtree(self.scratch, ignore_errors=True)
        self.t_start = time.monotonic()
        # expert references live in the cache folder, read when a run that needs one is submitted
        self.ready = deque(j for j in jobs if not j.needs_reference or j.scenario.id in cached)
        self.pending_refs: dict[str, int] = {}  # scenario id -> runs still to be submitted with its reference
        for j in self.ready:
            if j.needs_reference:
                self.pending_refs[j.scenario.id] = self.pending_refs.get(j.scenario.id, 0) + 1
        self.running: dict[str, tuple[Job, float]] = {}

    def record(self, task: Task, res: dict, used_ref: bool, secs: float | None) -> None:
        rec = make_record(task, res, used_ref)
        if secs is not None:
            rec["timing"]["job_s"] = round(secs, 3)  # as the driver saw it: process start to result
        d = _run_dir(self.out, task)
        if res.get("scores") is not None or res.get("traceback"):
            os.makedirs(d, exist_ok=True)
        if res.get("scores") is not None:
            write_json(os.path.join(d, "scores.json"), res["scores"])
        if res.get("traceback"):
            with open(os.path.join(d, "error.txt"), "w") as f:
                f.write(res["traceback"])
        self.writer.append(rec)
        self.counts["ok" if rec["status"] == "ok" else "failed"] += 1
        if self.prog:
            self.prog.update(task.id, rec["status"] == "ok", rec["reason"], secs)

    def submit_ready(self) -> None:
        while self.ready and self.backend.capacity > 0:
            # runs whose reference is there first (results stream early, few references in flight), then
            # the next scenario's reference; the order changes no number
            j = next((x for x in self.ready if x.kind == "run"), None) or self.ready[0]
            self.ready.remove(j)
            ref, extra = None, {}
            if j.needs_reference:
                ref = _load_reference(_ref_path(self.out, j.scenario))
                if ref is None:
                    self.record(j.task, {"ok": False, "reason": "the cached expert reference of this scenario is "
                                         "missing or unreadable (rerun with --resume)"}, True, None)
                    continue
                traffic = _load_traffic(_ref_path(self.out, j.scenario))
                if traffic:  # its generated traffic, from the reference run: no randomTrips in this run
                    extra["traffic"] = traffic
            self.backend.submit(j.key, dict(j.payload(), scratch=self.scratch, **extra), ref, self.suite.timeout_s,
                                reference_key=j.scenario.id if ref else None)
            self.running[j.key] = (j, time.monotonic())
            if j.needs_reference:
                self.pending_refs[j.scenario.id] -= 1
                if self.pending_refs[j.scenario.id] == 0:
                    self.backend.release_reference(j.scenario.id)

    def collect(self, key: str, res: dict) -> None:
        j, t0 = self.running.pop(key)
        secs = time.monotonic() - t0
        if j.kind != "reference":
            self.record(j.task, res, j.needs_reference, secs)
            return
        if res.get("ok") and res.get("reference") is not None:
            p = _ref_path(self.out, j.scenario)
            os.makedirs(os.path.dirname(p), exist_ok=True)
            if res.get("traffic"):  # before the reference: a reference on disk always has its traffic beside it
                write_json(_traffic_path(p) + ".tmp", res["traffic"])
                os.replace(_traffic_path(p) + ".tmp", _traffic_path(p))
            with open(p + ".tmp", "wb") as f:
                f.write(res["reference"])
            os.replace(p + ".tmp", p)
            if j.dependents:
                self.pending_refs[j.scenario.id] = len(j.dependents)
                self.ready.extend(Job(t.id, "run", j.scenario, t, needs_reference=True) for t in j.dependents)
            if j.task is not None:
                self.record(j.task, res, False, secs)
            elif self.prog:
                self.prog.update(j.label, True, None, secs)
            return
        why = res.get("reason") or "no reference produced"
        if j.task is not None:
            self.record(j.task, res, False, secs)
        elif self.prog:
            self.prog.update(j.label, False, why, secs)
        for t in j.dependents:
            self.record(t, {"ok": False, "reason": f"the expert reference run of this scenario failed: {why}"}, True, None)

    def close(self) -> None:
        self.writer.close()
        if self.prog:
            self.prog.close()
        shutil.rmtree(self.scratch, ignore_errors=True)


def _in_main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


def _check_resume(out: str, suite: Suite) -> None:
    import json

    try:
        with open(os.path.join(out, "batch.json")) as f:
            meta = json.load(f)
    except (OSError, ValueError):
        return
    if meta.get("human", suite.human) != suite.human:
        raise InputError(f"{out} was run with human = {str(meta['human']).lower()}; resume it the same way "
                         "(or choose another --out)")


def code_digest() -> str:
    """A digest of the evaluator's and the planners' source and MomADv2's shipped checkpoint: resumed results
    should come from the same code and weights."""
    import hashlib

    import cosim

    h = hashlib.sha256()
    root = os.path.dirname(os.path.dirname(os.path.abspath(cosim.__file__)))
    for pkg in ("cosim", "planner"):
        for dirpath, dirnames, files in sorted(os.walk(os.path.join(root, pkg))):
            dirnames.sort()
            for fn in sorted(f for f in files if f.endswith(".py") or (f.startswith("momadv2") and f.endswith(".pt"))):
                p = os.path.join(dirpath, fn)
                h.update(os.path.relpath(p, root).encode())
                with open(p, "rb") as f:
                    h.update(f.read())
    return h.hexdigest()[:16]


def _write_session(out: str, suite: Suite, backend, resume: bool, n_runs: int, n_jobs: int, stream=None) -> None:
    import json

    import cosim

    path = os.path.join(out, "batch.json")
    meta = {}
    if resume and os.path.isfile(path):
        try:
            with open(path) as f:
                meta = json.load(f)
        except (OSError, json.JSONDecodeError):
            meta = {}
    digest = code_digest()
    if meta.get("code_digest") not in (None, digest):
        print(f"cosim batch: warning: the cosim/planner code changed since {out} was started; its finished runs and "
              "cached expert references come from the old code (start a new --out for clean numbers)",
              file=stream or sys.stderr)
    meta.update({"suite": suite.path, "suite_name": suite.name, "suite_digest": suite.digest,
                 "n_runs_in_suite": len(suite.tasks), "human": suite.human, "timeout_s": suite.timeout_s,
                 "cosim_version": getattr(cosim, "__version__", None), "code_digest": digest})
    meta.setdefault("sessions", []).append({
        "started": time.strftime("%Y-%m-%dT%H:%M:%S"), "backend": backend.describe(), "workers": backend.workers,
        "resume": resume, "runs_to_do": n_runs, "jobs": n_jobs, "argv": sys.argv})
    write_json(path, meta)
    with open(os.path.join(out, "suite.toml"), "w") as f:
        f.write(suite.text)


def _finish_session(out: str, counts: dict) -> None:
    import json

    path = os.path.join(out, "batch.json")
    with open(path) as f:
        meta = json.load(f)
    meta["sessions"][-1].update({"finished": time.strftime("%Y-%m-%dT%H:%M:%S"), **counts})
    write_json(path, meta)
