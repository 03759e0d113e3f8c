"""The expert reference of a scenario, driven in a forked process while the planner drives in this one.

`cosim sim` scores a rollout against SUMO's own driver on the same scenario (the human filter, the
human's open-loop L2). That rollout does not depend on the planner's, so on a machine with a second
core it runs beside it instead of after it: the whole command is shorter by the expert's rollout. The
child is forked before this process starts SUMO (libsumo allows one simulation per process) and gets
its own scratch folder for the generated traffic (the same files, from the same seed), so the two
never write the same path; its log comes back pickled, as a batch worker's does. Same seed, same
expert: the log equals a sequential run's (tests/test_expert_reference.py).

Once the expert is done the child has a core to spare while the planner still drives, so it also scores the
planner's rollout as it goes: `observer` ships the log's new entries every second (cosim.log_stream), and
the child scores each block of FRAME_BLOCK frames whose 4 s windows are complete
(cosim.evaluation.frames.score_frame_block: the EP reference planned by PDM-Closed, the expert's verdicts at
the frames' route progress, both views). The in-process scoring cuts the same blocks, so the numbers are the
bits it would compute; scores.json is the same either way (tests/test_expert_reference.py). The child runs
at nice 10: the planner's process comes first where the two share a core.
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
from cosim.log_stream import LogStream, drain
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
    with contextlib.suppress(OSError):
        os.nice(10)  # the planner's process comes first where they share a core (its start-up, its rollout)
    inbox: queue.SimpleQueue = queue.SimpleQueue()

    threading.Thread(target=drain, args=(frames_conn, inbox), daemon=True).start()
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


def _score_beside(m, inbox, expert) -> dict | None:
    """Score the streamed rollout's frames in the scoring's own blocks as their 4 s windows complete: the EP
    reference plans, the expert's verdicts at their route progress and both views (score_frame_block); None
    when the stream broke off."""
    from cosim.evaluation.frames import (FRAME_BLOCK, ExpertVerdicts, concat_blocks, concat_verdicts,
                                         frame_inputs, reference_plans, score_frame_block)
    from cosim.log_stream import apply_delta
    from cosim.scoring.layers import scoring_map

    cfg = ScorerConfig()
    log = verdicts = layers = None
    refs, parts, blocks = [], [], []

    def score(frames: list) -> None:
        inputs = [frame_inputs(log, f, f.step) for f in frames]
        block_refs = reference_plans(m, log.route, log.seed, inputs, cfg)
        refs.extend(block_refs)
        parts.append(verdicts.at(np.array([x[-1] for x in inputs], float)))  # x[-1]: the frame's route progress
        blocks.append(score_frame_block(log, m, layers, frames, [f.plan_poses for f in frames], block_refs, cfg))

    while True:
        msg = inbox.get()
        if msg is None:  # the rollout's process closed the stream without an end: nothing to trust
            return None
        if msg[0] == "data":
            log = apply_delta(log, msg[1], msg[2])
            if layers is None:
                layers, verdicts = scoring_map(m, log.route), ExpertVerdicts(expert, m, log.route, cfg)
        complete = [f for f in log.frames[len(refs):] if f.step + cfg.n_samples - 1 < len(log.ego)] if log else []
        while len(complete) >= FRAME_BLOCK:  # whole blocks only, as the scoring cuts them
            score(complete[:FRAME_BLOCK])
            complete = complete[FRAME_BLOCK:]
        if msg[0] == "end":  # the log is whole: the last, shorter block
            if complete:
                score(complete)
            if log is None or len(refs) != msg[1]:
                return None
            return {"references": refs, "verdicts": concat_verdicts(parts),
                    "blocks": concat_blocks(blocks) if blocks else None}


class ExpertReference:
    """`start()` before any simulation runs in this process; `observer` among the planner rollout's observers;
    `result()` when the expert log is needed."""

    def __init__(self, spec, m):
        ctx = mp.get_context("fork")
        self._tmp = tempfile.mkdtemp(prefix="cosim-expert-")  # the child's generated traffic; removed here
        self._recv, send = ctx.Pipe(duplex=False)
        frames_r, self._frames = ctx.Pipe(duplex=False)
        try:  # room for a minute of the log: the rollout never waits while the expert still drives
            fcntl.fcntl(self._frames.fileno(), fcntl.F_SETPIPE_SZ, 1 << 20)
        except OSError:
            pass
        self._proc = ctx.Process(target=_child, args=(spec, m, self._tmp, send, frames_r, (self._recv, self._frames)),
                                 name="cosim-expert", daemon=True)
        self._proc.start()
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

    def result(self):
        """The expert's RolloutLog; InputError with the child's one-line reason if it failed. Afterwards
        `beside` holds what was scored beside the rollout (None: the scoring computes it)."""
        self._done = True
        if self._n_scored is None:  # no rollout was streamed (or it was never finished): nothing beside
            self._stream_ok = False
        self._send("end", self._n_scored)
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
            self.beside = beside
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
