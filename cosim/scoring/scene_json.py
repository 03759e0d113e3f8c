"""Self-contained JSON scene format for ``cosim score-plan`` (documented in docs/score-plan.md).

:func:`load_scene_file` / :func:`parse_scene` validate a scene and raise
:class:`cosim.errors.InputError` with one line naming the offending field;
:func:`main_score_plan` loads a file and returns :func:`cosim.scoring.scorer.score_plan`'s dict.
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from cosim.control.state import N_STATE
from cosim.control.state import StateIndex as S
from cosim.errors import InputError
from cosim.scoring.config import ScorerConfig
from cosim.scoring.scene import MapLayer, ScoringAgents, ScoringMap, ScoringScene
from cosim.scoring.scorer import Plan, PreviousFrame, score_plan
from cosim.vehicle import wrap_angle

__all__ = ["AGENT_TYPES", "FORMAT", "STATIC_TYPES", "SceneInputs", "load_scene_file", "main_score_plan", "parse_scene"]

FORMAT = "cosim-score-scene/1"
AGENT_TYPES = ("vehicle", "pedestrian", "bicycle")
STATIC_TYPES = ("traffic_cone", "barrier", "czone_sign", "generic_object")
TOP_LEVEL_FIELDS = (
    "format",
    "description",
    "config",
    "map",
    "ego",
    "agents",
    "red_lights",
    "plan",
    "reference_plan",
    "human_plan",
    "previous",
    "history",
)


@dataclass(frozen=True, eq=False)
class SceneInputs:
    """Everything :func:`score_plan` needs, parsed from one JSON scene."""

    scene: ScoringScene
    ego_state: np.ndarray
    plan: Plan
    reference: Plan
    human: Plan | None
    previous: PreviousFrame | None
    history: np.ndarray | None
    cfg: ScorerConfig


class _Ctx:
    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, path: str, msg: str) -> InputError:
        return InputError(f"{self.source}: {path}: {msg}")

    def obj(self, v: Any, path: str) -> dict:
        if not isinstance(v, dict):
            raise self.fail(path, f"expected an object, got {type(v).__name__}")
        return v

    def lst(self, v: Any, path: str, min_len: int = 0) -> list:
        if not isinstance(v, list):
            raise self.fail(path, f"expected a list, got {type(v).__name__}")
        if len(v) < min_len:
            raise self.fail(path, f"expected at least {min_len} entries, got {len(v)}")
        return v

    def num(self, v: Any, path: str, positive: bool = False) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise self.fail(path, f"expected a finite number, got {v!r}")
        if positive and not v > 0:
            raise self.fail(path, f"expected a number > 0, got {v!r}")
        return float(v)

    def rows(self, v: Any, path: str, width: int, min_len: int) -> np.ndarray:
        rows = self.lst(v, path, min_len)
        out = np.empty((len(rows), width))
        for i, r in enumerate(rows):
            r = self.lst(r, f"{path}[{i}]")
            if len(r) != width:
                raise self.fail(f"{path}[{i}]", f"expected {width} numbers, got {len(r)}")
            out[i] = [self.num(x, f"{path}[{i}][{j}]") for j, x in enumerate(r)]
        return out

    def keys(self, d: dict, allowed: tuple[str, ...], path: str) -> None:
        for k in d:
            if k not in allowed:
                raise self.fail(path, f"unknown field {k!r} (expected one of {list(allowed)})")

    def get(self, d: dict, key: str, path: str) -> Any:
        if key not in d:
            raise self.fail(path, f"missing required field {key!r}")
        return d[key]


def _ego_state(c: _Ctx, v: Any, path: str) -> np.ndarray:
    d = c.obj(v, path)
    c.keys(d, ("x", "y", "heading", "speed", "accel", "accel_lat"), path)
    st = np.zeros(N_STATE)
    st[S.X] = c.num(c.get(d, "x", path), f"{path}.x")
    st[S.Y] = c.num(c.get(d, "y", path), f"{path}.y")
    st[S.HEADING] = c.num(c.get(d, "heading", path), f"{path}.heading")
    st[S.VELOCITY_X] = c.num(c.get(d, "speed", path), f"{path}.speed")
    st[S.ACCELERATION_X] = c.num(d.get("accel", 0.0), f"{path}.accel")
    st[S.ACCELERATION_Y] = c.num(d.get("accel_lat", 0.0), f"{path}.accel_lat")
    return st


def _plan(c: _Ctx, v: Any, path: str, ego: np.ndarray) -> Plan:
    d = c.obj(v, path)
    c.keys(d, ("dt", "poses", "frame"), path)
    dt = c.num(c.get(d, "dt", path), f"{path}.dt", positive=True)
    poses = c.rows(c.get(d, "poses", path), f"{path}.poses", 3, 1)
    frame = d.get("frame", "world")
    if frame == "ego":  # relative to the ego rear axle at t = 0 (x forward, y left)
        cs, sn = math.cos(ego[S.HEADING]), math.sin(ego[S.HEADING])
        x = ego[S.X] + cs * poses[:, 0] - sn * poses[:, 1]
        y = ego[S.Y] + sn * poses[:, 0] + cs * poses[:, 1]
        poses = np.stack([x, y, wrap_angle(poses[:, 2] + ego[S.HEADING])], axis=1)
    elif frame != "world":
        raise c.fail(f"{path}.frame", f"expected 'world' or 'ego', got {frame!r}")
    return Plan(poses=poses, dt_s=dt)


def _map(c: _Ctx, v: Any) -> ScoringMap:
    d = c.obj(v, "map")
    c.keys(d, ("polygons", "route_lane_ids", "centerline"), "map")
    polys, types, ids = [], [], []
    for i, p in enumerate(c.lst(c.get(d, "polygons", "map"), "map.polygons")):
        path = f"map.polygons[{i}]"
        p = c.obj(p, path)
        c.keys(p, ("id", "type", "points"), path)
        t = c.get(p, "type", path)
        if not isinstance(t, str) or t.upper() not in MapLayer.__members__:
            raise c.fail(f"{path}.type", f"expected one of {list(MapLayer.__members__)}, got {t!r}")
        pid = c.get(p, "id", path)
        if not isinstance(pid, str):
            raise c.fail(f"{path}.id", f"expected a string, got {pid!r}")
        polys.append(c.rows(c.get(p, "points", path), f"{path}.points", 2, 3))
        types.append(t.upper())
        ids.append(pid)
    route = c.lst(d.get("route_lane_ids", []), "map.route_lane_ids")
    if not all(isinstance(r, str) for r in route):
        raise c.fail("map.route_lane_ids", "expected a list of strings")
    centerline = c.rows(c.get(d, "centerline", "map"), "map.centerline", 2, 2)
    if np.linalg.norm(np.diff(centerline, axis=0), axis=1).sum() <= 0:
        raise c.fail("map.centerline", "has zero length")
    return ScoringMap.build(polys, types, ids, route, centerline)


def _agents(c: _Ctx, v: Any, n_frames_min: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, list[str]]:
    items = c.lst(v, "agents")
    n_frames = None
    boxes, valid, speed, is_agent, ids = [], [], [], [], []
    for i, a in enumerate(items):
        path = f"agents[{i}]"
        a = c.obj(a, path)
        c.keys(a, ("id", "type", "length", "width", "frames"), path)
        aid = a.get("id", str(i))
        typ = c.get(a, "type", path)
        if typ not in AGENT_TYPES + STATIC_TYPES:
            raise c.fail(f"{path}.type", f"expected one of {list(AGENT_TYPES + STATIC_TYPES)}, got {typ!r}")
        length = c.num(c.get(a, "length", path), f"{path}.length", positive=True)
        width = c.num(c.get(a, "width", path), f"{path}.width", positive=True)
        frames = c.lst(c.get(a, "frames", path), f"{path}.frames", n_frames_min)
        if n_frames is None:
            n_frames = len(frames)
        elif len(frames) != n_frames:
            raise c.fail(f"{path}.frames", f"expected {n_frames} frames like agents[0], got {len(frames)}")
        bx = np.full((len(frames), 5), np.nan)
        ok = np.zeros(len(frames), bool)
        sp = np.zeros(len(frames))
        for t, f in enumerate(frames):
            if f is None:
                continue
            fp = f"{path}.frames[{t}]"
            f = c.lst(f, fp)
            if len(f) != 4:
                raise c.fail(fp, f"expected [x, y, heading, speed] or null, got {len(f)} values")
            x, y, h, s = (c.num(q, fp) for q in f)
            bx[t] = (x, y, h, length, width)
            ok[t], sp[t] = True, s
        boxes.append(bx)
        valid.append(ok)
        speed.append(sp)
        is_agent.append(typ in AGENT_TYPES)
        ids.append(str(aid))
    if n_frames is None:
        t = n_frames_min
        return np.zeros((t, 0, 5)), np.zeros((t, 0), bool), np.zeros((t, 0)), np.zeros(0, bool), []
    return np.stack(boxes, 1), np.stack(valid, 1), np.stack(speed, 1), np.array(is_agent), ids


def _cfg(c: _Ctx, v: Any) -> ScorerConfig:
    d = c.obj(v, "config")
    names = {f.name: f for f in dataclasses.fields(ScorerConfig)}
    kw = {}
    for k, val in d.items():
        if k not in names:
            raise c.fail(f"config.{k}", "unknown scorer setting")
        default = getattr(ScorerConfig(), k)
        if isinstance(default, str):
            if not isinstance(val, str):
                raise c.fail(f"config.{k}", f"expected a string, got {val!r}")
            kw[k] = val
        elif isinstance(default, bool):
            if not isinstance(val, bool):
                raise c.fail(f"config.{k}", f"expected true/false, got {val!r}")
            kw[k] = val
        elif isinstance(default, int):
            if isinstance(val, bool) or not isinstance(val, int):
                raise c.fail(f"config.{k}", f"expected an integer, got {val!r}")
            kw[k] = val
        else:
            kw[k] = c.num(val, f"config.{k}")
    try:
        return ScorerConfig(**kw)
    except ValueError as e:
        raise c.fail("config", str(e)) from None


def parse_scene(data: Any, source: str = "<scene>") -> SceneInputs:
    """Validate a decoded JSON scene and build the scorer inputs (raises :class:`InputError`)."""
    c = _Ctx(source)
    d = c.obj(data, "scene")
    c.keys(d, TOP_LEVEL_FIELDS, "scene")
    fmt = d.get("format", FORMAT)
    if fmt != FORMAT:
        raise c.fail("format", f"expected {FORMAT!r}, got {fmt!r}")
    cfg = _cfg(c, d.get("config", {}))
    n_min = cfg.n_samples
    smap = _map(c, c.get(d, "map", "scene"))
    boxes, valid, speed, is_agent, ids = _agents(c, d.get("agents", []), n_min)
    red_frames = c.lst(d.get("red_lights", [[]] * n_min), "red_lights", n_min)
    for t, ids_t in enumerate(red_frames):
        if not isinstance(ids_t, list) or not all(isinstance(i, str) for i in ids_t):
            raise c.fail(f"red_lights[{t}]", "expected a list of lane ids")
    try:
        red = smap.red_light_mask(red_frames)
    except KeyError as e:
        msg = f"lane id {e.args[0]!r} is not a LANE or LANE_CONNECTOR polygon of the map"
        raise c.fail("red_lights", msg) from None
    agents = ScoringAgents.build(boxes, valid, speed, is_agent, red, ids)
    scene = ScoringScene(smap, agents)

    ego = _ego_state(c, c.get(d, "ego", "scene"), "ego")
    plan = _plan(c, c.get(d, "plan", "scene"), "plan", ego)
    reference = _plan(c, c.get(d, "reference_plan", "scene"), "reference_plan", ego)
    human = _plan(c, d["human_plan"], "human_plan", ego) if d.get("human_plan") is not None else None
    previous = None
    if d.get("previous") is not None:
        p = c.obj(d["previous"], "previous")
        c.keys(p, ("offset_s", "ego", "plan"), "previous")
        offset = c.num(p.get("offset_s", 0.5), "previous.offset_s", positive=True)
        if not offset < cfg.ec_max_frame_offset_s:
            raise c.fail("previous.offset_s", f"must be < {cfg.ec_max_frame_offset_s} s, got {offset}")
        prev_ego = _ego_state(c, c.get(p, "ego", "previous"), "previous.ego")
        previous = PreviousFrame(prev_ego, _plan(c, c.get(p, "plan", "previous"), "previous.plan", prev_ego), offset)
    history = None
    if d.get("history") is not None:
        rows = c.lst(d["history"], "history", 1)
        history = np.stack([_ego_state(c, r, f"history[{i}]") for i, r in enumerate(rows)])
    return SceneInputs(scene, ego, plan, reference, human, previous, history, cfg)


def load_scene_file(path: str | Path) -> SceneInputs:
    """Read and validate a JSON scene file (raises :class:`InputError`)."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as e:
        raise InputError(f"{p}: cannot read scene: {e.strerror or e}") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as e:
        raise InputError(f"{p}: invalid JSON at line {e.lineno} column {e.colno}: {e.msg}") from None
    return parse_scene(data, str(p))


def main_score_plan(scene_path: str | Path) -> dict:
    """``cosim score-plan --scene SCENE.json``: load, simulate, score; JSON-able result dict."""
    inp = load_scene_file(scene_path)
    out = score_plan(
        inp.scene,
        inp.ego_state,
        inp.plan,
        inp.reference,
        human=inp.human,
        previous=inp.previous,
        history=inp.history,
        cfg=inp.cfg,
    )
    return {"scene": str(scene_path), **out}
