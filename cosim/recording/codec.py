"""The project's own MCAP message encoding: bit-exact arrays plus a few JSON values.

A message is ``<u4 header length> <header JSON> <raw array bytes>``. The header is
``{"a": [[name, dtype, shape], ...], "v": {...}}``; arrays follow in header order, little-endian and
C-ordered, so float64 values survive a round trip bit for bit (scores recomputed from a recording
equal the live ones exactly). JSON values are ints, strings, lists of strings and floats written with
``repr`` (exact too).
"""

from __future__ import annotations

import json
import struct

import numpy as np

ENCODING = "cosim.arrays"  # MCAP message encoding (and schema encoding) of the project's channels
_U4 = struct.Struct("<I")
_dumps = json.JSONEncoder(separators=(",", ":"), allow_nan=True).encode


_spec_cache: dict[tuple, str] = {}


def encode(values: dict | None = None, **arrays) -> bytes:
    """values: JSON-able dict; arrays: name -> ndarray (None entries are left out)."""
    key, bufs = [], []
    for name, a in arrays.items():
        if a is None:
            continue
        a = np.asarray(a)
        if a.dtype.byteorder == ">":
            a = a.astype(a.dtype.newbyteorder("<"))
        key.append((name, a.dtype.str, a.shape))
        bufs.append(a.tobytes())  # C order, copies non-contiguous views
    key = tuple(key)
    spec = _spec_cache.get(key)
    if spec is None:
        if len(_spec_cache) > 4096:
            _spec_cache.clear()
        spec = _spec_cache[key] = _dumps([[n, d, list(s)] for n, d, s in key])
    head = ('{"a":%s,"v":%s}' % (spec, _dumps(values or {}))).encode()
    return b"".join([_U4.pack(len(head)), head, *bufs])


def decode(data: bytes) -> tuple[dict, dict]:
    """-> (values, arrays). Arrays are writable copies. Raises ValueError on malformed data."""
    try:
        (n,) = _U4.unpack_from(data, 0)
        head = json.loads(bytes(data[4:4 + n]))
        off = 4 + n
        arrays = {}
        for name, dt, shape in head["a"]:
            dtype = np.dtype(dt)
            count = int(np.prod(shape)) if shape else 1
            arrays[name] = np.frombuffer(data, dtype, count, off).reshape(shape).copy()
            off += count * dtype.itemsize
        if off != len(data):
            raise ValueError(f"{len(data) - off} trailing bytes")
        return head["v"], arrays
    except (struct.error, KeyError, TypeError, ValueError) as e:
        raise ValueError(f"malformed {ENCODING} message: {e}") from None
