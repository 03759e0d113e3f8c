"""The expert reference of a scenario, driven in a forked process while the planner drives in this one.

`cosim sim` scores a rollout against SUMO's own driver on the same scenario (the human filter, the
human's open-loop L2). That rollout does not depend on the planner's, so on a machine with a second
core it runs beside it instead of after it: the whole command is shorter by the expert's rollout. The
child is forked before this process starts SUMO (libsumo allows one simulation per process) and gets
its own scratch folder for the generated traffic (the same files, from the same seed), so the two
never write the same path; its log comes back pickled, as a batch worker's does. Same seed, same
expert: the log equals a sequential run's (tests/test_expert_reference.py).

Once the expert is done the child has a core to spare while the planner still drives, so it also plans the
scoring's EP reference (PDM-Closed from every recorded frame, the largest share of the scoring) and scores
the expert's own windows at the frames' route progress (the human filter's verdicts): `observer` streams each
frame's inputs down a pipe as soon as its 4 s window is complete, and the child plans them in the scoring's
own chunks (cosim.evaluation.frames.reference_plans), so the plans are the bits an in-process scoring would
compute; scores.json is the same either way.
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

import numpy as np

from cosim.errors import InputError
from cosim.scoring.config import ScorerConfig


def spare_core() -> bool:
    """Whether this process may use a second core (its affinity mask, not the machine's core count)."""
    try:
        return len(os.sched_getaffinity(0)) >= 2
    except (AttributeError, OSError):
        return (os.cpu_count() or 1) >= 2


def _child(spec, m, tmp: str, conn, frames_conn, parent_ends) -> None:
    for c in parent_ends:  # the fork copied them: without this the parent's death would never read as EOF
        c.close()
    try:  # the child dies with cosim sim (Ctrl-C, a kill), never outlives it
        import ctypes

        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except Exception:  # noqa: BLE001 - not Linux: the parent still terminates it
        pass
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    inbox: queue.SimpleQueue = queue.SimpleQueue()

    def drain() -> None:  # from the start: the rollout must never find the pipe full while the expert drives
        while True:
            try:
                inbox.put(pickle.loads(frames_conn.recv_bytes()))
            except (EOFError, OSError):
                inbox.put(None)
                return

    threading.Thread(target=drain, daemon=True).start()
    try:
        from cosim.session import run_scenario

        _, _, log = run_scenario(spec, "expert", tmp, m)
        msg = ("ok", log, _score_beside(m, inbox, log))
    except InputError as e:
        msg = ("input", str(e), None)
    except Exception as e:  # noqa: BLE001 - reported in the parent as one line
        msg = ("error", f"{type(e).__name__}: {e}", None)
    conn.send_bytes(pickle.dumps(msg, protocol=pickle.HIGHEST_PROTOCOL))
    conn.close()


def _score_beside(m, inbox, expert) -> tuple:
    """The streamed frames' EP reference plans and the expert's verdicts at their route progress, chunk by chunk
    as the frames come; (None, None) when the stream broke off."""
    from cosim.evaluation.frames import REFERENCE_CHUNK, ExpertVerdicts, concat_verdicts, reference_plans

    route = seed = verdicts = None
    pending, refs, parts = [], [], []

    def chunk() -> None:
        refs.extend(reference_plans(m, route, seed, pending))
        parts.append(verdicts.at(np.array([x[-1] for x in pending], float)))  # x[-1]: the frame's route progress
        pending.clear()

    while True:
        msg = inbox.get()
        if msg is None:  # the rollout's process closed the stream without an end: nothing to trust
            return None, None
        if msg[0] == "route":
            _, route, seed = msg
            verdicts = ExpertVerdicts(expert, m, route)
        elif msg[0] == "frame":
            pending.append(msg[1])
            if len(pending) == REFERENCE_CHUNK:
                chunk()
        else:  # "end", with the number of frames sent
            if pending:
                chunk()
            if len(refs) != msg[1]:
                return None, None
            return refs, concat_verdicts(parts)


class ExpertReference:
    """`start()` before any simulation runs in this process; `observer` among the planner rollout's observers;
    `result()` when the expert log is needed."""

    def __init__(self, spec, m):
        ctx = mp.get_context("fork")
        self._tmp = tempfile.mkdtemp(prefix="cosim-expert-")  # the child's generated traffic; removed here
        self._recv, send = ctx.Pipe(duplex=False)
        frames_r, self._frames = ctx.Pipe(duplex=False)
        try:  # room for a minute of frames: the rollout never waits while the expert still drives
            fcntl.fcntl(self._frames.fileno(), fcntl.F_SETPIPE_SZ, 1 << 20)
        except OSError:
            pass
        self._proc = ctx.Process(target=_child, args=(spec, m, self._tmp, send, frames_r, (self._recv, self._frames)),
                                 name="cosim-expert", daemon=True)
        self._proc.start()
        send.close()
        frames_r.close()
        self._done = False
        self._sent = 0  # frames streamed
        self._route_sent = False
        self._window = ScorerConfig().n_samples  # a frame is scored over this many instants from its own
        self._stream_ok = True
        # after result(): the streamed frames' EP reference plans and the expert's verdicts there (None: the
        # scoring computes them)
        self.references: list | None = None
        self.verdicts: tuple | None = None

    def _send(self, *msg) -> None:
        if not self._stream_ok:
            return
        try:
            self._frames.send_bytes(pickle.dumps(msg, protocol=pickle.HIGHEST_PROTOCOL))
        except OSError:  # the child is gone: result() reports why; the scoring plans the references itself
            self._stream_ok = False

    def observer(self, log, step: int) -> None:
        """Rollout observer: stream every frame whose 4 s scoring window has completed."""
        from cosim.evaluation.frames import frame_inputs

        if not self._route_sent:  # the route as the rollout rebuilt it from the ego's start lane
            self._route_sent = True
            self._send("route", log.route, log.seed)
        frames = log.frames
        while self._sent < len(frames) and frames[self._sent].step + self._window - 1 < len(log.ego):
            f = frames[self._sent]
            self._send("frame", frame_inputs(log, f, f.step))
            self._sent += 1

    def result(self):
        """The expert's RolloutLog; InputError with the child's one-line reason if it failed. Afterwards
        `references` and `verdicts` hold what was scored beside the rollout (None: the scoring computes them)."""
        self._done = True
        self._send("end", self._sent)
        with contextlib.suppress(OSError):
            self._frames.close()
        try:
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
        if self._stream_ok:
            self.references, self.verdicts = beside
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
        with contextlib.suppress(OSError):
            self._frames.close()
        shutil.rmtree(self._tmp, ignore_errors=True)
