"""`cosim batch`: run a suite headless, record every run at once, print the NAVSIM-style tables."""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys

from cosim.errors import InputError


def default_workers() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def add_parser(sub) -> None:
    p = sub.add_parser("batch", help="score planners on a suite of scenarios (headless, parallel, resumable)", description=(
        "Run every scenario x planner of a suite file (TOML, see suites/default.toml) headless, one process per\n"
        "run, N at a time (or on Ray). Each finished run is appended to OUT/results.jsonl at once; --resume\n"
        "skips finished runs. A run that crashes, hangs past its time limit or hits bad input is recorded as\n"
        "failed with its reason. At the end OUT/summary.md, OUT/summary.csv and OUT/plots/*.png hold the\n"
        "NAVSIM-style tables (EPDMS, PDMS), closed- and open-loop numbers and failures per planner."),
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--suite", required=True, help="suite file (*.toml)")
    p.add_argument("--workers", type=int, default=None,
                   help=f"runs at once (default: the number of cores, {default_workers()} here; Ray: the cluster's CPUs)")
    p.add_argument("--out", default=None, help="output folder (default: runs/batch-<suite name>)")
    p.add_argument("--backend", choices=("local", "ray"), default="local", help="process pool here, or Ray (default: %(default)s)")
    p.add_argument("--address", default=None,
                   help="Ray cluster to join ('auto' = the running one); default: start a local Ray on loopback")
    p.add_argument("--resume", action="store_true", help="continue OUT: skip the runs results.jsonl already holds")
    p.add_argument("--retry-failed", action="store_true", help="with --resume: run the failed runs again")
    p.add_argument("--timeout", type=float, default=None, help="wall-clock limit per run in s (default: the suite's timeout_s)")
    p.add_argument("--no-human", action="store_true", help="no expert reference runs (overrides the suite's human = true)")
    p.add_argument("--report-only", action="store_true", help="only (re)write the summary from OUT/results.jsonl")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    p.add_argument("--strict", action="store_true", help="exit code 1 when any run failed")


def preload_modules(specs: list[str]) -> tuple[str, ...]:
    """What the forkserver imports once for these planners: MomADv2's planner and, where a spec runs on torch
    (engine=torch, or a temporal model the numpy engine lacks), torch with the traced network: seconds a run
    otherwise."""
    mom = [s.partition(":")[2] for s in specs if s.partition(":")[0] == "momadv2"]
    if not mom:
        return ()
    from planner.numpy_net import uses_torch

    return ("planner.agent",) + (("planner.traced",) if any(uses_torch(o) for o in mom) else ())


def cmd_batch(a: argparse.Namespace) -> int:
    from cosim.batch.report import prefetch_plotting, write_report
    from cosim.batch.runner import run_batch
    from cosim.batch.suite import load_suite

    suite = load_suite(a.suite)
    if a.timeout is not None:
        if a.timeout <= 0:
            raise InputError("--timeout must be positive")
        suite = dataclasses.replace(suite, timeout_s=a.timeout)
    if a.no_human:
        suite = dataclasses.replace(suite, human=False)
    if a.workers is not None and a.workers < 1:
        raise InputError("--workers must be at least 1")
    if a.retry_failed and not a.resume:
        raise InputError("--retry-failed needs --resume")
    if a.address and a.backend != "ray":
        raise InputError("--address is for --backend ray")
    out = a.out or os.path.join("runs", f"batch-{suite.name}")
    if a.report_only:
        if not os.path.isfile(os.path.join(out, "results.jsonl")):
            raise InputError(f"no results.jsonl in {out}")
        rep = write_report(suite, out)
        print(_tables(rep))
        print(f"  summary: {os.path.join(out, 'summary.md')}")
        return 0

    if a.backend == "ray":
        from cosim.batch.ray_backend import RayBackend

        backend = RayBackend(a.workers, a.address)
    else:
        from cosim.batch.local import LocalBackend

        preload = preload_modules([p.spec for p in suite.planners])
        backend = LocalBackend(a.workers or default_workers(), preload)
    prefetch_plotting()  # the report's plotting library, imported while the runs go
    print(f"cosim batch: suite {suite.name}: {len(suite.tasks)} runs ({len(suite.scenarios)} scenarios x "
          f"{len(suite.planners)} planners), {backend.describe()}, out {out}", flush=True)
    try:
        counts = run_batch(suite, out, backend, resume=a.resume, retry_failed=a.retry_failed, progress=not a.quiet)
    except KeyboardInterrupt:
        print(f"cosim batch: interrupted; every finished run is in {os.path.join(out, 'results.jsonl')} "
              f"(continue with --resume)", file=sys.stderr)
        return 130
    finally:
        backend.shutdown()
    rep = write_report(suite, out)
    print(f"cosim batch: {counts['ok']} finished, {counts['failed']} failed, {counts['skipped']} already done, "
          f"{counts['wall_s']:.1f} s")
    print(_tables(rep))
    print(f"  summary: {os.path.join(out, 'summary.md')}  (and summary.csv, plots/)")
    return 1 if a.strict and rep.failed else 0


def _tables(rep) -> str:
    """The EPDMS/PDMS tables and the side-by-side comparison from summary.md."""
    md = rep.markdown().split("\n## ")
    keep = [s for s in md[1:] if s.startswith(("EPDMS (closed", "PDMS (closed", "Planners side by side", "Ablation"))]
    fail = f"\nfailed runs: {len(rep.failed)} (see summary.md)" if rep.failed else ""
    return "\n".join("## " + s.rstrip() + "\n" for s in keep) + fail
