"""The Recorder in a forked child process, so recording costs the rollout almost nothing.

Why: encoding the per-step Foxglove scene and the MCAP records is pure Python (~0.1 ms per 0.1 s
step), 20 % of the fastest rollouts (the `expert`). SUMO and the planner use one core; the child
encodes, compresses and writes on the other. Every `flush_every_steps` the rollout's process packs the
log's new entries into one float array (cosim.log_stream) and copies it into a shared-memory ring
(cosim.recording.ring: no system call, no wake-up; the child polls it). A pipe stays for a doorbell byte
after control messages, and its closing tells the child that the rollout's process is gone.

Same file as the in-process Recorder (the child runs one), same crash safety: a flush in the rollout
is a flush in the child; if the rollout's process is killed the child writes what it received and
exits without finishing the file, which `cosim replay --salvage` repairs.
"""

from __future__ import annotations

import atexit
import contextlib
import multiprocessing
import os
import pickle
import queue
import threading

import numpy as np

from cosim.log_stream import LogStream, apply_delta, pack_log, unpack_log
from cosim.recording.ring import POLL_S, ShmRing
from cosim.rollout_log import RolloutLog

CLOSE_TIMEOUT_S = 120.0


def _decode(b: bytes):
    """A ring message -> the parent's message tuple: b"P" + pickle, or b"D" + a data delta whose float array
    travels raw after its pickled rest (8-byte length of that pickle first)."""
    if b[:1] == b"D":
        n = int.from_bytes(b[1:9], "little")
        op, head, d, flush = pickle.loads(b[9:9 + n])
        d["num"] = np.frombuffer(b, np.float64, offset=9 + n)
        return op, head, d, flush
    return pickle.loads(b[1:])


def _drain_ring(conn, ring: ShmRing, inbox) -> None:
    """The child's reading thread: decode every message of the ring into `inbox` as it comes (every POLL_S,
    at once on a doorbell byte; without a pause while the parent is filling the ring), so the ring never
    stays full however far behind the child's own work is; at the pipe's EOF (the rollout's process is
    gone) what the ring holds, then None."""
    eof = False
    while not eof:
        try:
            while conn.poll(0 if ring.has_data() else POLL_S):
                conn.recv_bytes()
        except (EOFError, OSError):
            eof = True
        for b in ring.take():
            inbox.put(_decode(b))
    for b in ring.take():
        inbox.put(_decode(b))
    inbox.put(None)


def _serve(conn, reply, parent_ends, ring, path: str, m, spec, planner_spec: str, kw: dict) -> None:
    """Child: own the Recorder; mirror the rollout log from the deltas; obey the parent's calls.
    conn: the doorbell pipe's reading end; reply: the answer pipe's writing end; ring: the messages."""
    from cosim.recording.writer import Recorder

    for c in parent_ends:  # the fork copied them: without this the parent's death would never read as EOF
        c.close()
    with contextlib.suppress(OSError):
        os.nice(10)  # the rollout comes first where the two share a CPU
    inbox: queue.SimpleQueue = queue.SimpleQueue()

    threading.Thread(target=_drain_ring, args=(conn, ring, inbox), daemon=True).start()
    rec, log = None, None
    try:
        rec = Recorder(path, m, spec, planner_spec, **kw)  # ~0.3-0.6 s: hashing the net, trimesh, the road mesh
        while True:
            msg = inbox.get()
            if msg is None:  # the rollout's process is gone: keep what was flushed, do not finish
                rec.flush()
                return
            op = msg[0]
            if op == "data":
                _, head, d, flush = msg
                log = apply_delta(log, head, d)
                rec.update(log, flush)
            elif op == "end_rollout":
                for k, v in msg[1].items():
                    setattr(log, k, v)
                rec.end_rollout(log, msg[2])
            elif op == "sync":
                reply.send(("synced", None))
            elif op == "close":
                rec.close(msg[1])
                reply.send(("closed", {"n_messages": rec.n_messages, "flush_points": rec.flush_points,
                                       "flush_s": rec.flush_s}))
                return
            elif op == "add_expert_packed":
                rec.add_expert(unpack_log(msg[1]))
            else:  # add_references, add_scores, add_metadata
                getattr(rec, op)(*msg[1:])
    except BaseException as e:  # report at close(); the parent must not hang on a dead child
        try:
            if rec is not None:
                rec.flush()
            reply.send(("error", f"{type(e).__name__}: {e}"))
        except (OSError, ValueError, BrokenPipeError):
            pass


class BackgroundRecorder:
    """Drop-in for Recorder (observer, end_rollout, add_expert, add_references, add_scores, close)."""

    def __init__(self, path: str, m, spec=None, planner_spec: str = "", **kw):
        ctx = multiprocessing.get_context("fork")
        data_r, self._conn = ctx.Pipe(duplex=False)  # parent -> child: doorbells, and EOF at the parent's death
        self._reply, reply_w = ctx.Pipe(duplex=False)  # child -> parent
        # 256 KB, about 13 s of simulation: the parent does not wait while the child starts up (hashing the net,
        # importing trimesh, the road mesh); the child drains it as it comes, whatever its own backlog
        self._ring = ShmRing()
        self._proc = ctx.Process(target=_serve, args=(data_r, reply_w, (self._conn, self._reply), self._ring, path, m,
                                                      spec, planner_spec, kw), name="cosim-recorder", daemon=True)
        self._proc.start()
        data_r.close()
        reply_w.close()
        self.path = path
        self.flush_every_steps = max(1, int(kw.get("flush_every_steps", 10)))
        self.closed = False
        self.error: str | None = None
        self.n_messages, self.flush_points, self.flush_s = 0, [], 0.0
        self._stream = LogStream()
        atexit.register(self.close)

    def _send(self, *msg) -> None:
        self._put((b"P", pickle.dumps(msg, protocol=pickle.HIGHEST_PROTOCOL)), doorbell=True)

    def _put(self, parts: tuple, doorbell: bool) -> None:
        if self.closed:
            return
        if not self._ring.put(parts, alive=self._proc.is_alive, timeout_s=CLOSE_TIMEOUT_S, wake=self._ring_doorbell):
            self._fail("the recorder process stopped")
        elif doorbell:  # a control message or a large one-off: the child reads it at once
            self._ring_doorbell()

    def _ring_doorbell(self) -> None:
        try:
            self._conn.send_bytes(b"!")
        except (BrokenPipeError, OSError):
            self._fail("the recorder process stopped")

    def _ship(self, log: RolloutLog, flush: bool) -> None:
        # the delta's float array goes into the ring as it is (no pickle copy); the child polls the ring, so a
        # second of simulation costs no system call
        head, d = self._stream.delta(log)
        num = d.pop("num")
        meta = pickle.dumps(("data", head, d, flush), protocol=pickle.HIGHEST_PROTOCOL)
        self._put((b"D" + len(meta).to_bytes(8, "little"), meta, num), doorbell=False)

    def __call__(self, log: RolloutLog, step: int) -> None:
        if (step + 1) % self.flush_every_steps == 0:
            self._ship(log, True)

    def end_rollout(self, log: RolloutLog, config_path: str | None = None) -> None:
        self._ship(log, False)
        self._send("end_rollout", {"end_reason": log.end_reason, "error": log.error, "wall_s": log.wall_s,
                                   "teleports": log.teleports, "sumo_collisions": log.sumo_collisions,
                                   "scenario": log.scenario}, config_path)

    def add_expert(self, log: RolloutLog) -> None:
        # packed (cosim.log_stream.pack_log): the log of a minute pickles in ~0.1 s, in this process's time
        self._send("add_expert_packed", pack_log(log))

    def add_references(self, plans) -> None:
        self._send("add_references", plans)

    def add_metadata(self, name: str, data: dict) -> None:
        self._send("add_metadata", name, data)

    def add_scores(self, scores: dict) -> None:
        self._send("add_scores", scores)

    def sync(self, timeout_s: float = CLOSE_TIMEOUT_S) -> float:
        """Wait until the child has handled everything sent so far; returns the seconds waited."""
        import time

        t0 = time.perf_counter()
        self._send("sync")
        if not self.closed and self._reply.poll(timeout_s):
            kind, info = self._reply.recv()
            if kind == "error":
                self._fail(info)
        return time.perf_counter() - t0

    def close(self, scores: dict | None = None) -> None:
        """Finish the file and wait for the child. Idempotent."""
        if self.closed:
            return
        self._send("close", scores)
        self.closed = True
        atexit.unregister(self.close)
        done = False
        try:
            if self._reply.poll(CLOSE_TIMEOUT_S):
                kind, info = self._reply.recv()
                if kind == "closed":
                    self.n_messages, self.flush_points, self.flush_s = info["n_messages"], info["flush_points"], info["flush_s"]
                    done = True
                else:
                    self.error = info
            else:
                self.error = f"the recorder process did not finish within {CLOSE_TIMEOUT_S:.0f} s"
        except (EOFError, OSError):
            self.error = self.error or "the recorder process stopped"
        if not done:
            self._proc.join(5.0)
            if self._proc.is_alive():
                self._proc.kill()
        # else the file is complete: the child's own exit (~10 ms for a forked copy of a big process) is not
        # waited for; multiprocessing reaps it
        self._conn.close()
        self._reply.close()

    def _fail(self, why: str) -> None:
        self.error = self.error or why
        self.closed = True

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def make_recorder(path: str, m, spec=None, planner_spec: str = "", **kw):
    """BackgroundRecorder where fork exists (Linux), else the in-process Recorder."""
    if "fork" in multiprocessing.get_all_start_methods() and os.environ.get("COSIM_RECORD_INPROCESS") != "1":
        return BackgroundRecorder(path, m, spec, planner_spec, **kw)
    from cosim.recording.writer import Recorder

    return Recorder(path, m, spec, planner_spec, **kw)


class NullRecorder:
    """`cosim sim --no-record`: the recorder interface, writing nothing."""

    error = None

    def __call__(self, log, step: int) -> None:
        pass

    def end_rollout(self, log, config_path=None) -> None:
        pass

    def add_expert(self, log) -> None:
        pass

    def add_references(self, plans) -> None:
        pass

    def add_scores(self, scores) -> None:
        pass

    def close(self, scores=None) -> None:
        pass
