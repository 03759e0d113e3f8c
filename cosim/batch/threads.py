"""One thread per numeric library in every batch run: the environment each backend gives its workers.

Results depend only on a run's payload, never on how many workers share the machine; and N workers on N cores
each with their own BLAS thread pool would oversubscribe them. Kept apart from cosim.batch.worker, which
imports the whole simulator (the local pool's forkserver preloads it), so that the batch's own process, which
only schedules and reports, does not (0.3-0.4 s of its start-up).
"""

from __future__ import annotations

import os
import sys

SINGLE_THREAD_ENV = {k: "1" for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                                       "NUMEXPR_NUM_THREADS", "VECLIB_MAXIMUM_THREADS")}


def single_thread() -> None:
    """This process's numeric libraries on one thread (the variables for those not yet loaded; torch's own)."""
    for k, v in SINGLE_THREAD_ENV.items():
        os.environ.setdefault(k, v)
    torch = sys.modules.get("torch")
    if torch is not None:
        torch.set_num_threads(1)
