"""Parsed nets kept on disk: sumolib's pure-Python reading is the slow part of loading a net (the junction
0.12 s; a 20 x 20 netgenerate grid, 5.6 MB, 20 s), unpickling its MapData is not (1 ms; 0.45 s).

An entry is keyed by the net file's bytes, the source of the modules that build a MapData from it (sumolib's
net reader included) and the entry format, so that an edited net or a changed parser never reads an old map; one that cannot be read
(damaged, cut short, from another Python) is parsed again and rewritten. Where the cache folder cannot be
written the net is parsed every time, as before. `COSIM_MAP_CACHE=0` turns it off.
"""

from __future__ import annotations

import dataclasses
import hashlib
import os
import pickle
import tempfile
import weakref

from cosim.cache import cache_dir

CACHE_FORMAT = 1
# the modules whose code decides a MapData's contents (load_map and what it calls)
_SOURCES = ("netmap.py", "polyline.py", os.path.join("..", "inputs.py"))
_source_digest: str | None = None


def _sources_digest() -> str:
    """Of this project's map modules and of sumolib's net reader (another SUMO release may read a net
    differently), read once per process (~0.2 MB)."""
    global _source_digest
    if _source_digest is None:
        import glob
        import importlib.util

        here = os.path.dirname(os.path.abspath(__file__))
        files = [os.path.join(here, name) for name in _SOURCES]
        spec = importlib.util.find_spec("sumolib")  # found, not imported: a cache hit needs no sumolib
        for folder in (spec.submodule_search_locations or []) if spec else []:
            files += sorted(glob.glob(os.path.join(folder, "net", "*.py")))
        h = hashlib.sha256()
        for name in files:
            with open(name, "rb") as f:
                h.update(f.read())
        _source_digest = h.hexdigest()
    return _source_digest


def entry_path(raw: bytes) -> str:
    key = hashlib.sha256(raw + _sources_digest().encode() + f"v{CACHE_FORMAT}".encode()).hexdigest()
    return os.path.join(cache_dir(), "maps", f"{key[:32]}.pkl")


def cached_map(path: str, parse):
    """parse(path)'s MapData, read from the cache where this net (these bytes) was parsed before."""
    if os.environ.get("COSIM_MAP_CACHE") == "0":
        return parse(path)
    try:
        with open(path, "rb") as f:
            raw = f.read()
    except OSError:
        return parse(path)  # a missing or unreadable net: parse's own one-line error
    entry = entry_path(raw)
    try:
        m = read_entry(entry, os.path.abspath(path))  # the same bytes, perhaps under another name
    except Exception:  # noqa: BLE001 - none yet, damaged, cut short, another version's classes: parse it
        m = None
    if m is None:
        m = parse(path)
        # whole or not at all, also with two processes writing the same net
        if not write_whole(entry, lambda f: pickle.dump(m, f, protocol=pickle.HIGHEST_PROTOCOL)):
            return m
    _remember(m, entry)
    return m


def read_entry(entry: str, path: str):
    """The MapData of a cache entry, under the net path `path`."""
    with open(entry, "rb") as f:
        return dataclasses.replace(pickle.load(f), path=path)


# maps this process read from or wrote to the cache: another process gets one as (entry, path) for read_entry,
# not pickled (the junction's MapData pickles in ~3 ms)
_ENTRIES: dict[int, tuple[weakref.ref, str]] = {}


def _remember(m, entry: str) -> None:
    key = id(m)
    _ENTRIES[key] = (weakref.ref(m, lambda _: _ENTRIES.pop(key, None)), entry)


def entry_of(m) -> str | None:
    """The cache entry that holds `m` as it is (read_entry(entry, m.path) equals it), None where there is none:
    a map not from load_map, or loaded with the cache off or unwritable."""
    got = _ENTRIES.get(id(m))
    return got[1] if got is not None and got[0]() is m else None


def derived_entry(net_path: str, tag: str, sources: tuple[str, ...]) -> str | None:
    """Where something derived from a net is kept (the scoring map's polygon classification, cosim.scoring.layers):
    keyed by the net's bytes, the map modules (as a map entry), the `sources` that derive it and `tag`; None where
    the cache is off or a file is unreadable."""
    if os.environ.get("COSIM_MAP_CACHE") == "0":
        return None
    try:
        h = hashlib.sha256()
        for name in (net_path, *sources):
            with open(name, "rb") as f:
                h.update(f.read())
    except OSError:
        return None
    h.update(_sources_digest().encode() + f"v{CACHE_FORMAT}:{tag}".encode())
    return os.path.join(cache_dir(), "maps", f"{h.hexdigest()[:32]}.{tag}")


def write_whole(entry: str, write) -> bool:
    """write(file object) into `entry` whole or not at all (a temporary file, renamed); nothing where it cannot.
    True where it was written."""
    try:
        os.makedirs(os.path.dirname(entry), exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=os.path.dirname(entry), suffix=".tmp")
        with os.fdopen(fd, "wb") as f:
            write(f)
        os.replace(tmp, entry)
    except OSError:
        return False
    return True
