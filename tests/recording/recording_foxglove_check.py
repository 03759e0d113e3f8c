"""Check our Foxglove JSON messages against Foxglove's own schema definitions.

Foxglove publishes its schemas as protobuf too (PyPI: foxglove-schemas-protobuf). A JSON message
is decoded field by field into the protobuf message of the same name: an unknown field, a missing
field (Foxglove's JSON schemas require all of them), a wrong type or an out-of-range enum fails.
"""

from __future__ import annotations

import base64
import importlib

from google.protobuf.descriptor import FieldDescriptor as FD

_NUM = (FD.TYPE_DOUBLE, FD.TYPE_FLOAT)
_INT = (FD.TYPE_INT32, FD.TYPE_INT64, FD.TYPE_UINT32, FD.TYPE_UINT64, FD.TYPE_FIXED32, FD.TYPE_FIXED64,
        FD.TYPE_SFIXED32, FD.TYPE_SFIXED64, FD.TYPE_SINT32, FD.TYPE_SINT64)


def message_class(schema_name: str):
    short = schema_name.split(".", 1)[1]
    return getattr(importlib.import_module(f"foxglove_schemas_protobuf.{short}_pb2"), short)


def _fill(msg, obj: dict, path: str) -> None:
    if not isinstance(obj, dict):
        raise ValueError(f"{path}: expected an object, got {type(obj).__name__}")
    fields = {f.name: f for f in msg.DESCRIPTOR.fields}
    extra = set(obj) - set(fields)
    if extra:
        raise ValueError(f"{path}: fields not in {msg.DESCRIPTOR.full_name}: {sorted(extra)}")
    missing = set(fields) - set(obj)
    if missing:
        raise ValueError(f"{path}: {msg.DESCRIPTOR.full_name} lacks {sorted(missing)}")
    for name, f in fields.items():
        v = obj[name]
        p = f"{path}.{name}"
        if f.is_repeated:
            if not isinstance(v, list):
                raise ValueError(f"{p}: expected a list")
            target = getattr(msg, name)
            for k, item in enumerate(v):
                if f.type == FD.TYPE_MESSAGE:
                    _fill(target.add(), item, f"{p}[{k}]")
                else:
                    target.append(_scalar(f, item, f"{p}[{k}]"))
        elif f.type == FD.TYPE_MESSAGE:
            sub = getattr(msg, name)
            full = f.message_type.full_name
            if full in ("google.protobuf.Timestamp", "google.protobuf.Duration"):
                if set(v) != {"sec", "nsec"} or not all(isinstance(v[k], int) for k in v):
                    raise ValueError(f"{p}: expected {{sec, nsec}} integers, got {v}")
                if not 0 <= v["nsec"] <= 999_999_999 or (full.endswith("Timestamp") and v["sec"] < 0):
                    raise ValueError(f"{p}: out of range {v}")
                sub.seconds, sub.nanos = v["sec"], v["nsec"]
            else:
                _fill(sub, v, p)
        else:
            setattr(msg, name, _scalar(f, v, p))


def _scalar(f, v, p):
    if f.type in _NUM:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise ValueError(f"{p}: expected a number, got {v!r}")
        return float(v)
    if f.type in _INT:
        if isinstance(v, bool) or not isinstance(v, int):
            raise ValueError(f"{p}: expected an integer, got {v!r}")
        return v
    if f.type == FD.TYPE_ENUM:
        if v not in [e.number for e in f.enum_type.values]:
            raise ValueError(f"{p}: {v!r} is not a {f.enum_type.full_name}")
        return v
    if f.type == FD.TYPE_BOOL:
        if not isinstance(v, bool):
            raise ValueError(f"{p}: expected a boolean, got {v!r}")
        return v
    if f.type == FD.TYPE_STRING:
        if not isinstance(v, str):
            raise ValueError(f"{p}: expected a string, got {v!r}")
        return v
    if f.type == FD.TYPE_BYTES:
        if not isinstance(v, str):
            raise ValueError(f"{p}: expected base64 text, got {type(v).__name__}")
        return base64.b64decode(v, validate=True)
    raise ValueError(f"{p}: unhandled field type {f.type}")


def decode(schema_name: str, obj: dict):
    """The protobuf message (Foxglove's definition) equivalent to a JSON message; raises ValueError."""
    msg = message_class(schema_name)()
    _fill(msg, obj, schema_name)
    return msg


def schema_fields_match(json_schema: dict, cls, path: str = "") -> list[str]:
    """Differences between one of our JSON schemas and Foxglove's protobuf definition (recursively)."""
    out = []
    props = json_schema.get("properties", {})
    fields = {f.name: f for f in cls.DESCRIPTOR.fields}
    if set(props) != set(fields):
        out.append(f"{path or json_schema.get('title')}: {sorted(set(props) ^ set(fields))}")
    for name, f in fields.items():
        s = props.get(name)
        if s is None:
            continue
        if f.is_repeated:
            if s.get("type") != "array":
                out.append(f"{path}.{name}: not an array")
                continue
            s = s["items"]
        if f.type == FD.TYPE_MESSAGE and not f.message_type.full_name.startswith("google.protobuf"):
            sub = message_class(f.message_type.full_name)
            out += schema_fields_match(s, sub, f"{path}.{name}")
    return out


def foxglove_can_parse_schema(schema: dict, path: str = "") -> list[str]:
    """The constraints of Foxglove's JSON-schema channel parser (every object typed with properties;
    fields boolean/string/number/integer/object/array, enums as oneOf numeric consts)."""
    out = []
    if schema.get("type") != "object" or not isinstance(schema.get("properties"), dict):
        return [f"{path or schema.get('title')}: not an object schema with properties"]
    for name, f in schema["properties"].items():
        p = f"{path}.{name}"
        if isinstance(f.get("oneOf"), list):
            if not all(isinstance(a.get("const"), (int, float)) for a in f["oneOf"]):
                out.append(f"{p}: oneOf alternatives must be numeric consts")
            continue
        t = f.get("type")
        if t == "object":
            out += foxglove_can_parse_schema(f, p)
        elif t == "array":
            it = f.get("items", {})
            if it.get("type") == "object":
                out += foxglove_can_parse_schema(it, p + "[]")
            elif it.get("type") not in ("boolean", "string", "number", "integer") or "contentEncoding" in it:
                out.append(f"{p}: unsupported array items {it}")
        elif t == "string":
            if f.get("contentEncoding") not in (None, "base64"):
                out.append(f"{p}: unsupported contentEncoding")
        elif t not in ("boolean", "number", "integer"):
            out.append(f"{p}: unsupported type {t!r}")
    return out
