"""A growing RolloutLog shipped to another process in deltas (the recorder's child, the expert reference's).

`LogStream.delta(log)` packs what the log gained since the last call into one float array (one array pickles
and copies fast; gathering the per-instant small arrays is what costs: ~0.1 ms a second of simulation);
`apply_delta` grows a mirror log from them, entry for entry equal to the original (the floats are copied,
never recomputed).
"""

from __future__ import annotations

import dataclasses
import operator
import pickle

import numpy as np

from cosim.rollout_log import FrameRecord, RolloutLog
from cosim.types import AgentStates

# the agents' columns after (x, y), in the packed block's rows; uid and kind are exact in float64
_COLS = ("uid", "yaw_rad", "speed_mps", "accel_mps2", "length_m", "width_m", "kind")
_EGO = 11
frame_tuple = operator.attrgetter(*(f.name for f in dataclasses.fields(FrameRecord)))


def pack_instants(times_s: list, progress_m: list, ego: list, agents: list) -> np.ndarray:
    """n instants -> one float64 array (one array pickles and copies far cheaper than a dozen): times (n),
    progress (n), agent counts (n), ego states (n, 11), then the N agents as 9 rows (x, y, uid, yaw, speed,
    accel, length, width, kind) of N."""
    n = len(times_s)
    counts = [len(a) for a in agents]
    n_ag = sum(counts)
    num = np.empty(n * (3 + _EGO) + 9 * n_ag)
    num[:n], num[n:2 * n], num[2 * n:3 * n] = times_s, progress_m, counts
    if n:
        np.concatenate(ego, out=num[3 * n:(3 + _EGO) * n])
    if n_ag:
        f = num[(3 + _EGO) * n:].reshape(9, n_ag)
        f[0:2] = np.concatenate([a.xy_m for a in agents]).T
        # the 7 columns of every instant in one call, row after row (uid and kind cast exactly): 59 -> 46 us a second
        np.concatenate([getattr(a, name) for name in _COLS for a in agents], out=f[2:].reshape(-1), casting="unsafe")
    return num


def unpack_instants(num: np.ndarray, n: int) -> tuple[list, list, list, list]:
    """The inverse of pack_instants: (times_s, progress_m, ego (11,) arrays, AgentStates), equal entry for entry."""
    times, progress = num[:n].tolist(), num[n:2 * n].tolist()
    counts = num[2 * n:3 * n].astype(np.int64)
    ego = list(num[3 * n:(3 + _EGO) * n].reshape(n, _EGO).copy())
    f = num[(3 + _EGO) * n:].reshape(9, -1)
    cuts = np.cumsum(counts)[:-1]
    xy = np.split(np.ascontiguousarray(f[0:2].T), cuts)
    uid, yaw, speed, acc, length, width, kind = (np.split(f[j], cuts) for j in range(2, 9))
    agents = [AgentStates(uid[i].astype(np.int64), xy[i], yaw[i].copy(), speed[i].copy(), acc[i].copy(), length[i].copy(),
                          width[i].copy(), kind[i].astype(np.int8)) for i in range(n)]
    return times, progress, ego, agents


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
        d = {"n": i1 - i0, "num": pack_instants(log.times_s[i0:i1], log.progress_m[i0:i1], log.ego[i0:i1],
                                                log.agents[i0:i1]),
             "tls": log.tls[i0:i1], "pose_err": log.sumo_pose_error_m[self.n_err:],
             "frames": [frame_tuple(fr) for fr in log.frames[self.n_frames:]], "teleports": log.teleports,
             "sumo_collisions": log.sumo_collisions}
        self.n_inst, self.n_frames, self.n_err = i1, len(log.frames), len(log.sumo_pose_error_m)
        return head, d


def apply_delta(log: RolloutLog | None, head: dict | None, d: dict) -> RolloutLog:
    """The mirror log grown by one delta (a new one from `head` when given)."""
    if head is not None:
        log = RolloutLog(**head)
    times, progress, ego, agents = unpack_instants(d["num"], d["n"])
    log.times_s += times
    log.ego += ego
    log.progress_m += progress
    log.tls += d["tls"]
    log.sumo_pose_error_m += d["pose_err"]
    log.agents += agents
    log.frames += [FrameRecord(*fr) for fr in d["frames"]]
    log.teleports, log.sumo_collisions = d["teleports"], d["sumo_collisions"]
    return log


def pack_log(log: RolloutLog) -> tuple:
    """A finished log as one message (the expert reference's answer): its instants packed as a stream's one delta
    and every other field as it is. ~4x faster to pickle and unpickle than the log itself (601 instants: 0.06
    against 0.21 s), whose per-instant small arrays are what costs."""
    head, d = LogStream().delta(log)
    covered = set(head) | {"times_s", "ego", "agents", "tls", "progress_m", "sumo_pose_error_m", "frames", "teleports",
                           "sumo_collisions"}
    rest = {f.name: getattr(log, f.name) for f in dataclasses.fields(RolloutLog) if f.name not in covered}
    return head, d, rest


def unpack_log(packed: tuple) -> RolloutLog:
    """pack_log's log, field for field equal to the one packed."""
    head, d, rest = packed
    log = apply_delta(None, head, d)
    for k, v in rest.items():
        setattr(log, k, v)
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
