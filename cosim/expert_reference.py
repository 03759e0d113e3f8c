"""The expert reference of a scenario, driven in a forked process while the planner drives in this one.

`cosim sim` scores a rollout against SUMO's own driver on the same scenario (the human filter, the
human's open-loop L2). That rollout does not depend on the planner's, so on a machine with a second
core it runs beside it instead of after it: the whole command is shorter by the expert's rollout. The
child is forked before this process starts SUMO (libsumo allows one simulation per process) and gets
its own scratch folder for the generated traffic (a copy of the files of the randomTrips `cosim sim` started
first: cosim.random_trips), so the two never write the same path; its log comes back packed as one array (cosim.log_stream.pack_log: 0.06 s against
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

With a cheap planner the child is the slower process (its expert's rollout, then every reference), and the rollout's
process would only wait: so once the rollout has ended the two share what is left (`_Split`: the child claims chunks
of frames from the front, this process from the back, until they meet). `cosim sim` junction 60 s IDM, 5 alternating
pairs: the wait 0.54-1.63 s (median 1.31) before, 0.61-0.91 s (median 0.73) with the split.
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
        msg = ("ok", pack_log(log), _score_beside(m, inbox, log, split, defer))
    except InputError as e:
        msg = ("input", str(e), None)
    except Exception as e:  # noqa: BLE001 - reported in the parent as one line
        msg = ("error", f"{type(e).__name__}: {e}", None)
    conn.send_bytes(pickle.dumps(msg, protocol=pickle.HIGHEST_PROTOCOL))
    conn.close()


REF_MIN_FRAMES = 4  # EP reference plans beside the rollout, planned once this many frames wait (fewer: per-call cost)
CHUNK = 16  # frames planned or scored per call (per frame at 16: 8.2 ms of references, 4.3 of views; at 4: 12.8, 6.4)
MIN_CHUNK = 4  # near the meeting point claims shrink to a third of what is left, not below this


class _Split:
    """Which process scores which frames once the rollout has ended: the child takes chunks from the front
    (`lo`: the frames whose EP references it plans), the rollout's process from the back (`hi`), under one
    lock, until they meet. With a cheap planner the child is the slower process (the expert's rollout, then
    every reference): the parent, which would only wait, takes half of what is left."""

    OPEN = 1 << 62  # hi before the rollout has ended

    def __init__(self, ctx):
        self._lock, self._v = ctx.Lock(), ctx.RawArray("q", [0, self.OPEN])  # lo, hi

    @staticmethod
    def _size(lo: int, hi: int) -> int:
        """A claim's frames: CHUNK, down to a third of what is left near the end (the two finish together)."""
        return CHUNK if hi == _Split.OPEN else min(CHUNK, max(MIN_CHUNK, (hi - lo) // 3))

    def front(self, upto: int) -> int:
        """The child claims the next frames up to `upto` (never the parent's): the new front."""
        with self._lock:
            lo, hi = self._v
            self._v[0] = max(lo, min(upto, hi, lo + self._size(lo, hi)))
            return self._v[0]

    def back(self, n: int) -> tuple[int, int] | None:
        """The parent claims the last frames still free among the first n: (start, stop) or None."""
        with self._lock:
            hi = min(self._v[1], n)
            lo = max(self._v[0], hi - self._size(self._v[0], hi))
            self._v[1] = min(hi, lo)
            return (lo, hi) if lo < hi else None


def _score_beside(m, inbox, expert, split: _Split, defer: bool = False) -> dict | None:
    """Score the streamed rollout as it goes: each frame's EP reference once the frame exists (its inputs are the
    frame's own), its expert verdicts and both views once its 4 s window is complete; at the end, what is left
    shared with the rollout's process (`split`: this returns the frames before the meeting point, "split").
    None when the stream broke off. Any batching gives the scoring's own bits (every batched computation is row
    by row, see cosim.arrays.row_product). defer: nothing before the end (tests: the parent takes a share)."""
    from cosim.evaluation.frames import ExpertVerdicts, ReferencePlanner, concat_blocks, concat_verdicts, frame_inputs, score_frame_block
    from cosim.log_stream import apply_delta

    cfg = ScorerConfig()
    log = verdicts = layers = planner = None
    refs, parts, blocks = [], [], []
    n_views = 0  # frames whose views are scored (a prefix of the log's frames, as the scoring's)

    def plannable() -> int:
        """The log's frames early enough for a whole window within the nominal duration (a prefix): the later
        ones are never scored, so their references are not planned."""
        if not log.nominal_s:
            return len(log.frames)
        last = round(log.nominal_s / cfg.dt_s)
        return sum(f.step + cfg.n_samples - 1 <= last for f in log.frames)

    def plan_refs(upto: int) -> bool:
        """One chunk of references up to frame `upto`, claimed first (the parent may own the rest): any planned."""
        stop = split.front(upto) if len(refs) < upto else 0
        if stop <= len(refs):
            return False
        refs.extend(planner([frame_inputs(log, f, f.step) for f in log.frames[len(refs):stop]]))
        return True

    def score_views(upto: int) -> bool:
        """One chunk of verdicts and views up to frame `upto` (of the frames with references): any scored."""
        nonlocal n_views
        stop = min(upto, len(refs), n_views + CHUNK)
        if stop <= n_views:
            return False
        frames = log.frames[n_views:stop]
        parts.append(verdicts.at(np.asarray(log.progress_m, float)[[f.step for f in frames]]))
        blocks.append(score_frame_block(log, m, layers, frames, [f.plan_poses for f in frames], refs[n_views:stop], cfg))
        n_views = stop
        return True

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
        if defer and not end:
            continue
        if layers is None:
            planner, verdicts = ReferencePlanner(m, log.route, log.seed, cfg), ExpertVerdicts(expert, m, log.route, cfg)
            layers = planner.pdm.layers  # scoring_map(m, log.route), once for both
        # the frames with a whole window so far (at the end: the scored ones, as the rollout's process counts them)
        n_whole = msg[1] if end else sum(f.step + cfg.n_samples - 1 < len(log.ego) for f in log.frames)
        if n_whole < n_views or n_whole > len(log.frames):
            return None
        if end:  # chunk by chunk until the parent's share begins, views before the next claim (claims come late)
            while score_views(n_whole) or plan_refs(n_whole):
                pass
            cut = min(len(refs), n_whole)  # the parent scores [cut, n_whole)
            if n_views != cut:
                return None
            parts.append(verdicts.at(np.asarray(log.progress_m, float)[[f.step for f in log.frames[cut:n_whole]]]))
            return {"references": refs[:cut], "verdicts": concat_verdicts(parts), "split": cut,
                    "blocks": concat_blocks(blocks) if blocks else None}
        n_plan = plannable()
        while (n_whole - n_views >= 2 and score_views(n_whole)) or \
                ((n_plan - len(refs) >= REF_MIN_FRAMES or n_whole - n_views >= 2) and plan_refs(max(n_plan, n_whole))):
            pass


def _joined(beside: dict, tail: list, n: int) -> dict | None:
    """The child's frames [0, split) and this process's [split, n) as one; None where they do not meet."""
    from cosim.evaluation.frames import concat_blocks

    starts = [beside["split"]] + [a + len(r) for a, r, _ in tail]
    if [a for a, _, _ in tail] != starts[:-1] or starts[-1] != n:
        return None
    blocks = ([beside["blocks"]] if beside["blocks"] is not None else []) + [b for _, _, b in tail]
    return {"references": beside["references"] + [r for _, rs, _ in tail for r in rs], "verdicts": beside["verdicts"],
            "blocks": concat_blocks(blocks) if blocks else None, "split": beside["split"]}


class _SharedTraffic:
    """The rollout's process's randomTrips (cosim.random_trips.PendingTraffic), as the child sees it: its folder
    once a thread here has seen it finish (folder() waits; None if it failed: the rollout's process says why)."""

    def __init__(self, ctx, pending):
        self.dir, self._ready, self._ok = pending.dir, ctx.Event(), ctx.RawValue("b", 0)

    def announce(self, pending) -> None:
        try:
            pending.wait()
            self._ok.value = 1
        except InputError:
            pass
        finally:
            self._ready.set()

    def folder(self) -> str | None:
        self._ready.wait()
        return self.dir if self._ok.value else None


class ExpertReference:
    """Built (the child forked) before any simulation runs in this process; `observer` among the planner rollout's
    observers; `finish(log)` when the rollout has ended; `result()` when the expert log is needed (this process
    scores its share of the last frames meanwhile). defer: the child scores nothing before the end (tests);
    traffic: the scenario's generated traffic on its way (cosim.random_trips.PendingTraffic), copied by the child."""

    def __init__(self, spec, m, defer: bool = False, traffic=None):
        ctx = mp.get_context("fork")
        self._m, self._split = m, _Split(ctx)
        shared = _SharedTraffic(ctx, traffic) if traffic is not None else None  # the child copies its files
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
            tail = self._score_tail(share) if self._stream_ok and share else []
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
            self.beside = _joined(beside, tail, self._n_scored)
        return unpack_log(value)

    def _score_tail(self, share: tuple[int, int]) -> list:
        """This process's share of the last frames (chunks claimed from the back while the child works from the
        front): [(start, references, views block)] in frame order."""
        from cosim.evaluation.frames import ReferencePlanner, frame_inputs, score_frame_block

        log, m, cfg = self._log, self._m, ScorerConfig()
        plan, out = ReferencePlanner(m, log.route, log.seed, cfg), []
        layers = plan.pdm.layers  # scoring_map(m, log.route)
        while share is not None:
            frames = log.frames[share[0]:share[1]]
            refs = plan([frame_inputs(log, f, f.step) for f in frames])
            out.append((share[0], refs, score_frame_block(log, m, layers, frames, [f.plan_poses for f in frames],
                                                          refs, cfg)))
            share = self._split.back(self._n_scored)
        return out[::-1]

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
