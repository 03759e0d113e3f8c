"""The expert reference of a scenario, driven in a forked process while the planner drives in this one.

`cosim sim` scores a rollout against SUMO's own driver on the same scenario (the human filter, the
human's open-loop L2). That rollout does not depend on the planner's, so on a machine with a second
core it runs beside it instead of after it: the whole command is shorter by the expert's rollout. The
child is forked before this process starts SUMO (libsumo allows one simulation per process) and gets
its own scratch folder for the generated traffic (a copy of the files of the randomTrips that `cosim sim`
started first: cosim.random_trips), so the two never write the same path; its log comes back packed as
one array (cosim.log_stream.pack_log: 0.06 s against 0.21 s for the pickled log of a minute). Same seed,
same expert: the log equals a sequential run's (tests/test_expert_reference.py).

Once the expert is done the child has a core to spare while the planner still drives, so it also scores the
planner's rollout as it goes (cosim.evaluation.beside): `observer` ships the log's new entries every second;
scores.json is the same either way (tests/test_expert_reference.py). `cosim sim` junction 60 s MomADv2 waited
0.39-0.44 s for the child when it scored in 16-frame blocks, 0.08-0.20 s as it goes (3 alternating pairs). With
a cheap planner the child is the slower process, so once the rollout has ended this process shares what is left
(cosim.evaluation.beside.Split): `cosim sim` junction 60 s IDM, 5 alternating pairs, the wait 0.54-1.63 s
(median 1.31) before, 0.61-0.91 s (median 0.73) with the split. The child runs at nice 10: the planner's process
comes first where the two share a core.
"""

from __future__ import annotations

import contextlib
import fcntl
import multiprocessing as mp
import os
import pickle
import queue
import shutil
import signal
import tempfile
import threading

from cosim.errors import InputError
from cosim.evaluation.beside import Split, joined, score_beside, score_tail
from cosim.forkshare import ForkEvent, shared_ints
from cosim.log_stream import LogStream, drain, pack_log, unpack_log
from cosim.scoring.config import ScorerConfig


def spare_core() -> bool:
    """Whether this process may use a second core (its affinity mask, not the machine's core count)."""
    try:
        return len(os.sched_getaffinity(0)) >= 2
    except (AttributeError, OSError):
        return (os.cpu_count() or 1) >= 2


def _child(spec, m, tmp: str, conn, frames_conn, parent_ends, split, defer: bool, traffic) -> None:
    for c in parent_ends:  # the fork copied them: without this the parent's death would never read as EOF
        c.close()
    try:  # the child dies with cosim sim (Ctrl-C, a kill), never outlives it
        import ctypes

        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except Exception:  # noqa: BLE001 - not Linux: the parent still terminates it
        pass
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    with contextlib.suppress(OSError):
        os.nice(10)  # the planner's process comes first where they share a core (its start-up, its rollout)
    inbox: queue.SimpleQueue = queue.SimpleQueue()

    threading.Thread(target=drain, args=(frames_conn, inbox), daemon=True).start()
    try:
        from cosim.session import run_scenario

        _, _, log = run_scenario(spec, "expert", tmp, m, generated_in=traffic.folder if traffic else None)
        msg = ("ok", pack_log(log), score_beside(m, inbox, log, split, defer))
    except InputError as e:
        msg = ("input", str(e), None)
    except Exception as e:  # noqa: BLE001 - reported in the parent as one line
        msg = ("error", f"{type(e).__name__}: {e}", None)
    conn.send_bytes(pickle.dumps(msg, protocol=pickle.HIGHEST_PROTOCOL))
    conn.close()


class _SharedTraffic:
    """The rollout's process's randomTrips (cosim.random_trips.PendingTraffic), as the child sees it: its folder
    once a thread here has seen it finish (folder() waits; None if it failed: the rollout's process says why)."""

    def __init__(self, pending):
        self.dir, self._ready, self._ok = pending.dir, ForkEvent(), shared_ints([0])

    def announce(self, pending) -> None:
        try:
            pending.wait()
            self._ok[0] = 1
        except InputError:
            pass
        finally:
            self._ready.set()

    def folder(self) -> str | None:
        self._ready.wait()
        return self.dir if self._ok[0] else None


class ExpertReference:
    """Built (the child forked) before any simulation runs in this process; `observer` among the planner rollout's
    observers; `finish(log)` when the rollout has ended; `result()` when the expert log is needed (this process
    scores its share of the last frames meanwhile). defer: the child scores nothing before the end (tests);
    traffic: the scenario's generated traffic on its way (cosim.random_trips.PendingTraffic), copied by the child."""

    def __init__(self, spec, m, defer: bool = False, traffic=None):
        ctx = mp.get_context("fork")
        self._m, self._split = m, Split()
        shared = _SharedTraffic(traffic) if traffic is not None else None  # the child copies its files
        self._tmp = tempfile.mkdtemp(prefix="cosim-expert-")  # the child's generated traffic; removed here
        self._recv, send = ctx.Pipe(duplex=False)
        frames_r, self._frames = ctx.Pipe(duplex=False)
        try:  # room for a minute of the log: the rollout never waits while the expert still drives
            fcntl.fcntl(self._frames.fileno(), fcntl.F_SETPIPE_SZ, 1 << 20)
        except OSError:
            pass
        self._proc = ctx.Process(target=_child, args=(spec, m, self._tmp, send, frames_r, (self._recv, self._frames),
                                       self._split, defer, shared),
                                 name="cosim-expert", daemon=True)
        self._proc.start()
        if shared is not None:  # started after the fork: the child gets no copy of a running thread's state
            threading.Thread(target=shared.announce, args=(traffic,), daemon=True).start()
        send.close()
        frames_r.close()
        self._done = False
        self._stream = LogStream()
        self._n_scored = None  # frames with a whole scoring window, once finish() has shipped the whole log
        self._window = ScorerConfig().n_samples  # a frame is scored over this many instants from its own
        self._stream_ok = True
        # after result(): what was scored beside the rollout (cosim.evaluation.report.evaluate's references,
        # verdicts, blocks; None: the scoring computes them)
        self.beside: dict | None = None

    def _send(self, *msg) -> None:
        if not self._stream_ok:
            return
        try:
            self._frames.send_bytes(pickle.dumps(msg, protocol=pickle.HIGHEST_PROTOCOL))
        except OSError:  # the child is gone: result() reports why; the scoring plans the references itself
            self._stream_ok = False

    def observer(self, log, step: int) -> None:
        """Rollout observer: ship the log's new entries every second of simulation."""
        if (step + 1) % 10 == 0:
            self._send("data", *self._stream.delta(log))

    def finish(self, log) -> None:
        """The rollout has ended: ship the rest of its log (result() then waits for the scoring beside)."""
        self._send("data", *self._stream.delta(log))
        self._n_scored = sum(f.step + self._window - 1 < len(log.ego) for f in log.frames)
        self._log = log

    def result(self):
        """The expert's RolloutLog; InputError with the child's one-line reason if it failed. Afterwards
        `beside` holds what was scored beside the rollout (None: the scoring computes it)."""
        self._done = True
        if self._n_scored is None:  # no rollout was streamed (or it was never finished): nothing beside
            self._stream_ok = False
        share = self._split.back(self._n_scored) if self._stream_ok else None  # claimed before the child can
        self._send("end", self._n_scored)
        with contextlib.suppress(OSError):
            self._frames.close()
        try:
            tail = score_tail(self._log, self._m, self._split, share, self._n_scored) if self._stream_ok and share else []
            kind, value, beside = pickle.loads(self._recv.recv_bytes())
        except (EOFError, OSError):
            self._proc.join(5.0)
            raise InputError(f"the expert reference's process ended without a result (exit status {self._proc.exitcode})") from None
        finally:
            self._recv.close()
            shutil.rmtree(self._tmp, ignore_errors=True)  # the child is done with it once it has answered
        # not joined: the child's exit (SUMO's and a forked process's teardown) is multiprocessing's to reap
        if kind != "ok":
            raise InputError(f"the expert reference failed: {value}")
        if self._stream_ok and beside is not None:
            self.beside = joined(beside, tail, self._n_scored)
        return unpack_log(value)

    def cancel(self) -> None:
        """Stop the child unless its result was taken (the planner's rollout failed, or no scoring)."""
        if self._done:
            return
        self._done = True
        if self._proc.is_alive():
            self._proc.kill()
        self._proc.join(5.0)
        self._recv.close()
        with contextlib.suppress(OSError):
            self._frames.close()
        shutil.rmtree(self._tmp, ignore_errors=True)
