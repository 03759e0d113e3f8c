"""The scoring map's polygon index is built once per map: a second route of the same map shares it, another
map never does, and a map that is gone takes its index with it."""

import gc
import os

from cosim.map import load_map
from cosim.map.route import build_route
from cosim.scoring import layers
from cosim.traffic import pick_ego_route

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _route(m, seed):
    return build_route(m, list(pick_ego_route(m, seed, 300.0)))


def test_one_index_per_map_never_another_maps():
    a = load_map(os.path.join(ROOT, "networks", "junction.net.xml"))
    b = load_map(os.path.join(ROOT, "networks", "roundabout.net.xml"))
    ra1, ra2 = layers.scoring_map(a, _route(a, 0)), layers.scoring_map(a, _route(a, 3))
    rb = layers.scoring_map(b, _route(b, 0))
    assert ra1.smap.index is ra2.smap.index  # the same polygons: one index
    assert ra1.smap.on_route.tolist() != ra2.smap.on_route.tolist()  # the route masks are each route's own
    assert rb.smap.index is not ra1.smap.index and rb.smap.index.n_polygons == rb.smap.n_polygons
    # a new load of the same file is a new map: its own index (a stale one could not be told apart)
    a2 = load_map(os.path.join(ROOT, "networks", "junction.net.xml"))
    assert layers.scoring_map(a2, _route(a2, 0)).smap.index is not ra1.smap.index
    gc.collect()  # earlier tests' maps in reference cycles go now, not in the count below
    n = len(layers._INDEX)
    del a, a2, ra1, ra2
    gc.collect()
    assert len(layers._INDEX) == n - 2


def _same_index(a, b) -> None:
    import dataclasses

    import numpy as np

    for f in dataclasses.fields(a):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if isinstance(x, np.ndarray):
            assert x.dtype == y.dtype and np.array_equal(x, y) and not y.flags.writeable, f.name
        else:
            assert x == y, f.name


def test_a_large_nets_cell_classification_is_kept_on_disk(tmp_path, monkeypatch):
    """From DISK_INDEX_MIN_POLYGONS polygons on, the cells' classification is written beside the parsed map and
    read back in a later process instead of classified again (a classification then fails this test), giving the
    index built from scratch, array for array; a damaged entry is classified again and rewritten."""
    import glob

    from cosim.geometry import polygons

    monkeypatch.setenv("COSIM_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(layers, "DISK_INDEX_MIN_POLYGONS", 1)  # the junction stands in for a large net
    net = os.path.join(ROOT, "networks", "junction.net.xml")
    m = load_map(net)
    fresh = layers.scoring_map(m, _route(m, 0)).smap.index
    (entry,) = glob.glob(str(tmp_path / "maps" / "*.polygon-cells.npz"))
    classify = polygons.classify_cells

    def no_classification(*a, **k):
        raise AssertionError("classified again")

    monkeypatch.setattr(polygons, "classify_cells", no_classification)
    again = layers.scoring_map(load_map(net), _route(m, 0)).smap.index  # a new MapData: as in another process
    assert again is not fresh
    _same_index(fresh, again)
    with open(entry, "r+b") as f:  # damaged: classified again, rewritten
        f.truncate(100)
    monkeypatch.setattr(polygons, "classify_cells", classify)
    _same_index(fresh, layers.scoring_map(load_map(net), _route(m, 0)).smap.index)
    monkeypatch.setattr(polygons, "classify_cells", no_classification)
    _same_index(fresh, layers.scoring_map(load_map(net), _route(m, 0)).smap.index)


def test_small_nets_build_their_index_without_the_disk(tmp_path, monkeypatch):
    monkeypatch.setenv("COSIM_CACHE_DIR", str(tmp_path))
    m = load_map(os.path.join(ROOT, "networks", "junction.net.xml"))
    assert m.num_lanes < layers.DISK_INDEX_MIN_POLYGONS
    layers.scoring_map(m, _route(m, 0))
    assert not list((tmp_path / "maps").glob("*.polygon-cells.npz")) if (tmp_path / "maps").exists() else True
