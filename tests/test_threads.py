"""One BLAS thread in every process that runs or times rollouts, unless the user sets their own; and the readout
of the threads NumPy's OpenBLAS really runs, which the bench reports beside its timings."""

import os
import subprocess
import sys

import pytest

from cosim.threads import SINGLE_THREAD_ENV, blas_threads

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
pytestmark = [pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="OpenBLAS runs one thread on one core anyway"),
              pytest.mark.skipif(blas_threads() is None, reason="NumPy's BLAS here is not an OpenBLAS that can be asked")]


def _threads(code: str, **env) -> int | None:
    base = {k: v for k, v in os.environ.items() if k not in SINGLE_THREAD_ENV}
    r = subprocess.run([sys.executable, "-c", code + "\nfrom cosim.threads import blas_threads; print(blas_threads())"],
                       cwd=ROOT, capture_output=True, text=True, timeout=120, env=base | env)
    assert r.returncode == 0, r.stderr[-2000:]
    out = r.stdout.split()[-1]
    return None if out == "None" else int(out)


def test_the_readout_is_what_openblas_runs():
    assert _threads("import numpy", OPENBLAS_NUM_THREADS="1") == 1
    assert _threads("import numpy", OPENBLAS_NUM_THREADS="2") == 2


def test_the_cli_and_the_bench_run_one_blas_thread_unless_the_user_sets_theirs():
    assert _threads("import cosim.cli, numpy") == 1
    assert _threads("import cosim.cli, numpy", OPENBLAS_NUM_THREADS="2") == 2  # the user's setting wins
    # the bench sets it when run as `python -m cosim.bench` (tests/test_bench_run.py); imported, it leaves the
    # importing process as it was
    assert _threads("import cosim.bench, numpy") == _threads("import numpy")
