"""The project's own channels: JSON messages carrying bit-exact arrays.

A message is ``{"v": {...}, "a": {name: [dtype, shape, base64 of the raw little-endian C-order bytes]}}``:
float64 values survive a round trip bit for bit (scores recomputed from a recording equal the live
ones exactly), encoding is a few µs (no float formatting), and Foxglove opens the channels as plain
JSON (message encoding ``json``, schema encoding ``jsonschema``) instead of reporting an unknown
encoding. ``v`` holds ints, strings, lists and floats written with ``repr`` (exact too).
"""

from __future__ import annotations

import base64
import json

import numpy as np

MESSAGE_ENCODING = "json"
SCHEMA_ENCODING = "jsonschema"
_dumps = json.JSONEncoder(separators=(",", ":")).encode
_b64 = base64.b64encode


def encode(values: dict | None = None, **arrays) -> bytes:
    """values: JSON-able dict; arrays: name -> ndarray (None entries are left out)."""
    parts = []
    for name, a in arrays.items():
        if a is None:
            continue
        a = np.asarray(a)
        if a.dtype.byteorder == ">":
            a = a.astype(a.dtype.newbyteorder("<"))
        shape = ",".join(map(str, a.shape))
        parts.append('"%s":["%s",[%s],"%s"]' % (name, a.dtype.str, shape, _b64(a.tobytes()).decode()))  # tobytes: C order
    return ('{"v":%s,"a":{%s}}' % (_dumps(values or {}), ",".join(parts))).encode()


def encode_raw(values_json: str, arrays: list[tuple[str, np.ndarray]]) -> bytes:
    """The hot-path variant: `values_json` already formatted, arrays already little-endian (native)."""
    parts = ['"%s":["%s",[%s],"%s"]' % (name, a.dtype.str, ",".join(map(str, a.shape)), _b64(a.tobytes()).decode())
             for name, a in arrays]
    return ('{"v":%s,"a":{%s}}' % (values_json, ",".join(parts))).encode()


def decode(data: bytes) -> tuple[dict, dict]:
    """-> (values, arrays). Arrays are writable copies. Raises ValueError on malformed data."""
    try:
        obj = json.loads(data)
        arrays = {}
        for name, (dt, shape, b64) in obj["a"].items():
            raw = base64.b64decode(b64, validate=True)
            arrays[name] = np.frombuffer(raw, np.dtype(dt)).reshape(shape).copy()
        return obj["v"], arrays
    except (KeyError, TypeError, ValueError) as e:
        raise ValueError(f"malformed cosim message: {type(e).__name__}: {e}") from None


def json_schema(name: str, description: str, values: dict | None = None) -> dict:
    """A JSON schema Foxglove can parse: `v`'s known fields typed, `a` left open (arrays)."""
    props = {k: (t if isinstance(t, dict) else {"type": t}) for k, t in (values or {}).items()}
    return {"title": name, "description": description, "type": "object",
            "properties": {"v": {"type": "object", "properties": props},
                           "a": {"type": "object", "properties": {}}}}
