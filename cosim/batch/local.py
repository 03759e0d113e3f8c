"""Local backend: a fresh process per run, at most N at once (libsumo allows one simulation per process).

Processes are forked from a forkserver that has imported cosim once, so a run does not pay the import
time again. A run past its time limit is killed; a process that dies without an answer (segfault,
out of memory, os._exit) is reported with its exit status. If the batch itself dies, the forkserver
exits and its children get SIGKILL (PR_SET_PDEATHSIG), so no orphan keeps running.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
import time
from multiprocessing.connection import wait

from cosim.threads import SINGLE_THREAD_ENV

PRELOAD_ENV = "COSIM_BATCH_PRELOAD"  # extra modules for the forkserver to import (see cosim.batch._preload)


def _die_with_parent() -> None:
    try:
        import ctypes

        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except Exception:
        pass


def _child(payload: dict, reference: bytes | None, conn) -> None:
    _die_with_parent()
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C goes to the batch, which ends its children
    from cosim.batch.worker import execute

    res = execute(payload, reference)
    conn.send(res)
    conn.close()


class LocalBackend:
    name = "local"

    def __init__(self, workers: int, preload: tuple[str, ...] = ()):
        for k, v in SINGLE_THREAD_ENV.items():  # inherited by the forkserver and every run
            os.environ.setdefault(k, v)
        if preload:
            os.environ[PRELOAD_ENV] = ",".join(preload)
        self.workers = max(1, int(workers))
        self.ctx = mp.get_context("forkserver")
        self.ctx.set_forkserver_preload(["cosim.batch._preload"])
        self.running: dict = {}  # key -> (process, conn, deadline, timeout_s)

    @property
    def capacity(self) -> int:
        return self.workers - len(self.running)

    def describe(self) -> str:
        return f"local, {self.workers} worker process{'es' if self.workers > 1 else ''}"

    def submit(self, key, payload: dict, reference: bytes | None, timeout_s: float, reference_key=None) -> None:
        r, w = self.ctx.Pipe(duplex=False)
        p = self.ctx.Process(target=_child, args=(payload, reference, w), daemon=True)
        p.start()
        w.close()
        self.running[key] = (p, r, time.monotonic() + timeout_s, timeout_s)

    def release_reference(self, reference_key) -> None:
        pass

    def poll(self, timeout_s: float) -> list[tuple[object, dict]]:
        """Finished runs: (key, outcome); outcome as worker.execute returns it."""
        if not self.running:
            return []
        now = time.monotonic()
        next_deadline = min(d for _, _, d, _ in self.running.values())
        objs = [o for p, r, _, _ in self.running.values() for o in (r, p.sentinel)]
        ready = set(wait(objs, timeout=max(0.0, min(timeout_s, next_deadline - now))))
        done = []
        for key, (p, r, deadline, limit) in list(self.running.items()):
            res = None
            if r in ready or p.sentinel in ready:
                try:
                    if r.poll():
                        res = r.recv()
                except (EOFError, OSError):
                    res = None
                if res is None:
                    p.join(5)
                    code = p.exitcode
                    why = f"killed by signal {signal.Signals(-code).name}" if code is not None and code < 0 else f"exit code {code}"
                    res = {"ok": False, "reason": f"worker process died without a result ({why})", "timing": {}}
            elif time.monotonic() > deadline:
                p.kill()
                res = {"ok": False, "reason": f"timed out after {limit:g} s (worker killed)", "timing": {}}
            if res is not None:
                p.join(5)
                if p.is_alive():
                    p.kill()
                    p.join(1)
                r.close()
                del self.running[key]
                done.append((key, res))
        return done

    def shutdown(self) -> None:
        for p, r, _, _ in self.running.values():
            if p.is_alive():
                p.kill()
        for p, r, _, _ in self.running.values():
            p.join(2)
            r.close()
        self.running.clear()
