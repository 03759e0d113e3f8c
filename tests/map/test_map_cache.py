"""Parsed nets are read back from the cache (cosim.map.cache) only for the same bytes, and a bad entry is
parsed again."""

import dataclasses
import os
import shutil

import numpy as np
import pytest

from cosim.errors import InputError
from cosim.map import load_map
from cosim.map import cache as mc
from cosim.map.netmap import parse_map


@pytest.fixture()
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("COSIM_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("COSIM_MAP_CACHE", raising=False)
    return tmp_path / "cache"


def _counting():
    calls = []

    def parse(path):
        calls.append(path)
        return parse_map(path)
    return parse, calls


def _equal(a, b) -> bool:
    """Field by field, arrays by value and dtype (pickled bytes would differ with strings shared or not)."""
    if type(a) is not type(b):
        return False
    if isinstance(a, np.ndarray):
        return a.dtype == b.dtype and a.shape == b.shape and np.array_equal(a, b, equal_nan=a.dtype.kind == "f")
    if dataclasses.is_dataclass(a):
        return all(_equal(getattr(a, f.name), getattr(b, f.name)) for f in dataclasses.fields(a))
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_equal(a[k], b[k]) for k in a)
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(_equal(x, y) for x, y in zip(a, b))
    return a == b


def _same(a, b) -> bool:
    return _equal(dataclasses.replace(a, path=""), dataclasses.replace(b, path=""))


def test_a_net_parsed_once_is_read_back_the_same(nets, cache, tmp_path):
    parse, calls = _counting()
    first = mc.cached_map(nets["cross"], parse)
    again = mc.cached_map(nets["cross"], parse)
    assert len(calls) == 1 and again is not first and _same(again, first) and _same(again, parse_map(nets["cross"]))
    copy = tmp_path / "renamed.net.xml"  # the same bytes under another name: its own path
    shutil.copy(nets["cross"], copy)
    assert mc.cached_map(str(copy), parse).path == str(copy) and len(calls) == 1
    assert load_map(nets["cross"]).lane_ids == first.lane_ids


def test_other_bytes_or_another_parser_are_parsed_again(nets, cache, tmp_path, monkeypatch):
    net = tmp_path / "cross.net.xml"
    shutil.copy(nets["cross"], net)
    parse, calls = _counting()
    mc.cached_map(str(net), parse)
    with open(net, "a") as f:
        f.write("\n<!-- edited -->\n")
    mc.cached_map(str(net), parse)
    assert len(calls) == 2
    monkeypatch.setattr(mc, "_source_digest", "another parser")
    mc.cached_map(str(net), parse)
    assert len(calls) == 3


def test_a_damaged_entry_is_parsed_again_and_rewritten(nets, cache):
    parse, calls = _counting()
    want = mc.cached_map(nets["straight"], parse)
    entry = mc.entry_path(open(nets["straight"], "rb").read())
    with open(entry, "r+b") as f:
        f.truncate(os.path.getsize(entry) // 2)
    assert _same(mc.cached_map(nets["straight"], parse), want) and len(calls) == 2
    assert _same(mc.cached_map(nets["straight"], parse), want) and len(calls) == 2


def test_bad_nets_are_still_refused_and_not_cached(nets, cache, tmp_path):
    with pytest.raises(InputError):
        load_map(nets["footpath"])  # no lane a car may use
    with pytest.raises(InputError):
        load_map(str(tmp_path / "missing.net.xml"))
    assert not (cache / "maps").exists() or not os.listdir(cache / "maps")


def test_an_unwritable_cache_parses_every_time(nets, tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("COSIM_CACHE_DIR", str(blocker / "cache"))  # under a file: cannot be made
    parse, calls = _counting()
    a, b = mc.cached_map(nets["cross"], parse), mc.cached_map(nets["cross"], parse)
    assert len(calls) == 2 and _same(a, b)


def test_a_map_from_the_cache_is_named_by_its_entry(nets, cache, tmp_path, monkeypatch):
    """entry_of (how the recorder's child gets the map without a pickle): read_entry of it is the map, path and
    all, whether the net was parsed now or read back; a map that is not the cache's has none."""
    parse, _ = _counting()
    for m in (mc.cached_map(nets["cross"], parse), mc.cached_map(nets["cross"], parse)):  # parsed, then read back
        entry = mc.entry_of(m)
        assert entry is not None and _equal(mc.read_entry(entry, m.path), m)
    assert mc.read_entry(entry, str(tmp_path / "other.net.xml")).path == str(tmp_path / "other.net.xml")
    assert mc.entry_of(dataclasses.replace(m)) is None  # another object, perhaps changed
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("COSIM_CACHE_DIR", str(blocker / "cache"))  # unwritable: parsed, no entry
    assert mc.entry_of(mc.cached_map(nets["straight"], parse)) is None
    monkeypatch.setenv("COSIM_MAP_CACHE", "0")
    assert mc.entry_of(mc.cached_map(nets["cross"], parse)) is None
