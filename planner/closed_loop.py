"""Closed-loop checkpoint selection: a training candidate judged by how it drives, not by its validation L2.

Why: on this data a lower open-loop error did not rank checkpoints the way closed loop does (planner/README:
four fine-tunes of the shipped file lowered the validation L2 by 7-12 % and all lost EPDMS closed loop, the
network alone 0.569 -> 0.485-0.533). `planner.train --cl-suite suites/dev.toml` therefore scores each
evaluation point's candidate by driving it: the suite's scenarios (held-out seeds that neither the training
data nor the benchmark suites use), the network alone (`momadv2:select=learned,retime=off`: what the
training changes, without the rule-based post-processing that hides it), through `cosim batch`. The candidate
with the best mean EPDMS is kept.

`python -m planner.closed_loop CKPT [CKPT ...] [--suite suites/dev.toml]` scores planner files the same way.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
import tempfile

DEV_SUITE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "suites", "dev.toml")
NETWORK_ALONE = "select=learned,retime=off"


@dataclasses.dataclass(frozen=True)
class ClosedLoopScore:
    """A planner file's closed-loop result on a suite: means over its runs (a run with no score counts 0)."""

    epdms: float
    epdms_se: float  # standard error of that mean over the runs (the criterion's own noise)
    runs: int
    ended_early: int  # runs that did not reach their route's end or the time limit
    at_fault_runs: int  # runs with at least one at-fault collision
    subscores: dict  # mean NC, DAC, EP, LK, HC, EC over the scored runs

    def as_dict(self) -> dict:
        return {"cl_epdms": self.epdms, "cl_epdms_se": self.epdms_se, "cl_runs": self.runs, "cl_ended_early": self.ended_early,
                "cl_at_fault_runs": self.at_fault_runs, **{f"cl_{k}": v for k, v in self.subscores.items()}}


def summarize(records: list[dict]) -> ClosedLoopScore:
    """`cosim batch` result records (results.jsonl) -> ClosedLoopScore."""
    eps, subs = [], {k: [] for k in ("nc", "dac", "ep", "lk", "hc", "ec")}
    early = at_fault = 0
    for r in records:
        m = r.get("metrics") or {}
        e = m.get("epdms")
        eps.append(float(e) if r.get("status") == "ok" and e is not None else 0.0)
        if r.get("status") != "ok" or r.get("end_reason") not in ("route completed", "time limit reached"):
            early += 1
        if (m.get("at_fault_collisions") or 0) > 0:
            at_fault += 1
        for k, v in subs.items():
            if m.get(k) is not None:
                v.append(float(m[k]))
    mean = lambda v: sum(v) / len(v) if v else float("nan")  # noqa: E731
    m = mean(eps)
    se = (sum((e - m) ** 2 for e in eps) / (len(eps) - 1) / len(eps)) ** 0.5 if len(eps) > 1 else float("nan")
    return ClosedLoopScore(m, se, len(records), early, at_fault, {k: mean(v) for k, v in subs.items()})


def score_checkpoint(ckpt: str, suite_path: str = DEV_SUITE, out_dir: str | None = None, workers: int = 2,
                     opts: str = NETWORK_ALONE) -> ClosedLoopScore:
    """Drive planner file `ckpt` (as `momadv2:<opts>,ckpt=<ckpt>`) on every scenario of `suite_path`, no human
    reference runs; the runs' records go to out_dir (default: a temporary folder)."""
    from cosim.batch.local import LocalBackend
    from cosim.batch.results import latest, read_records
    from cosim.batch.runner import run_batch
    from cosim.batch.suite import PlannerEntry, Task, load_suite

    suite = load_suite(suite_path)
    spec = f"momadv2:{opts + ',' if opts else ''}ckpt={os.path.abspath(ckpt)}"
    entry = PlannerEntry(spec, os.path.basename(ckpt))
    suite = dataclasses.replace(suite, planners=[entry], tasks=[Task(s, entry) for s in suite.scenarios], human=False,
                                text=suite.text + "\n# " + spec)
    with tempfile.TemporaryDirectory() as tmp:
        out = out_dir or tmp
        backend = LocalBackend(workers, ("planner.agent",))
        try:
            run_batch(suite, out, backend, progress=False)
        finally:
            backend.shutdown()
        return summarize(list(latest(read_records(os.path.join(out, "results.jsonl"))).values()))


def main(argv=None) -> int:
    from cosim.errors import InputError

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("ckpt", nargs="+", help="planner files (*.pt)")
    ap.add_argument("--suite", default=DEV_SUITE, help="a cosim batch suite (default: suites/dev.toml)")
    ap.add_argument("--opts", default=NETWORK_ALONE, help=f"momadv2 options (default: {NETWORK_ALONE}, the network alone)")
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args(argv)
    try:
        from planner.agent import load_model

        for c in a.ckpt:
            load_model(c)  # a missing or corrupt file is one line here, not 20 failed runs
            s = score_checkpoint(c, a.suite, None, a.workers, a.opts)
            print(f"{c}: EPDMS {s.epdms:.3f} ± {s.epdms_se:.3f} (s.e.) over {s.runs} runs ({s.ended_early} ended early, {s.at_fault_runs} with an "
                  f"at-fault collision); " + " ".join(f"{k.upper()} {v:.3f}" for k, v in s.subscores.items()), flush=True)
    except InputError as e:
        print(f"planner.closed_loop: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
