"""The expert reference of a scenario, driven in a forked process while the planner drives in this one.

`cosim sim` scores a rollout against SUMO's own driver on the same scenario (the human filter, the
human's open-loop L2). That rollout does not depend on the planner's, so on a machine with a second
core it runs beside it instead of after it: the whole command is shorter by the expert's rollout. The
child is forked before this process starts SUMO (libsumo allows one simulation per process) and gets
its own scratch folder for the generated traffic (the same files, from the same seed), so the two
never write the same path; its log comes back pickled, as a batch worker's does. Same seed, same
expert: the log equals a sequential run's (tests/test_expert_reference.py).
"""

from __future__ import annotations

import multiprocessing as mp
import os
import pickle
import shutil
import signal
import tempfile

from cosim.errors import InputError


def spare_core() -> bool:
    """Whether this process may use a second core (its affinity mask, not the machine's core count)."""
    try:
        return len(os.sched_getaffinity(0)) >= 2
    except (AttributeError, OSError):
        return (os.cpu_count() or 1) >= 2


def _child(spec, m, tmp: str, conn) -> None:
    try:  # the child dies with cosim sim (Ctrl-C, a kill), never outlives it
        import ctypes

        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except Exception:  # noqa: BLE001 - not Linux: the parent still terminates it
        pass
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        from cosim.session import run_scenario

        _, _, log = run_scenario(spec, "expert", tmp, m)
        msg = ("ok", log)
    except InputError as e:
        msg = ("input", str(e))
    except Exception as e:  # noqa: BLE001 - reported in the parent as one line
        msg = ("error", f"{type(e).__name__}: {e}")
    conn.send_bytes(pickle.dumps(msg, protocol=pickle.HIGHEST_PROTOCOL))
    conn.close()


class ExpertReference:
    """`start()` before any simulation runs in this process; `result()` when the expert log is needed."""

    def __init__(self, spec, m):
        ctx = mp.get_context("fork")
        self._tmp = tempfile.mkdtemp(prefix="cosim-expert-")  # the child's generated traffic; removed here
        self._recv, send = ctx.Pipe(duplex=False)
        self._proc = ctx.Process(target=_child, args=(spec, m, self._tmp, send), name="cosim-expert", daemon=True)
        self._proc.start()
        send.close()
        self._done = False

    def result(self):
        """The expert's RolloutLog; InputError with the child's one-line reason if it failed."""
        self._done = True
        try:
            kind, value = pickle.loads(self._recv.recv_bytes())
        except (EOFError, OSError):
            self._proc.join(5.0)
            raise InputError(f"the expert reference's process ended without a result (exit status {self._proc.exitcode})") from None
        finally:
            self._recv.close()
            shutil.rmtree(self._tmp, ignore_errors=True)  # the child is done with it once it has answered
        # not joined: the child's exit (SUMO's and a forked process's teardown) is multiprocessing's to reap
        if kind != "ok":
            raise InputError(f"the expert reference failed: {value}")
        return value

    def cancel(self) -> None:
        """Stop the child unless its result was taken (the planner's rollout failed, or no scoring)."""
        if self._done:
            return
        self._done = True
        if self._proc.is_alive():
            self._proc.kill()
        self._proc.join(5.0)
        self._recv.close()
        shutil.rmtree(self._tmp, ignore_errors=True)
