"""Foxglove's well-known schemas (JSON encoding) and fast encoders for the messages we write.

The JSON schemas below are written from Foxglove's published schema definitions (field names and
types of foxglove.SceneUpdate, FrameTransform and the primitives they contain); the Foxglove app
recognises the channels by schema name. Messages are produced from string templates rather than
dicts + json.dumps: a 30-agent scene costs ~30 µs instead of ~150 µs, which keeps recording within
budget. Display values are rounded (mm, 1e-6 rad); the bit-exact data lives in the cosim channels.

Conventions: frame "world" is SUMO's x/y (metres, z up); frame "ego" is the ego's rear axle, x forward.
"""

from __future__ import annotations

import base64
import json
import math

import numpy as np

SCHEMA_ENCODING = "jsonschema"
MESSAGE_ENCODING = "json"
WORLD, EGO = "world", "ego"

# ------------------------------------------------------------------------------------------ schemas
# type name -> [(field, type, repeated)]; types: number, integer, boolean, string, bytes, time,
# duration, enum:<Name>, or another type name.
_STRUCTS: dict[str, list[tuple[str, str, bool]]] = {
    "foxglove.Vector3": [("x", "number", False), ("y", "number", False), ("z", "number", False)],
    "foxglove.Point3": [("x", "number", False), ("y", "number", False), ("z", "number", False)],
    "foxglove.Quaternion": [("x", "number", False), ("y", "number", False), ("z", "number", False), ("w", "number", False)],
    "foxglove.Color": [("r", "number", False), ("g", "number", False), ("b", "number", False), ("a", "number", False)],
    "foxglove.Pose": [("position", "foxglove.Vector3", False), ("orientation", "foxglove.Quaternion", False)],
    "foxglove.KeyValuePair": [("key", "string", False), ("value", "string", False)],
    "foxglove.ArrowPrimitive": [("pose", "foxglove.Pose", False), ("shaft_length", "number", False),
                                ("shaft_diameter", "number", False), ("head_length", "number", False),
                                ("head_diameter", "number", False), ("color", "foxglove.Color", False)],
    "foxglove.CubePrimitive": [("pose", "foxglove.Pose", False), ("size", "foxglove.Vector3", False),
                               ("color", "foxglove.Color", False)],
    "foxglove.SpherePrimitive": [("pose", "foxglove.Pose", False), ("size", "foxglove.Vector3", False),
                                 ("color", "foxglove.Color", False)],
    "foxglove.CylinderPrimitive": [("pose", "foxglove.Pose", False), ("size", "foxglove.Vector3", False),
                                   ("bottom_scale", "number", False), ("top_scale", "number", False),
                                   ("color", "foxglove.Color", False)],
    "foxglove.LinePrimitive": [("type", "enum:foxglove.LineType", False), ("pose", "foxglove.Pose", False),
                               ("thickness", "number", False), ("scale_invariant", "boolean", False),
                               ("points", "foxglove.Point3", True), ("color", "foxglove.Color", False),
                               ("colors", "foxglove.Color", True), ("indices", "integer", True)],
    "foxglove.TriangleListPrimitive": [("pose", "foxglove.Pose", False), ("points", "foxglove.Point3", True),
                                       ("color", "foxglove.Color", False), ("colors", "foxglove.Color", True),
                                       ("indices", "integer", True)],
    "foxglove.TextPrimitive": [("pose", "foxglove.Pose", False), ("billboard", "boolean", False),
                               ("font_size", "number", False), ("scale_invariant", "boolean", False),
                               ("color", "foxglove.Color", False), ("text", "string", False)],
    "foxglove.ModelPrimitive": [("pose", "foxglove.Pose", False), ("scale", "foxglove.Vector3", False),
                                ("color", "foxglove.Color", False), ("override_color", "boolean", False),
                                ("url", "string", False), ("media_type", "string", False), ("data", "bytes", False)],
    "foxglove.SceneEntityDeletion": [("timestamp", "time", False), ("type", "enum:foxglove.SceneEntityDeletionType", False),
                                     ("id", "string", False)],
    "foxglove.SceneEntity": [("timestamp", "time", False), ("frame_id", "string", False), ("id", "string", False),
                             ("lifetime", "duration", False), ("frame_locked", "boolean", False),
                             ("metadata", "foxglove.KeyValuePair", True), ("arrows", "foxglove.ArrowPrimitive", True),
                             ("cubes", "foxglove.CubePrimitive", True), ("spheres", "foxglove.SpherePrimitive", True),
                             ("cylinders", "foxglove.CylinderPrimitive", True), ("lines", "foxglove.LinePrimitive", True),
                             ("triangles", "foxglove.TriangleListPrimitive", True), ("texts", "foxglove.TextPrimitive", True),
                             ("models", "foxglove.ModelPrimitive", True)],
    "foxglove.SceneUpdate": [("deletions", "foxglove.SceneEntityDeletion", True), ("entities", "foxglove.SceneEntity", True)],
    "foxglove.FrameTransform": [("timestamp", "time", False), ("parent_frame_id", "string", False),
                                ("child_frame_id", "string", False), ("translation", "foxglove.Vector3", False),
                                ("rotation", "foxglove.Quaternion", False)],
}
_ENUMS = {
    "foxglove.LineType": [("LINE_STRIP", 0), ("LINE_LOOP", 1), ("LINE_LIST", 2)],
    "foxglove.SceneEntityDeletionType": [("MATCHING_ID", 0), ("ALL", 1)],
}
LINE_STRIP, LINE_LOOP, LINE_LIST = 0, 1, 2


def _type_schema(t: str) -> dict:
    if t in ("number", "integer", "boolean", "string"):
        return {"type": t}
    if t == "bytes":
        return {"type": "string", "contentEncoding": "base64"}
    if t in ("time", "duration"):
        sec = {"type": "integer", "minimum": 0} if t == "time" else {"type": "integer"}
        return {"type": "object", "title": t, "properties": {"sec": sec, "nsec": {"type": "integer", "minimum": 0, "maximum": 999999999}}}
    if t.startswith("enum:"):
        name = t[5:]
        return {"title": name, "oneOf": [{"title": k, "const": v} for k, v in _ENUMS[name]]}
    return json_schema(t)


def json_schema(name: str) -> dict:
    """The JSON schema of a foxglove type (nested types inlined, every field required)."""
    props = {}
    for field, t, repeated in _STRUCTS[name]:
        s = _type_schema(t)
        props[field] = {"type": "array", "items": s} if repeated else s
    return {"title": name, "type": "object", "properties": props, "required": [f for f, _, _ in _STRUCTS[name]]}


def schema_bytes(name: str) -> bytes:
    return json.dumps(json_schema(name), separators=(",", ":")).encode()


def struct_fields(name: str) -> list[tuple[str, str, bool]]:
    return list(_STRUCTS[name])


# ----------------------------------------------------------------------------------------- messages
_IDENTITY = '{"position":{"x":0,"y":0,"z":0},"orientation":{"x":0,"y":0,"z":0,"w":1}}'
_COLOR = '{"r":%.3f,"g":%.3f,"b":%.3f,"a":%.3f}'
_CUBE = ('{"pose":{"position":{"x":%.3f,"y":%.3f,"z":%.3f},"orientation":{"x":0,"y":0,"z":%.6f,"w":%.6f}},'
         '"size":{"x":%.3f,"y":%.3f,"z":%.3f},"color":' + _COLOR + '}')
_POINT = '{"x":%.3f,"y":%.3f,"z":%.3f}'
_cube_templates: dict[bytes, str] = {}
_point_templates: dict[int, str] = {}


def time_json(t_ns: int) -> str:
    s, ns = divmod(int(t_ns), 1_000_000_000)
    return '{"sec":%d,"nsec":%d}' % (s, ns)


def cube(x: float, y: float, yaw: float, length: float, width: float, height: float, rgba) -> str:
    """One oriented box standing on the ground."""
    return _CUBE % (x, y, height / 2, math.sin(yaw / 2), math.cos(yaw / 2), length, width, height, *rgba)


def cubes(cx, cy, yaw, length, width, kind) -> str:
    """N agent boxes standing on the ground, styled by AgentType `kind` (height, colour).

    An agent's kind and size do not change, so they are baked with the styling into a template
    cached per agent set: only x, y and the yaw quaternion are formatted per step.
    """
    n = len(cx)
    if n == 0:
        return ""
    k = np.asarray(kind)
    length, width = np.asarray(length, float), np.asarray(width, float)
    key = k.tobytes() + k.dtype.char.encode() + length.tobytes() + width.tobytes()
    tpl = _cube_templates.get(key)
    if tpl is None:
        if len(_cube_templates) > 256:
            _cube_templates.clear()
        top = len(_KIND_CUBE) - 1
        tpl = _cube_templates[key] = ",".join(_KIND_CUBE[min(max(int(i), 0), top)] % (lo, wi)
                                              for i, lo, wi in zip(k.tolist(), length.tolist(), width.tolist()))
    yaw = np.asarray(yaw, float)
    flat = np.empty((n, 4))
    flat[:, 0], flat[:, 1] = cx, cy
    flat[:, 2], flat[:, 3] = np.sin(yaw / 2), np.cos(yaw / 2)
    return tpl % tuple(flat.ravel().tolist())


def points(xyz: np.ndarray) -> str:
    """(N, 2|3) -> JSON list body of foxglove.Point3 (z = 0 when 2-D)."""
    p = np.asarray(xyz, float)
    if p.shape[1] == 2:
        p = np.column_stack([p, np.zeros(len(p))])
    n = len(p)
    tpl = _point_templates.get(n)
    if tpl is None:
        tpl = ",".join([_POINT] * n)
        if n <= 256:
            _point_templates[n] = tpl
    return tpl % tuple(p.ravel().tolist()) if n else ""


def line(xyz: np.ndarray, rgba, thickness: float, kind: int = LINE_STRIP, scale_invariant: bool = False,
         colors: np.ndarray | None = None) -> str:
    cols = ""
    if colors is not None and len(colors):
        cols = ",".join([_COLOR] * len(colors)) % tuple(np.asarray(colors, float).ravel().tolist())
    return ('{"type":%d,"pose":%s,"thickness":%.3f,"scale_invariant":%s,"points":[%s],"color":%s,"colors":[%s],"indices":[]}'
            % (kind, _IDENTITY, thickness, "true" if scale_invariant else "false", points(xyz), _COLOR % tuple(rgba), cols))


def model(data: bytes, media_type: str = "model/gltf-binary") -> str:
    return ('{"pose":%s,"scale":{"x":1,"y":1,"z":1},"color":{"r":1,"g":1,"b":1,"a":1},"override_color":false,'
            '"url":"","media_type":"%s","data":"%s"}' % (_IDENTITY, media_type, base64.b64encode(data).decode()))


def entity(t_ns: int, id_: str, *, cubes: str = "", lines: str = "", models: str = "", frame_id: str = WORLD,
           metadata: dict | None = None) -> str:
    """A SceneEntity; id_ and frame_id are plain names (no characters that need JSON escaping)."""
    meta = ",".join('{"key":%s,"value":%s}' % (json.dumps(k), json.dumps(str(v))) for k, v in metadata.items()) if metadata else ""
    return ('{"timestamp":%s,"frame_id":"%s","id":"%s","lifetime":{"sec":0,"nsec":0},"frame_locked":false,'
            '"metadata":[%s],"arrows":[],"cubes":[%s],"spheres":[],"cylinders":[],"lines":[%s],"triangles":[],'
            '"texts":[],"models":[%s]}' % (time_json(t_ns), frame_id, id_, meta, cubes, lines, models))


_ENTITY_TPL = ('{"timestamp":{"sec":%%d,"nsec":%%d},"frame_id":"%s","id":"%s","lifetime":{"sec":0,"nsec":0},'
               '"frame_locked":false,"metadata":[],"arrows":[],"cubes":[%%s],"spheres":[],"cylinders":[],"lines":[],'
               '"triangles":[],"texts":[],"models":[]}')
_VEHICLES_TPL = '{"deletions":[],"entities":[%s,%s]}' % (_ENTITY_TPL % (WORLD, "ego"), _ENTITY_TPL % (WORLD, "agents"))


def vehicles_update(t_ns: int, ego_cube: str, agent_cubes: str) -> bytes:
    """The per-step SceneUpdate (entities "ego" and "agents") in one formatting operation."""
    s, ns = divmod(t_ns, 1_000_000_000)
    return (_VEHICLES_TPL % (s, ns, ego_cube, s, ns, agent_cubes)).encode()


def ego_cube(x: float, y: float, yaw: float, template: str) -> str:
    """A box from a `box_template` (size and colour baked in): only the pose is formatted."""
    return template % (x, y, math.sin(yaw / 2), math.cos(yaw / 2))


def box_template(length: float, width: float, height: float, rgba) -> str:
    return ('{"pose":{"position":{"x":%%.3f,"y":%%.3f,"z":%.3f},"orientation":{"x":0,"y":0,"z":%%.6f,"w":%%.6f}},'
            '"size":{"x":%.3f,"y":%.3f,"z":%.3f},"color":{"r":%.3f,"g":%.3f,"b":%.3f,"a":%.3f}}'
            % (height / 2, length, width, height, *rgba))


def scene_update(*entities: str) -> bytes:
    return ('{"deletions":[],"entities":[%s]}' % ",".join(entities)).encode()


def frame_transform(t_ns: int, x: float, y: float, yaw: float, parent: str = WORLD, child: str = EGO) -> bytes:
    return ('{"timestamp":%s,"parent_frame_id":"%s","child_frame_id":"%s","translation":{"x":%.4f,"y":%.4f,"z":0},'
            '"rotation":{"x":0,"y":0,"z":%.7f,"w":%.7f}}'
            % (time_json(t_ns), parent, child, x, y, math.sin(yaw / 2), math.cos(yaw / 2))).encode()


# ------------------------------------------------------------------------------------------ styling
# by cosim.types.AgentType: car, truck, bicycle, pedestrian, static object (cone)
AGENT_RGBA = np.array([[0.26, 0.55, 0.96, 0.9], [0.58, 0.40, 0.86, 0.9], [0.98, 0.62, 0.16, 0.9], [0.98, 0.86, 0.22, 0.9],
                       [1.0, 0.45, 0.0, 0.95]])
AGENT_HEIGHT_M = np.array([1.6, 3.2, 1.7, 1.8, 0.7])
EGO_RGBA = (0.95, 0.30, 0.22, 1.0)
EXPERT_RGBA = (1.0, 1.0, 1.0, 0.35)
PLAN_RGBA = (0.15, 0.90, 0.35, 1.0)
CANDIDATE_RGBA = (0.80, 0.80, 0.80, 0.45)
TL_RGBA = {0: (0.6, 0.6, 0.6, 1.0), 1: (0.1, 0.85, 0.2, 1.0), 2: (1.0, 0.8, 0.0, 1.0), 3: (0.95, 0.1, 0.1, 1.0)}  # TLState
# per kind: a cube template with the height and colour filled in, then (length, width) per agent,
# leaving x, y, qz, qw for each step
_KIND_CUBE = [('{"pose":{"position":{"x":%%%%.2f,"y":%%%%.2f,"z":%.2f},"orientation":{"x":0,"y":0,"z":%%%%.5f,"w":%%%%.5f}},'
               '"size":{"x":%%.2f,"y":%%.2f,"z":%.2f},"color":{"r":%.3f,"g":%.3f,"b":%.3f,"a":%.3f}}')
              % (h / 2, h, *c) for h, c in zip(AGENT_HEIGHT_M, AGENT_RGBA)]
