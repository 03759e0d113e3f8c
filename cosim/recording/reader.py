"""Read a recording back: metadata, the rollouts as RolloutLog objects (bit-exact), the recorded scores.

Every problem with the input file is an InputError with one line saying what is wrong and what to do.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field

import numpy as np

from cosim.errors import InputError
from cosim.recording import codec
from cosim.recording.writer import FORMAT_VERSION, ROLES, sha256_file, topic

MCAP_MAGIC = b"\x89MCAP0\r\n"


@dataclass
class RawRecording:
    """The records of an MCAP file, in file order."""

    header: object | None = None
    schemas: dict = field(default_factory=dict)  # id -> Schema
    channels: dict = field(default_factory=dict)  # id -> Channel
    messages: list = field(default_factory=list)  # Message records
    metadata: list = field(default_factory=list)  # Metadata records
    attachments: list = field(default_factory=list)
    footer: bool = False  # the file ended properly (its writer called finish())
    error: str | None = None  # why reading stopped early

    def by_topic(self) -> dict[str, list]:
        out: dict[str, list] = {}
        for msg in self.messages:
            ch = self.channels.get(msg.channel_id)
            if ch is not None:
                out.setdefault(ch.topic, []).append(msg)
        return out


def check_file(path: str) -> bool:
    """Raise InputError for a missing/empty/non-MCAP file; return True when it ends with a footer."""
    if not os.path.isfile(path):
        raise InputError(f"recording not found: {path}")
    size = os.path.getsize(path)
    if size == 0:
        raise InputError(f"{path} is empty: its run stopped before writing anything, so there is nothing to replay or salvage")
    with open(path, "rb") as f:
        head = f.read(8)
        if head != MCAP_MAGIC[:len(head)] or len(head) < 8:
            if head == MCAP_MAGIC[:len(head)]:
                return False  # a truncated magic: salvage will say nothing is left
            raise InputError(f"{path} is not an MCAP file (it does not start with the MCAP magic); "
                             "cosim replay reads the rollout.mcap that `cosim sim` writes")
        f.seek(max(0, size - 8))
        return size >= 16 and f.read(8) == MCAP_MAGIC


def read_raw(path: str, tolerant: bool = False) -> RawRecording:
    """All records of an MCAP file. tolerant: stop quietly at the first unreadable record (salvage)."""
    from mcap import records as R
    from mcap.stream_reader import StreamReader

    raw = RawRecording()
    with open(path, "rb") as f:
        try:
            for rec in StreamReader(f, record_size_limit=1 << 31).records:
                if isinstance(rec, R.Message):
                    raw.messages.append(rec)
                elif isinstance(rec, R.Channel):
                    raw.channels[rec.id] = rec
                elif isinstance(rec, R.Schema):
                    raw.schemas[rec.id] = rec
                elif isinstance(rec, R.Metadata):
                    raw.metadata.append(rec)
                elif isinstance(rec, R.Attachment):
                    raw.attachments.append(rec)
                elif isinstance(rec, R.Header):
                    raw.header = rec
                elif isinstance(rec, R.Footer):
                    raw.footer = True
        except Exception as e:  # noqa: BLE001 - mcap raises assorted errors on a cut file
            if not tolerant:
                raise InputError(f"{path} is damaged ({type(e).__name__}: {e}); recover its readable part with "
                                 f"`cosim replay {path} --salvage`") from None
            raw.error = f"{type(e).__name__}: {e}"
    return raw


@dataclass
class Recording:
    path: str
    meta: dict  # metadata name -> dict
    rollouts: dict  # role -> RolloutLog
    complete: dict  # role -> the rollout's end record was recorded
    scores: dict | None  # the scores recorded by the live run (scores.json)
    scores_text: bytes | None
    route_centerlines: dict  # role -> (P, 2) recorded centre line
    map: object | None = None  # MapData, when loaded
    n_messages: int = 0
    references: object | None = None  # (F, 8, 3) EP reference plans of the live scoring, if recorded

    @property
    def planner(self):
        return self.rollouts.get("planner")

    @property
    def expert(self):
        return self.rollouts.get("expert")

    @property
    def run(self) -> dict:
        return self.meta.get("cosim.run", {})


def _check_version(path: str, meta: dict) -> None:
    rec = meta.get("cosim.recording")
    if rec is None:
        raise InputError(f"{path} is an MCAP file but not a cosim recording (it has no cosim.recording metadata)")
    try:
        v = int(rec.get("format_version", ""))
    except ValueError:
        raise InputError(f"{path}: unreadable recording format version {rec.get('format_version')!r}") from None
    if v > FORMAT_VERSION:
        raise InputError(f"{path} uses recording format {v} (written by {rec.get('writer', 'a newer cosim')}); this cosim "
                         f"reads format {FORMAT_VERSION} and older: upgrade cosim to replay it")


def load_recording(path: str, net: str | None = None, with_map: bool = True, allow_incomplete: bool = False) -> Recording:
    """Read a cosim recording. with_map: load the network (recorded path or `net`) and rebuild the routes.

    allow_incomplete: accept a file without footer (reading stops at the first damaged record).
    """
    complete_file = check_file(path)
    if not complete_file and not allow_incomplete:
        raise InputError(f"{path} is truncated (its run did not finish writing it, e.g. it was killed); recover every "
                         f"flushed message with `cosim replay {path} --salvage`")
    raw = read_raw(path, tolerant=allow_incomplete)
    meta = {m.name: dict(m.metadata) for m in raw.metadata}
    _check_version(path, meta)
    topics = raw.by_topic()
    m = None
    if with_map:
        m = _load_net(path, meta.get("cosim.run", {}), net)
    rollouts, complete, centerlines = {}, {}, {}
    for role in ROLES:
        if topic(role, "rollout") not in topics:
            continue
        log, done, cl = _rebuild(path, role, topics, m)
        rollouts[role], complete[role], centerlines[role] = log, done, cl
    if "planner" not in rollouts:
        raise InputError(f"{path} holds no rollout (the run stopped before its first step); nothing to replay")
    scores = text = None
    if "/cosim/scores" in topics:
        try:
            text = json.loads(topics["/cosim/scores"][-1].data)["json"].encode()
            scores = json.loads(text)
        except (ValueError, KeyError, TypeError) as e:
            raise InputError(f"{path}: unreadable /cosim/scores message ({e})") from None
    refs = None
    if "/cosim/references" in topics:
        try:
            refs = codec.decode(topics["/cosim/references"][-1].data)[1]["plans"]
        except (ValueError, KeyError) as e:
            raise InputError(f"{path}: unreadable /cosim/references message ({e})") from None
    return Recording(path, meta, rollouts, complete, scores, text, centerlines, m, len(raw.messages), refs)


def _load_net(path: str, run: dict, net: str | None):
    from cosim.map import load_map

    recorded = run.get("net", "")
    want = run.get("net_sha256", "")
    candidates = [net] if net else [recorded, os.path.join(os.path.dirname(os.path.abspath(path)), os.path.basename(recorded))]
    for p in candidates:
        if p and os.path.isfile(p):
            if want and sha256_file(p) != want:
                raise InputError(f"the network {p} differs from the one {path} was recorded with (sha256 {want[:12]}…); "
                                 "pass --net with the original file")
            return load_map(p)
    where = net or recorded
    raise InputError(f"the network {where} that {path} was recorded with is missing; pass --net PATH to a copy "
                     f"(sha256 {want[:12]}…)")


def _rebuild(path: str, role: str, topics: dict, m):
    from cosim.map.route import build_route
    from cosim.rollout_log import FrameRecord, RolloutLog
    from cosim.types import AgentStates

    def decoded(name):
        try:
            return [codec.decode(msg.data) for msg in topics.get(topic(role, name), [])]
        except ValueError as e:
            raise InputError(f"{path}: {topic(role, name)}: {e}") from None

    ro = decoded("rollout")
    begin = next((v for v, _ in ro if v.get("event") == "begin"), None)
    end = next((v for v, _ in ro if v.get("event") == "end"), None)
    if begin is None:
        raise InputError(f"{path}: the {role} rollout has no begin record")
    cl = next((a.get("route_centerline") for v, a in ro if v.get("event") == "begin"), None)
    log = RolloutLog(begin["planner"], int(begin["seed"]), begin["network"], tuple(begin["route_edges"]),
                     nominal_s=begin.get("nominal_s"))
    n, last, pose_err = 0, None, []
    for (v, a), (va, g) in zip(decoded("ego"), decoded("agents")):
        if v["i0"] != n or va["i0"] != n or v["n"] != va["n"] or len(a["e"]) != v["n"] or len(g["count"]) != v["n"]:
            raise InputError(f"{path}: the {role} rollout's instant blocks are out of order or damaged")
        e, f, off = a["e"], g["f"], np.concatenate([[0], np.cumsum(g["count"])])
        for k in range(v["n"]):
            log.times_s.append(float(e[k, 0]))
            log.progress_m.append(float(e[k, 1]))
            log.ego.append(e[k, 2:].copy())
            s0, s1 = off[k], off[k + 1]
            log.agents.append(AgentStates(g["uid"][s0:s1].copy(), f[s0:s1, 0:2].copy(), f[s0:s1, 2].copy(),
                                          f[s0:s1, 3].copy(), f[s0:s1, 4].copy(), f[s0:s1, 5].copy(), f[s0:s1, 6].copy(),
                                          g["kind"][s0:s1].copy()))
        pose_err += a["pose_err"].tolist()
        n += v["n"]
        last = v
    changes = {v["i"]: tuple(v["tls"]) for v, _ in decoded("tls")}
    if n and 0 not in changes:
        raise InputError(f"{path}: the {role} rollout has no traffic-light record at its first instant")
    for i in range(n):
        log.tls.append(changes.get(i, log.tls[-1] if log.tls else ()))
    log.sumo_pose_error_m = pose_err
    if end is not None and n != end["n_instants"]:
        raise InputError(f"{path}: the {role} rollout has {n} complete instants of {end['n_instants']}; try --salvage")
    for v, a in decoded("frames"):
        if v["step"] >= n:
            continue
        log.frames.append(FrameRecord(v["frame_id"], v["prev_frame_id"], v["step"], v["time_s"], v["command"],
                                      v["progress_m"], a.get("plan_poses"), v["plan_dt_s"], a.get("candidates")))
    if end is not None:
        log.teleports, log.sumo_collisions = end["teleports"], end["sumo_collisions"]
        log.end_reason, log.error, log.wall_s = end["end_reason"], end["error"], end["wall_s"]
        log.scenario = end.get("scenario")
    else:
        if last is not None:
            log.teleports, log.sumo_collisions = last["tp"], last["sc"]
        log.end_reason = "recording incomplete (salvaged)"
    if m is not None and "route_edge_ids" in begin:
        start = m.lane_index.get(begin["start_lane"])
        log.route = build_route(m, list(begin["route_edge_ids"]), start)
        if cl is not None and not np.array_equal(log.route.centerline.points, cl):
            raise InputError(f"{path}: the {role} route rebuilt from the network differs from the recorded one "
                             "(was the network regenerated?)")
    return log, end is not None, cl
