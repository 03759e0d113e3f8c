"""One thread per numeric library: the environment of every process that runs rollouts or times them.

The evaluator's matrices are small, so a second BLAS thread gains nothing and spins on the core that the expert
reference, the recorder's child or another batch worker needs (`cosim sim` junction 60 s with MomADv2: CPU time
12.5 -> 9.7 s, wall -9 %); and results depend only on a run's payload, never on how many workers share the machine.
`cosim` (cosim.cli), `make bench` (cosim.bench) and every batch worker (cosim.batch's backends) set it before NumPy
loads OpenBLAS; a user's own setting wins. Kept free of other imports: the batch's own process, which only
schedules and reports, imports this and not the simulator (0.3-0.4 s of its start-up).
"""

from __future__ import annotations

import glob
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


def blas_threads() -> int | None:
    """The threads NumPy's OpenBLAS runs in this process (asked of the library NumPy's wheel bundles; None where
    that cannot be read): what a timing ran with, whatever the environment said."""
    import ctypes

    import numpy as np

    for lib in sorted(glob.glob(os.path.join(os.path.dirname(np.__path__[0]), "numpy.libs", "lib*openblas*.so*"))):
        try:
            so = ctypes.CDLL(lib)
        except OSError:
            continue
        for name in ("scipy_openblas_get_num_threads64_", "scipy_openblas_get_num_threads", "openblas_get_num_threads64_",
                     "openblas_get_num_threads"):
            fn = getattr(so, name, None)
            if fn is not None:
                fn.restype = ctypes.c_int
                return int(fn())
    return None
