"""`Recorder`: writes a rollout to MCAP while it runs (an observer of cosim.rollout.run_rollout).

One file per `sim`: ZSTD-compressed chunks, one chunk per flush (every `flush_every_steps` steps,
1 s of simulated time by default), so a run killed at any moment leaves every flushed message
recoverable (`cosim replay --salvage`). The observer only notes the step; the messages of a second
are encoded at its flush, in one batch (cheaper than interleaving with SUMO: ~100 µs per step with
30 agents, 4-9 % of a rollout's wall time).

Channels (see cosim/recording/README.md for the full list):
  Foxglove (JSON, well-known schemas): /scene/road (road surface mesh), /scene/map (lane centre
  lines and borders, junction outlines), /scene/vehicles (ego + agents as oriented boxes),
  /scene/traffic_lights, /scene/plan (candidates + chosen plan), /scene/expert (the human
  reference's ego), /tf (world -> ego).
  cosim (JSON with bit-exact base64 arrays, cosim.recording.codec): /cosim/rollout (begin: route;
  end: end reason, counters), /cosim/ego and /cosim/agents (one block of instants per flush),
  /cosim/tls (on change), /cosim/frames, and the same under /cosim/expert/; /cosim/scores.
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
from cosim.runio import json_default
from cosim.recording import foxglove as fx
from cosim.vehicle import PACIFICA as _EGO

FORMAT_VERSION = 1
LIBRARY = f"cosim-recorder/{FORMAT_VERSION}"
ROLES = ("planner", "expert")


def topic(role: str, name: str) -> str:
    return f"/cosim/{name}" if role == "planner" else f"/cosim/{role}/{name}"


# cosim channel name -> (description, typed fields of "v") -- stored as the channels' JSON schemas
_COSIM_SCHEMAS = {
    "rollout": ("event begin: planner, seed, network, route_edges, route_edge_ids, start_lane, route_length_m, "
                "a.route_centerline (P,2); event end: end_reason, error, teleports, sumo_collisions, wall_s, "
                "n_instants, n_frames",
                {"event": "string", "planner": "string", "seed": "integer", "network": "string", "start_lane": "string",
                 "route_length_m": "number", "end_reason": "string", "teleports": "integer", "sumo_collisions": "integer",
                 "wall_s": "number", "n_instants": "integer", "n_frames": "integer"}),
    "ego": ("a block of instants per flush (every 0.1 s step is in one): v.i0 (first instant), v.n, v.tp / v.sc "
            "(teleports / SUMO collisions so far); a.e (n,13) float64: time_s, progress_m, the (11,) rear-axle state "
            "(cosim.control.StateIndex); a.pose_err: |SUMO ego - controller ego| of instants >= 1 when the planner drives",
            {"i0": "integer", "n": "integer", "tp": "integer", "sc": "integer"}),
    "agents": ("a block of instants per flush: v.i0, v.n; a.count (n,) agents per instant, then per agent a.uid, a.kind, "
               "a.f (.,7) float64: x, y, yaw_rad, speed_mps, accel_mps2, length_m, width_m (cosim.types.AgentStates; "
               "x, y: the box centre)", {"i0": "integer", "n": "integer"}),
    "tls": ("when the lights change: v.i (first instant of the state), v.tls (per-TLS SUMO state strings, "
            "MapData.tls_ids order)", {"i": "integer", "tls": {"type": "array", "items": {"type": "string"}}}),
    "references": ("once, after scoring: a.plans (F,8,3) float64, the PDM-Closed plan (world frame) of every "
                   "scored frame, the EP normaliser; re-scoring reuses it instead of re-planning", {"n": "integer"}),
    "frames": ("every planning frame: v.frame_id, prev_frame_id, step, time_s, command, progress_m, plan_dt_s; "
               "a.plan_poses (N,3) world frame (absent for the expert), a.candidates (M,N,3)",
               {"frame_id": "integer", "prev_frame_id": "integer", "step": "integer", "time_s": "number",
                "command": "integer", "progress_m": "number", "plan_dt_s": "number"}),
}
_SCORES_SCHEMA = {"title": "cosim.Scores", "description": "json: scores.json's text (exact, may hold NaN); "
                  "headline: EPDMS, PDMS and subscores (null where undefined)", "type": "object",
                  "properties": {"json": {"type": "string"}, "headline": {"type": "object", "properties": {
                      k: {"type": "number"} for k in ("epdms", "pdms", "nc", "dac", "ddc", "tlc", "ep", "ttc", "c", "lk", "hc", "ec")}}}}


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


def scores_json(scores: dict) -> bytes:
    """scores.json's content as recorded (compact; floats written with repr, so they round-trip)."""
    return json.dumps(scores, separators=(",", ":"), default=json_default).encode()


@dataclass
class _Role:
    name: str
    channels: dict
    begun: bool = False
    ended: bool = False
    n_instants: int = 0
    n_blocked: int = 0  # instants already written to /cosim/ego and /cosim/agents
    log: object = None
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
                 meta: dict | None = None, chunk_size: int = 4 << 20, compression: str = "zstd"):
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
        comp = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4, "none": CompressionType.NONE}[compression]
        self._w = Writer(self._f, chunk_size=chunk_size, compression=comp)
        self._w.start(profile="", library=LIBRARY)
        net = getattr(spec, "net", None) or m.path
        routes = getattr(spec, "routes", None)
        self._w.add_metadata("cosim.recording", {
            "format_version": str(FORMAT_VERSION), "writer": LIBRARY, "created_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "versions": json.dumps(_versions()), "platform": platform.platform()})
        routes = (routes,) if isinstance(routes, str) else tuple(routes or ())  # several: a SUMO config's route-files
        # the sha256 of each file's bytes as stored (a .net.xml.gz is hashed compressed)
        run = {"planner": planner_spec, "net": os.path.abspath(net), "net_sha256": sha256_file(net),
               "routes": ",".join(os.path.abspath(r) for r in routes), "argv": json.dumps(sys.argv)}
        if spec is not None:
            run.update(seed=str(spec.seed), seconds=repr(float(spec.seconds)), warmup_s=repr(float(spec.warmup_s)))
            for k in ("begin_s", "ego_id", "takeover_s"):
                if getattr(spec, k, None):
                    run[k] = str(getattr(spec, k))
            if getattr(spec, "additional", ()):
                run["additional"] = ",".join(os.path.abspath(f) for f in spec.additional)
        if routes and all(os.path.isfile(r) for r in routes):
            run["routes_sha256"] = ",".join(sha256_file(r) for r in routes)
        run.update({k: str(v) for k, v in (meta or {}).items()})
        self._w.add_metadata("cosim.run", run)
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._roles: dict[str, _Role] = {}
        self._glb: bytes | None = None
        self._glb_error: BaseException | None = None
        self._build_mesh()
        self._static_written = False
        self._lights = None
        self.flush()
        atexit.register(self.close)

    def _build_mesh(self) -> None:
        from cosim.recording.mesh import road_glb

        try:
            self._glb = road_glb(self.m)
        except Exception as e:  # noqa: BLE001 - reported when the mesh is written
            self._glb_error = e

    # ------------------------------------------------------------------------------------- plumbing
    def _channel(self, topic_: str, schema: str, kind: str) -> int:
        cid = self._channels.get(topic_)
        if cid is None:
            sid = self._schemas.get(schema)
            if sid is None:
                if kind == "foxglove":
                    data = fx.schema_bytes(schema)
                elif kind == "scores":
                    data = json.dumps(_SCORES_SCHEMA).encode()
                else:
                    desc, values = _COSIM_SCHEMAS[schema.split(".", 1)[1]]
                    data = json.dumps(codec.json_schema(schema, desc, values)).encode()
                sid = self._schemas[schema] = self._w.register_schema(schema, "jsonschema", data)
            cid = self._channels[topic_] = self._w.register_channel(topic_, "json", sid)
        return cid

    def _add(self, cid: int, t_ns: int, data: bytes) -> None:
        self._w.add_message(cid, t_ns, data, t_ns)
        self.n_messages += 1
        if t_ns > self.t_max_ns:
            self.t_max_ns = t_ns

    def flush(self) -> None:
        """Write the chunk in progress (compressed) and flush the file; what is flushed survives a kill."""
        t = time.perf_counter()
        self._write_blocks()
        self._w.flush()
        self.flush_points.append((self._f.tell(), self.n_messages))
        self.flush_s += time.perf_counter() - t

    def _write_blocks(self) -> None:
        for r in self._roles.values():
            self._drain(r)

    def _drain(self, r: "_Role") -> None:
        """Encode what the log gained since the last flush: per step the Foxglove scene, per frame the plan,
        and one block of instants. Done at flush time, in one go: a tight loop runs about twice as fast
        as the same work interleaved with SUMO's steps (caches stay warm)."""
        log = r.log
        if log is None or self.closed:
            return
        n = len(log.times_s)
        for i in range(r.n_instants, n):
            self._instant(r, log, i)
        r.n_instants = n
        for j in range(r.n_frames, len(log.frames)):
            self._frame(r, log.frames[j])
        r.n_frames = len(log.frames)
        self._write_block(r)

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
        if self._glb is not None:
            road = fx.entity(t_ns, "road", models=fx.model(self._glb))
            cid = self._channel("/scene/road", "foxglove.SceneUpdate", "foxglove")
            self._add(cid, t_ns, fx.scene_update(road))
        else:  # the recording stays useful without the road surface
            print(f"cosim: warning: no road mesh in the recording ({type(self._glb_error).__name__}: {self._glb_error})",
                  file=sys.stderr)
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
        """Observer: every flush_every_steps steps, write and flush what the log gained since the last flush."""
        r = self._role("planner")
        self._catch_up(r, log)
        if (step + 1) % self.flush_every_steps == 0:
            self.flush()

    def update(self, log, flush: bool = True) -> None:
        """Take what the log gained (the background recorder's child calls this once per flush)."""
        self._catch_up(self._role("planner"), log)
        if flush:
            self.flush()

    def _catch_up(self, r: _Role, log) -> None:
        if self.closed:
            return
        r.log = log
        if not r.begun:
            self._begin(r, log)

    def _begin(self, r: _Role, log) -> None:
        t_ns = _ns(log.times_s[0]) if log.times_s else 0
        if not self._static_written:
            self._write_static(t_ns)
        route = log.route
        v = {"event": "begin", "planner": log.planner, "seed": int(log.seed), "network": log.network,
             "route_edges": list(log.route_edges), "nominal_s": log.nominal_s}
        arrays = {}
        if route is not None:
            v.update(route_edge_ids=list(route.edge_ids), start_lane=self.m.lane_ids[route.lane_sequence[0]],
                     route_length_m=float(route.length_m))
            arrays["route_centerline"] = route.centerline.points
        self._add(r.channels["rollout"], t_ns, codec.encode(v, **arrays))
        r.begun = True

    def _instant(self, r: _Role, log, i: int) -> None:
        # per 0.1 s step (run in batches by _drain): ~60-100 µs with 30 agents, mostly Foxglove formatting
        t = log.times_s[i]
        t_ns = int(round(t * 1e9))
        ego = log.ego[i]
        c = r.channels
        a = log.agents[i]
        tls = tuple(log.tls[i])
        if tls != r.last_tls:  # lights change every few seconds: record the changes (the reader forward-fills)
            self._add(c["tls"], t_ns, codec.encode({"i": i, "tls": list(tls)}))
            r.last_tls = tls
        # Foxglove
        x, y, yaw = float(ego[0]), float(ego[1]), float(ego[2])
        d = _EGO.rear_axle_to_center_m
        box = fx.ego_cube(x + d * math.cos(yaw), y + d * math.sin(yaw), yaw, _EGO_BOX[r.name == "planner"])
        if r.name != "planner":
            self._add(c["fx_ego"], t_ns, fx.scene_update(fx.entity(t_ns, r.name, cubes=box)))
            return
        agent_cubes = fx.cubes(a.xy_m[:, 0], a.xy_m[:, 1], a.yaw_rad, a.length_m, a.width_m, a.kind)
        self._add(c["fx_vehicles"], t_ns, fx.vehicles_update(t_ns, box, agent_cubes))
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

    def _write_block(self, r: _Role) -> None:
        """The instants since the last block as one /cosim/ego and one /cosim/agents message (a block per flush:
        per-step messages would cost more than the rest of the recording)."""
        log, i0, i1 = r.log, r.n_blocked, r.n_instants
        if log is None or i1 <= i0:
            return
        t_ns = int(round(log.times_s[i0] * 1e9))
        e = np.empty((i1 - i0, 13))
        e[:, 0], e[:, 1], e[:, 2:] = log.times_s[i0:i1], log.progress_m[i0:i1], log.ego[i0:i1]
        pe = np.array(log.sumo_pose_error_m[max(i0, 1) - 1:i1 - 1], float)  # instant i >= 1 has error i - 1
        v = '{"i0":%d,"n":%d,"tp":%d,"sc":%d}' % (i0, i1 - i0, log.teleports, log.sumo_collisions)
        self._add(r.channels["ego"], t_ns, codec.encode_raw(v, [("e", e), ("pose_err", pe)]))
        A = log.agents[i0:i1]
        cat = np.concatenate
        f = np.empty((sum(len(a) for a in A), 7))
        f[:, 0:2] = cat([a.xy_m for a in A]).reshape(-1, 2)
        for k, name in enumerate(("yaw_rad", "speed_mps", "accel_mps2", "length_m", "width_m"), 2):
            f[:, k] = cat([getattr(a, name) for a in A])
        arrays = [("count", np.array([len(a) for a in A], np.int64)), ("uid", _le(cat([a.uid for a in A]))),
                  ("kind", _le(cat([a.kind for a in A]))), ("f", f)]
        self._add(r.channels["agents"], t_ns, codec.encode_raw('{"i0":%d,"n":%d}' % (i0, i1 - i0), arrays))
        r.n_blocked = i1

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
        self._drain(r)
        t_ns = _ns(log.times_s[-1]) if log.times_s else 0
        v = {"event": "end", "end_reason": log.end_reason, "error": log.error, "teleports": int(log.teleports),
             "sumo_collisions": int(log.sumo_collisions), "wall_s": float(log.wall_s),
             "n_instants": len(log.times_s), "n_frames": len(log.frames)}
        if getattr(log, "scenario", None):  # a scripted scenario: re-scoring judges the same situation
            v["scenario"] = json.loads(json.dumps(log.scenario, default=json_default))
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

    def add_references(self, plans) -> None:
        """The EP reference (PDM-Closed) plans the live scoring computed, (F, 8, 3): re-scoring reuses them."""
        if self.closed or plans is None or len(plans) == 0:
            return
        msg = codec.encode({"n": int(len(plans))}, plans=_le(np.asarray(plans, dtype=np.float64)))
        self._add(self._channel("/cosim/references", "cosim.references", "cosim"), self.t_max_ns, msg)

    def add_scores(self, scores: dict) -> None:
        if self.closed or scores is None:
            return
        text = scores_json(scores).decode()
        head = {k: (v if isinstance(v, (int, float)) and math.isfinite(v) else None)
                for k in _SCORES_SCHEMA["properties"]["headline"]["properties"] for v in [scores.get(k)]}
        msg = json.dumps({"json": text, "headline": head}, separators=(",", ":")).encode()
        self._add(self._channel("/cosim/scores", "cosim.Scores", "scores"), self.t_max_ns, msg)
        self.flush()

    def close(self, scores: dict | None = None) -> None:
        """Finish the file (summary, indexes). Idempotent."""
        if self.closed:
            return
        if scores is not None:
            self.add_scores(scores)
        self._write_blocks()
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


_EGO_BOX = {True: fx.box_template(_EGO.length_m, _EGO.width_m, _EGO.height_m, fx.EGO_RGBA),
            False: fx.box_template(_EGO.length_m, _EGO.width_m, _EGO.height_m, fx.EXPERT_RGBA)}


def _le(a) -> np.ndarray:
    a = np.asarray(a)
    return a if a.dtype.byteorder != ">" else a.astype(a.dtype.newbyteorder("<"))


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
