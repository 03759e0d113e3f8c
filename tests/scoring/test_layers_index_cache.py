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
    n = len(layers._INDEX)
    del a, a2, ra1, ra2
    gc.collect()
    assert len(layers._INDEX) == n - 2
