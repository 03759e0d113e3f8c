"""The Recorder in a child process, so recording costs the rollout almost nothing.

Why: encoding the per-step Foxglove scene and the MCAP records is pure Python (~0.1 ms per 0.1 s
step), 20 % of the fastest rollouts (the `expert`). SUMO and the planner use one core; the child
encodes, compresses and writes on the other. Every `flush_every_steps` the rollout's process packs the
log's new entries into one float array (cosim.log_stream) and copies it into a shared-memory ring
(cosim.recording.ring: no system call, no wake-up; the child polls it). A pipe stays for a doorbell byte
after control messages, and its closing tells the child that the rollout's process is gone. The child is a
spawned interpreter (cosim.recording.child: why not a fork), its first message the Recorder's arguments.

Same file as the in-process Recorder (the child runs one), same crash safety: a flush in the rollout
is a flush in the child; if the rollout's process is killed the child writes what it received and
exits without finishing the file, which `cosim replay --salvage` repairs.
"""

from __future__ import annotations

import atexit
import pickle
import subprocess

import numpy as np

from cosim.log_stream import LogStream, apply_delta, pack_log, unpack_log
from cosim.map.cache import entry_of, read_entry
from cosim.recording.child import RecorderChild, background_available, send_reply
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


def serve(inbox, reply_fd: int) -> None:
    """Child (cosim.recording.child): own the Recorder; mirror the rollout log from the deltas; obey the parent's
    calls. inbox: the ring's raw messages (None: the rollout's process is gone), the first one the Recorder's
    arguments; reply_fd: the answer pipe's writing end."""
    from cosim.recording.writer import Recorder

    def reply(msg) -> None:
        send_reply(reply_fd, msg)

    rec, log = None, None
    try:
        first = inbox.get()
        if first is None:  # the rollout's process died before it could say what to record
            return
        _, path, where, spec, planner_spec, kw = _decode(first)
        m = read_entry(*where[1:]) if where[0] == "entry" else where[1]
        rec = Recorder(path, m, spec, planner_spec, **kw)  # ~0.3-0.6 s: hashing the net, trimesh, the road mesh
        while True:
            raw = inbox.get()
            if raw is None:  # the rollout's process is gone: keep what was flushed, do not finish
                rec.flush()
                return
            msg = _decode(raw)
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
                reply(("synced", None))
            elif op == "close":
                rec.close(msg[1])
                reply(("closed", {"n_messages": rec.n_messages, "flush_points": rec.flush_points,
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
            reply(("error", f"{type(e).__name__}: {e}"))
        except (OSError, ValueError, BrokenPipeError):
            pass


class BackgroundRecorder:
    """Drop-in for Recorder (observer, end_rollout, add_expert, add_references, add_scores, close).
    child: a RecorderChild spawned earlier (None: spawned now); a child serves one recorder."""

    def __init__(self, path: str, m, spec=None, planner_spec: str = "", child: RecorderChild | None = None, **kw):
        if child is not None and child.taken:
            raise ValueError("a RecorderChild serves one recorder")
        child = child or RecorderChild()
        child.taken = True
        self._child, self._proc, self._ring = child, child.proc, child.ring
        self.path = path
        self.flush_every_steps = max(1, int(kw.get("flush_every_steps", 10)))
        self.closed = False
        self.error: str | None = None
        self.n_messages, self.flush_points, self.flush_s = 0, [], 0.0
        self._stream = LogStream()
        atexit.register(self.close)
        entry = entry_of(m)  # the child reads the map from the cache (~1 ms there) rather than a pickle (~3 ms here)
        self._send("init", path, ("entry", entry, m.path) if entry else ("map", m), spec, planner_spec, kw)

    def _send(self, *msg) -> None:
        self._put((b"P", pickle.dumps(msg, protocol=pickle.HIGHEST_PROTOCOL)), doorbell=True)

    def _put(self, parts: tuple, doorbell: bool) -> None:
        if self.closed:
            return
        if not self._ring.put(parts, alive=self._child.alive, timeout_s=CLOSE_TIMEOUT_S, wake=self._ring_doorbell):
            self._fail("the recorder process stopped")
        elif doorbell:  # a control message or a large one-off: the child reads it at once
            self._ring_doorbell()

    def _ring_doorbell(self) -> None:
        if not self._child.ring_doorbell():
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
        if not self.closed and self._child.poll_reply(timeout_s):
            kind, info = self._child.recv_reply()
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
            if self._child.poll_reply(CLOSE_TIMEOUT_S):
                kind, info = self._child.recv_reply()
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
            try:
                self._proc.wait(5.0)
            except subprocess.TimeoutExpired:
                self._proc.kill()
        else:  # the file is complete: the child's exit (~ms) is waited for at this process's, not now
            atexit.register(_reap, self._proc)
        self._child.close()

    def _fail(self, why: str) -> None:
        self.error = self.error or why
        self.closed = True

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _reap(proc: subprocess.Popen) -> None:
    """At exit: a finished recorder's child has exited or is about to (no process left behind)."""
    try:
        proc.wait(5.0)
    except subprocess.TimeoutExpired:
        proc.kill()


def make_recorder(path: str, m, spec=None, planner_spec: str = "", child: RecorderChild | None = None, **kw):
    """BackgroundRecorder on POSIX systems, else the in-process Recorder. child: from spawn_child()
    (None: spawned now where needed; cosim.recording.child.spawn_child)."""
    if child is not None or background_available():
        return BackgroundRecorder(path, m, spec, planner_spec, child=child, **kw)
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
