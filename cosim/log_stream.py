"""A growing RolloutLog shipped to another process in deltas (the recorder's child, the expert reference's).

`LogStream.delta(log)` packs what the log gained since the last call into a few arrays (few, large arrays
pickle fast: ~0.2 ms a second of simulation); `apply_delta` grows a mirror log from them, entry for entry
equal to the original (the floats are copied, never recomputed).
"""

from __future__ import annotations

import dataclasses
import pickle

import numpy as np

from cosim.rollout_log import FrameRecord, RolloutLog
from cosim.types import AgentStates

_FLOATS = ("yaw_rad", "speed_mps", "accel_mps2", "length_m", "width_m")


def pack_agents(agents: list) -> tuple:
    """AgentStates per instant -> (counts, uid, kind, (N, 7) floats)."""
    counts = np.array([len(a) for a in agents], np.int64)
    if not len(agents):
        return counts, None, None, None
    cat = np.concatenate
    f = np.empty((int(counts.sum()), 7))
    f[:, :2] = cat([a.xy_m for a in agents])
    for k, name in enumerate(_FLOATS, 2):
        f[:, k] = cat([getattr(a, name) for a in agents])
    return counts, cat([a.uid for a in agents]), cat([a.kind for a in agents]), f


def unpack_agents(counts: np.ndarray, uid, kind, f) -> list:
    if uid is None:
        return []
    cuts = np.cumsum(counts)[:-1]
    u, k, fs = np.split(uid, cuts), np.split(kind, cuts), np.split(f, cuts)
    return [AgentStates(u[i], fs[i][:, :2].copy(), *(fs[i][:, j].copy() for j in range(2, 7)), k[i])
            for i in range(len(counts))]


def frame_tuple(fr: FrameRecord) -> tuple:
    return tuple(getattr(fr, f.name) for f in dataclasses.fields(fr))


class LogStream:
    """The sending side: remembers how much of the log it has shipped."""

    def __init__(self):
        self.n_inst = self.n_frames = self.n_err = 0
        self.head_sent = False

    def delta(self, log: RolloutLog) -> tuple[dict | None, dict]:
        """(head, delta): head (the RolloutLog's constructor fields) the first time only, else None."""
        head = None
        if not self.head_sent:
            head = dict(planner=log.planner, seed=log.seed, network=log.network, route_edges=tuple(log.route_edges),
                        route=log.route, nominal_s=log.nominal_s)
            self.head_sent = True
        i0, i1 = self.n_inst, len(log.times_s)
        d = {"times_s": log.times_s[i0:i1], "ego": np.array(log.ego[i0:i1], float).reshape(i1 - i0, 11),
             "progress_m": log.progress_m[i0:i1], "tls": log.tls[i0:i1],
             "pose_err": log.sumo_pose_error_m[self.n_err:], "agents": pack_agents(log.agents[i0:i1]),
             "frames": [frame_tuple(fr) for fr in log.frames[self.n_frames:]], "teleports": log.teleports,
             "sumo_collisions": log.sumo_collisions}
        self.n_inst, self.n_frames, self.n_err = i1, len(log.frames), len(log.sumo_pose_error_m)
        return head, d


def apply_delta(log: RolloutLog | None, head: dict | None, d: dict) -> RolloutLog:
    """The mirror log grown by one delta (a new one from `head` when given)."""
    if head is not None:
        log = RolloutLog(**head)
    log.times_s += d["times_s"]
    log.ego += list(d["ego"])
    log.progress_m += d["progress_m"]
    log.tls += d["tls"]
    log.sumo_pose_error_m += d["pose_err"]
    log.agents += unpack_agents(*d["agents"])
    log.frames += [FrameRecord(*fr) for fr in d["frames"]]
    log.teleports, log.sumo_collisions = d["teleports"], d["sumo_collisions"]
    return log


def drain(conn, inbox) -> None:
    """A child's reading thread: unpickle every message of `conn` into `inbox` at once (None at EOF), so that
    the writing process never finds the pipe full, however far behind the child's own work is."""
    while True:
        try:
            inbox.put(pickle.loads(conn.recv_bytes()))
        except (EOFError, OSError):
            inbox.put(None)
            return
