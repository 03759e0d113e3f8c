"""The expert reference of a scenario, driven in a forked process while the planner drives in this one.

`cosim sim` scores a rollout against SUMO's own driver on the same scenario (the human filter, the
human's open-loop L2). That rollout does not depend on the planner's, so on a machine with a second
core it runs beside it instead of after it: the whole command is shorter by the expert's rollout. The
child is forked before this process starts SUMO (libsumo allows one simulation per process) and gets
its own scratch folder for the generated traffic (the same files, from the same seed), so the two
never write the same path; its log comes back packed as one array (cosim.log_stream.pack_log: 0.06 s against
0.21 s for the pickled log of a minute). Same seed, same expert: the log equals a sequential run's
(tests/test_expert_reference.py).

Once the expert is done the child has a core to spare while the planner still drives, so it also scores the
planner's rollout as it goes: `observer` ships the log's new entries every second (cosim.log_stream); the
child plans each frame's EP reference (PDM-Closed) once the frame exists and scores the expert's verdicts at
its route progress and both views (cosim.evaluation.frames.score_frame_block) once its 4 s window is complete.
Any batching gives the bits the in-process scoring computes (every batched computation is row by row), so
scores.json is the same either way (tests/test_expert_reference.py), and when the rollout ends only its last
second is left to score: `cosim sim` junction 60 s MomADv2 waited 0.39-0.44 s for the child before, 0.08-0.20 s
now (3 alternating pairs). The child runs at nice 10: the planner's process comes first where the two share a core.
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
from cosim.log_stream import LogStream, drain, pack_log, unpack_log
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
        msg = ("ok", pack_log(log), _score_beside(m, inbox, log))
    except InputError as e:
        msg = ("input", str(e), None)
    except Exception as e:  # noqa: BLE001 - reported in the parent as one line
        msg = ("error", f"{type(e).__name__}: {e}", None)
    conn.send_bytes(pickle.dumps(msg, protocol=pickle.HIGHEST_PROTOCOL))
    conn.close()


REF_MIN_FRAMES = 4  # EP reference plans beside the rollout, planned once this many frames wait (fewer: per-call cost)


def _score_beside(m, inbox, expert) -> dict | None:
    """Score the streamed rollout as it goes: each frame's EP reference once the frame exists (its inputs are the
    frame's own), its expert verdicts and both views once its 4 s window is complete; None when the stream
    broke off. Any batching gives the scoring's own bits (every batched computation is row by row, see
    cosim.arrays.row_product), so nothing waits for a whole FRAME_BLOCK: at the end only the last second's
    frames are left to score while the rollout's process waits."""
    from cosim.evaluation.frames import ExpertVerdicts, concat_blocks, concat_verdicts, frame_inputs, reference_plans, score_frame_block
    from cosim.log_stream import apply_delta
    from cosim.scoring.layers import scoring_map

    cfg = ScorerConfig()
    log = verdicts = layers = None
    refs, parts, blocks = [], [], []
    n_views = 0  # frames whose views are scored (a prefix of the log's frames, as the scoring's)

    def plannable() -> int:
        """The log's frames early enough for a whole window within the nominal duration (a prefix): the later
        ones are never scored, so their references are not planned."""
        if not log.nominal_s:
            return len(log.frames)
        last = round(log.nominal_s / cfg.dt_s)
        return sum(f.step + cfg.n_samples - 1 <= last for f in log.frames)

    def plan_refs(upto: int) -> None:
        inputs = [frame_inputs(log, f, f.step) for f in log.frames[len(refs):upto]]
        refs.extend(reference_plans(m, log.route, log.seed, inputs, cfg))

    def score_views(frames: list) -> None:
        nonlocal n_views
        parts.append(verdicts.at(np.asarray(log.progress_m, float)[[f.step for f in frames]]))
        blocks.append(score_frame_block(log, m, layers, frames, [f.plan_poses for f in frames],
                                        refs[n_views:n_views + len(frames)], cfg))
        n_views += len(frames)

    while True:
        msgs = [inbox.get()]  # and whatever else has arrived meanwhile: one batch for all of it
        while msgs[-1] is not None and msgs[-1][0] == "data":
            try:
                msgs.append(inbox.get_nowait())
            except queue.Empty:
                break
        for msg in msgs:
            if msg is None:  # the rollout's process closed the stream without an end: nothing to trust
                return None
            if msg[0] == "data":
                log = apply_delta(log, msg[1], msg[2])
        end = msg[0] == "end"
        if log is None or end and msg[1] is None:
            return None
        if layers is None:
            layers, verdicts = scoring_map(m, log.route), ExpertVerdicts(expert, m, log.route, cfg)
        # the frames with a whole window so far (at the end: the scored ones, as the rollout's process counts them)
        n_whole = msg[1] if end else sum(f.step + cfg.n_samples - 1 < len(log.ego) for f in log.frames)
        if n_whole < n_views or n_whole > len(log.frames):
            return None
        views_due = n_whole - n_views >= (1 if end else 2)
        n_plan = n_whole if end else plannable()
        if (not end and n_plan - len(refs) >= REF_MIN_FRAMES) or (views_due and len(refs) < n_whole):
            plan_refs(max(n_plan, n_whole))
        if views_due:
            score_views(log.frames[n_views:n_whole])
        if end:
            return {"references": refs[:n_whole], "verdicts": concat_verdicts(parts),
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
