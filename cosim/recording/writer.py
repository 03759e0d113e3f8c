"""`Recorder`: writes a rollout to MCAP while it runs (an observer of cosim.rollout.run_rollout).

One file per `sim`: ZSTD-compressed chunks, one chunk per flush (every `flush_every_steps` steps,
1 s of simulated time by default), so a run killed at any moment leaves every flushed message
recoverable (`cosim replay --salvage`).

Channels (see cosim/recording/README.md for the full list):
  Foxglove (JSON, well-known schemas): /scene/road (road surface mesh), /scene/map (lane centre
  lines and borders, junction outlines), /scene/vehicles (ego + agents as oriented boxes),
  /scene/traffic_lights, /scene/plan (candidates + chosen plan), /scene/expert (the human
  reference's ego), /tf (world -> ego).
  cosim (bit-exact arrays, cosim.recording.codec): /cosim/rollout (begin: route; end: end reason,
  counters), /cosim/ego, /cosim/agents, /cosim/tls, /cosim/frames, and the same under /cosim/expert/;
  /cosim/scores (JSON, scores.json's content).
Metadata records: cosim.recording (format version, versions), cosim.run (planner, seed, net and its
sha256, routes, durations), cosim.config (config.json).
"""

from __future__ import annotations

import atexit
import math
import hashlib
import json
import os
import platform
import sys
import time
from dataclasses import dataclass

import numpy as np
from mcap.writer import CompressionType, Writer

from cosim.recording import codec
from cosim.recording import foxglove as fx
from cosim.vehicle import PACIFICA as _EGO

FORMAT_VERSION = 1
LIBRARY = f"cosim-recorder/{FORMAT_VERSION}"
ROLES = ("planner", "expert")


def topic(role: str, name: str) -> str:
    return f"/cosim/{name}" if role == "planner" else f"/cosim/{role}/{name}"


# cosim channel name -> schema description (stored as the schema's data; documentation for readers)
_COSIM_SCHEMAS = {
    "rollout": {"v": "event begin: planner, seed, network, route_edges, route_edge_ids, start_lane, route_length_m; "
                     "event end: end_reason, error, teleports, sumo_collisions, wall_s, n_instants, n_frames",
                "a": "route_centerline (P,2) f8 (begin only)"},
    "ego": {"v": "i (instant), tp (teleports so far), sc (SUMO collisions so far)",
            "a": "t [time_s, progress_m] f8; state (11,) f8 rear-axle state (cosim.control.StateIndex); "
                 "pose_err (0|1,) f8 |SUMO ego - controller ego|"},
    "agents": {"v": "i", "a": "uid, xy (N,2), yaw_rad, speed_mps, accel_mps2, length_m, width_m, kind (cosim.types.AgentStates)"},
    "tls": {"v": "i (first instant of this state), tls (per-TLS SUMO state strings, MapData.tls_ids order); "
                 "written when the state changes", "a": ""},
    "frames": {"v": "frame_id, prev_frame_id, step, time_s, command, progress_m, plan_dt_s",
               "a": "plan_poses (N,3) f8 world frame (absent for the expert); candidates (M,N,3)"},
}


def sha256_file(path: str) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _versions() -> dict:
    from importlib import metadata

    out = {"python": platform.python_version()}
    for p in ("sumo-cosim", "eclipse-sumo", "libsumo", "mcap", "numpy"):
        try:
            out[p] = metadata.version(p)
        except metadata.PackageNotFoundError:
            pass
    return out


def _json_default(o):
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(type(o))


def scores_json(scores: dict) -> bytes:
    """scores.json's content as recorded (compact; floats written with repr, so they round-trip)."""
    return json.dumps(scores, separators=(",", ":"), default=_json_default).encode()


@dataclass
class _Role:
    name: str
    channels: dict
    begun: bool = False
    ended: bool = False
    n_instants: int = 0
    n_frames: int = 0
    last_tls: tuple | None = None
    last_fx_tls: tuple | None = None


class Recorder:
    """Record a rollout: pass it to run_scenario/run_rollout as an observer, then call
    end_rollout(log), optionally add_expert(expert_log) and add_scores(scores), and close().

    Without close() (a crash, a kill) the file has no summary section: `cosim replay --salvage`
    rebuilds a valid file from every flushed chunk. close() also runs at interpreter exit.
    """

    def __init__(self, path: str, m, spec=None, planner_spec: str = "", *, flush_every_steps: int = 10,
                 meta: dict | None = None, chunk_size: int = 4 << 20):
        from cosim.recording.mesh import road_glb

        self.path = path
        self.m = m
        self.flush_every_steps = max(1, int(flush_every_steps))
        self.flush_points: list[tuple[int, int]] = []  # (file bytes, messages) after each flush
        self.n_messages = 0
        self.t_max_ns = 0
        self.flush_s = 0.0
        self.closed = False
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        self._f = open(path, "wb")
        self._w = Writer(self._f, chunk_size=chunk_size, compression=CompressionType.ZSTD)
        self._w.start(profile="", library=LIBRARY)
        net = getattr(spec, "net", None) or m.path
        routes = getattr(spec, "routes", None)
        self._w.add_metadata("cosim.recording", {
            "format_version": str(FORMAT_VERSION), "writer": LIBRARY, "created_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "versions": json.dumps(_versions()), "platform": platform.platform()})
        run = {"planner": planner_spec, "net": os.path.abspath(net), "net_sha256": sha256_file(net),
               "routes": os.path.abspath(routes) if routes else "", "argv": json.dumps(sys.argv)}
        if spec is not None:
            run.update(seed=str(spec.seed), seconds=repr(float(spec.seconds)), warmup_s=repr(float(spec.warmup_s)))
        if routes and os.path.isfile(routes):
            run["routes_sha256"] = sha256_file(routes)
        run.update({k: str(v) for k, v in (meta or {}).items()})
        self._w.add_metadata("cosim.run", run)
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._roles: dict[str, _Role] = {}
        self._glb = road_glb(m)
        self._static_written = False
        self._lights = None
        self.flush()
        atexit.register(self.close)

    # ------------------------------------------------------------------------------------- plumbing
    def _channel(self, topic_: str, schema: str, kind: str) -> int:
        cid = self._channels.get(topic_)
        if cid is None:
            sid = self._schemas.get(schema)
            if sid is None:
                if kind == "foxglove":
                    sid = self._w.register_schema(schema, fx.SCHEMA_ENCODING, fx.schema_bytes(schema))
                elif kind == "json":
                    sid = self._w.register_schema(schema, "jsonschema", json.dumps({"title": schema, "type": "object"}).encode())
                else:
                    desc = _COSIM_SCHEMAS[schema.split(".", 1)[1]]
                    sid = self._w.register_schema(schema, codec.ENCODING, json.dumps(desc).encode())
                self._schemas[schema] = sid
            enc = codec.ENCODING if kind == "cosim" else "json"
            cid = self._channels[topic_] = self._w.register_channel(topic_, enc, sid)
        return cid

    def _add(self, cid: int, t_ns: int, data: bytes) -> None:
        self._w.add_message(cid, t_ns, data, t_ns)
        self.n_messages += 1
        if t_ns > self.t_max_ns:
            self.t_max_ns = t_ns

    def flush(self) -> None:
        """Write the chunk in progress (compressed) and flush the file; what is flushed survives a kill."""
        t = time.perf_counter()
        self._w.flush()
        self.flush_points.append((self._f.tell(), self.n_messages))
        self.flush_s += time.perf_counter() - t

    def _role(self, name: str) -> _Role:
        r = self._roles.get(name)
        if r is None:
            c = {k: self._channel(topic(name, k), f"cosim.{k}", "cosim") for k in _COSIM_SCHEMAS}
            if name == "planner":
                for k in ("vehicles", "traffic_lights", "plan"):
                    c["fx_" + k] = self._channel(f"/scene/{k}", "foxglove.SceneUpdate", "foxglove")
                c["fx_tf"] = self._channel("/tf", "foxglove.FrameTransform", "foxglove")
            else:
                c["fx_ego"] = self._channel(f"/scene/{name}", "foxglove.SceneUpdate", "foxglove")
            r = self._roles[name] = _Role(name, c)
        return r

    # --------------------------------------------------------------------------------- static scene
    def _write_static(self, t_ns: int) -> None:
        m = self.m
        road = fx.entity(t_ns, "road", models=fx.model(self._glb))
        cid = self._channel("/scene/road", "foxglove.SceneUpdate", "foxglove")
        self._add(cid, t_ns, fx.scene_update(road))
        seg = []  # lane centre lines and borders as LINE_LISTs (one primitive each)
        for conn in (False, True):
            idx = np.flatnonzero(m.lane_is_connector == conn)
            if len(idx):
                seg.append(_segments([m.lane_centers[i].points for i in idx], 0.03))
        borders = [b for i in np.flatnonzero(~m.lane_is_connector) for b in _borders(m.lane_polygons[i])]
        lines = [fx.line(seg[0], (0.95, 0.85, 0.35, 0.9), 0.12, fx.LINE_LIST) if len(seg) else "",
                 fx.line(seg[1], (0.85, 0.75, 0.35, 0.5), 0.08, fx.LINE_LIST) if len(seg) > 1 else "",
                 fx.line(_segments(borders, 0.03), (0.95, 0.95, 0.95, 0.9), 0.15, fx.LINE_LIST) if borders else ""]
        for poly in m.junction_polygons:
            lines.append(fx.line(np.column_stack([poly, np.full(len(poly), 0.02)]), (0.7, 0.7, 0.75, 0.8), 0.1, fx.LINE_LOOP))
        ent = fx.entity(t_ns, "lanes", lines=",".join(x for x in lines if x),
                        metadata={"lanes": m.num_lanes, "junctions": len(m.junction_polygons), "net": os.path.basename(m.path)})
        self._add(self._channel("/scene/map", "foxglove.SceneUpdate", "foxglove"), t_ns, fx.scene_update(ent))
        self._static_written = True

    def _tl_bars(self):
        """Per signalised connector: a stop bar across its start (2 points) -> (K, 2, 3) and lane ids."""
        m = self.m
        idx = np.flatnonzero(m.lane_tls >= 0)
        bars = []
        for i in idx:
            p = m.lane_centers[i].points
            d = p[1] - p[0]
            d = d / max(np.linalg.norm(d), 1e-9)
            n = np.array([-d[1], d[0]]) * m.lane_width_m[i] * 0.45
            bars.append([[*(p[0] - n), 0.05], [*(p[0] + n), 0.05]])
        return idx, np.array(bars, float).reshape(-1, 2, 3)

    # ------------------------------------------------------------------------------------ per step
    def __call__(self, log, step: int) -> None:
        """Observer: write the instants and frames the log gained since the last call."""
        r = self._role("planner")
        self._catch_up(r, log)
        if (step + 1) % self.flush_every_steps == 0:
            self.flush()

    def _catch_up(self, r: _Role, log) -> None:
        if self.closed:
            return
        if not r.begun:
            self._begin(r, log)
        for i in range(r.n_instants, len(log.times_s)):
            self._instant(r, log, i)
        r.n_instants = len(log.times_s)
        for j in range(r.n_frames, len(log.frames)):
            self._frame(r, log.frames[j])
        r.n_frames = len(log.frames)

    def _begin(self, r: _Role, log) -> None:
        t_ns = _ns(log.times_s[0]) if log.times_s else 0
        if not self._static_written:
            self._write_static(t_ns)
        route = log.route
        v = {"event": "begin", "planner": log.planner, "seed": int(log.seed), "network": log.network,
             "route_edges": list(log.route_edges)}
        arrays = {}
        if route is not None:
            v.update(route_edge_ids=list(route.edge_ids), start_lane=self.m.lane_ids[route.lane_sequence[0]],
                     route_length_m=float(route.length_m))
            arrays["route_centerline"] = route.centerline.points
        self._add(r.channels["rollout"], t_ns, codec.encode(v, **arrays))
        r.begun = True

    def _instant(self, r: _Role, log, i: int) -> None:
        # the hot path (every 0.1 s step): ~100 µs with 30 agents, most of it Foxglove string formatting
        t = log.times_s[i]
        t_ns = int(round(t * 1e9))
        ego = log.ego[i]
        pe = log.sumo_pose_error_m
        c = r.channels
        self._add(c["ego"], t_ns, codec.encode({"i": i, "tp": int(log.teleports), "sc": int(log.sumo_collisions)},
                                              t=np.array([t, log.progress_m[i]], float), state=ego,
                                              pose_err=np.array(pe[i - 1:i] if 1 <= i <= len(pe) else (), float)))
        a = log.agents[i]
        self._add(c["agents"], t_ns, codec.encode({"i": i}, uid=a.uid, xy=a.xy_m, yaw_rad=a.yaw_rad, speed_mps=a.speed_mps,
                                                 accel_mps2=a.accel_mps2, length_m=a.length_m, width_m=a.width_m, kind=a.kind))
        tls = tuple(log.tls[i])
        if tls != r.last_tls:  # lights change every few seconds: record the changes (the reader forward-fills)
            self._add(c["tls"], t_ns, codec.encode({"i": i, "tls": list(tls)}))
            r.last_tls = tls
        # Foxglove
        x, y, yaw = float(ego[0]), float(ego[1]), float(ego[2])
        d = _EGO.rear_axle_to_center_m
        ego_cube = fx.cube(x + d * math.cos(yaw), y + d * math.sin(yaw), yaw, _EGO.length_m, _EGO.width_m, _EGO.height_m,
                           fx.EGO_RGBA if r.name == "planner" else fx.EXPERT_RGBA)
        if r.name != "planner":
            self._add(c["fx_ego"], t_ns, fx.scene_update(fx.entity(t_ns, r.name, cubes=ego_cube)))
            return
        agent_cubes = fx.cubes(a.xy_m[:, 0], a.xy_m[:, 1], a.yaw_rad, a.length_m, a.width_m, a.kind)
        self._add(c["fx_vehicles"], t_ns, fx.scene_update(fx.entity(t_ns, "ego", cubes=ego_cube),
                                                          fx.entity(t_ns, "agents", cubes=agent_cubes)))
        self._add(c["fx_tf"], t_ns, fx.frame_transform(t_ns, x, y, yaw))
        if tls != r.last_fx_tls and len(self.m.tls_ids):
            if self._lights is None:
                from cosim.observation import LaneLights

                self._lights = (LaneLights(self.m), *self._tl_bars())
            lights, lanes, bars = self._lights
            st = lights.lane_states(tls)[lanes]
            cols = np.repeat(np.array([fx.TL_RGBA[int(s)] for s in st]).reshape(-1, 4), 2, axis=0)
            body = fx.line(bars.reshape(-1, 3), (1, 1, 1, 1), 0.5, fx.LINE_LIST, colors=cols) if len(bars) else ""
            self._add(c["fx_traffic_lights"], t_ns, fx.scene_update(fx.entity(t_ns, "traffic_lights", lines=body)))
            r.last_fx_tls = tls

    def _frame(self, r: _Role, f) -> None:
        t_ns = _ns(f.time_s)
        v = {"frame_id": int(f.frame_id), "prev_frame_id": int(f.prev_frame_id), "step": int(f.step),
             "time_s": float(f.time_s), "command": int(f.command), "progress_m": float(f.progress_m),
             "plan_dt_s": float(f.plan_dt_s)}
        self._add(r.channels["frames"], t_ns, codec.encode(v, plan_poses=f.plan_poses, candidates=f.candidates))
        if r.name == "planner" and f.plan_poses is not None:
            lines = []
            if f.candidates is not None:
                lines += [fx.line(np.column_stack([c[:, :2], np.full(len(c), 0.1)]), fx.CANDIDATE_RGBA, 0.15)
                          for c in np.asarray(f.candidates)]
            p = np.asarray(f.plan_poses)
            lines.append(fx.line(np.column_stack([p[:, :2], np.full(len(p), 0.15)]), fx.PLAN_RGBA, 0.35))
            ent = fx.entity(t_ns, "plan", lines=",".join(lines), metadata={"frame_id": f.frame_id, "command": int(f.command)})
            self._add(r.channels["fx_plan"], t_ns, fx.scene_update(ent))

    def _end(self, r: _Role, log) -> None:
        t_ns = _ns(log.times_s[-1]) if log.times_s else 0
        v = {"event": "end", "end_reason": log.end_reason, "error": log.error, "teleports": int(log.teleports),
             "sumo_collisions": int(log.sumo_collisions), "wall_s": float(log.wall_s),
             "n_instants": len(log.times_s), "n_frames": len(log.frames)}
        self._add(r.channels["rollout"], t_ns, codec.encode(v))
        r.ended = True

    # --------------------------------------------------------------------------------- public API
    def end_rollout(self, log, config_path: str | None = None) -> None:
        """After run_rollout returns: write what the last steps added, the end record, the config; flush."""
        if self.closed:
            return
        r = self._role("planner")
        self._catch_up(r, log)
        self._end(r, log)
        if config_path and os.path.isfile(config_path):
            with open(config_path) as f:
                self.add_metadata("cosim.config", {"json": f.read()})
        self.flush()

    def write_rollout(self, log, role: str) -> None:
        """Write a finished rollout in one go (the expert reference)."""
        if self.closed:
            return
        r = self._role(role)
        self._catch_up(r, log)
        self._end(r, log)
        self.flush()

    def add_expert(self, log) -> None:
        self.write_rollout(log, "expert")

    def add_metadata(self, name: str, data: dict) -> None:
        self._w.add_metadata(name, {k: str(v) for k, v in data.items()})

    def add_scores(self, scores: dict) -> None:
        if self.closed or scores is None:
            return
        self._add(self._channel("/cosim/scores", "cosim.Scores", "json"), self.t_max_ns, scores_json(scores))
        self.flush()

    def close(self, scores: dict | None = None) -> None:
        """Finish the file (summary, indexes). Idempotent."""
        if self.closed:
            return
        if scores is not None:
            self.add_scores(scores)
        self.closed = True
        try:
            self._w.finish()
        finally:
            self._f.close()
            atexit.unregister(self.close)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _ns(t_s: float) -> int:
    return int(round(float(t_s) * 1e9))


def _segments(polylines, z: float) -> np.ndarray:
    """Polylines -> (2K, 3) LINE_LIST points."""
    segs = []
    for p in polylines:
        p = np.asarray(p, float)
        if len(p) >= 2:
            segs.append(np.stack([p[:-1], p[1:]], 1).reshape(-1, 2))
    if not segs:
        return np.zeros((0, 3))
    s = np.vstack(segs)
    return np.column_stack([s, np.full(len(s), z)])


def _borders(ring: np.ndarray) -> list[np.ndarray]:
    """A lane polygon (right border, then left reversed) -> its two border polylines."""
    n = len(ring) // 2
    return [ring[:n], ring[n:][::-1]] if n >= 2 else []
