"""What a planner sees (README "What it does"): 80 m radius, on-route flags, per-light states.

Expected values come from the network file itself (networks/arterial.net.xml read with ElementTree:
three signalised junctions J1, J2, J3 at x = 0, 250, 500 on an east-west arterial, side arms to
y = ±150), not from cosim.map.
"""

import os
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from cosim.control.state import make_state
from cosim.map import load_map
from cosim.map.route import build_route
from cosim.observation import LaneLights, ObservationBuilder
from cosim.types import AgentStates, PolylineKind, TLState

NET = os.path.join(os.path.dirname(__file__), "..", "..", "networks", "arterial.net.xml")
ROUTE = ["W_J1", "J1_J2", "J2_J3", "J3_E"]
SUMO_CHAR = {"G": TLState.GREEN, "g": TLState.GREEN, "y": TLState.YELLOW, "r": TLState.RED}


@pytest.fixture(scope="module")
def arterial():
    m = load_map(NET)
    return m, build_route(m, ROUTE), ET.parse(NET).getroot()


def _agents(xy):
    n = len(xy)
    return AgentStates(np.arange(n), np.asarray(xy, float), np.zeros(n), np.zeros(n), np.zeros(n),
                       np.full(n, 4.5), np.full(n, 1.8), np.zeros(n, np.int8))


def _observe(m, route, x, y, agents=None, tls=()):
    ego = make_state(x, y, 0.0, 10.0)
    s0, _ = route.centerline.project(ego[:2])
    return ObservationBuilder(m, route).build(1, 0, 0.5, ego, ego[None], agents or _agents(np.zeros((0, 2))),
                                              tls, float(s0))


def _edge_of(lane_id: str) -> str:
    return lane_id.rsplit("_", 1)[0]


def test_agents_and_map_within_80_m(arterial):
    m, route, _ = arterial
    # ego on W_J1 lane 1 (y = -4.80 in the net file), 60 m west of J1
    x, y = -60.0, -4.8
    d = np.array([30.0, 60.0, 79.0, 81.0, 120.0])
    obs = _observe(m, route, x, y, _agents(np.column_stack([x + d, np.full(5, y)])))
    assert sorted(obs.agents.uid.tolist()) == [0, 1, 2]  # box centres 30, 60, 79 m away; not 81, 120
    edges = {_edge_of(m.lane_ids[ln]) for ln in obs.map.lane}
    # the north arm into J1 (x ~ -1.6, y from 10.4 up) is ~60 m away: seen; J2's arms (>= 300 m): not
    assert "N1_J1" in edges and "J1_N1" in edges
    assert not any(e.startswith(("N2_", "J2_N2", "S2_", "J2_S2", "J3")) for e in edges)


def _via_chain(root, first: str) -> list[str]:
    """The internal lanes a connection crosses: its `via` and, at internal junctions, the via of the
    connection leaving that internal lane."""
    chain = [first]
    while True:
        edge, idx = chain[-1].rsplit("_", 1)
        nxt = [c.get("via") for c in root.iter("connection")
               if c.get("from") == edge and c.get("fromLane") == idx and c.get("via")]
        if not nxt:
            return chain
        chain.append(nxt[0])


def test_on_route_flag_marks_only_route_lanes_and_their_connectors(arterial):
    m, route, root = arterial
    pairs = set(zip(ROUTE, ROUTE[1:]))
    on_route_connectors = {v for c in root.iter("connection")
                           if c.get("via") and (c.get("from"), c.get("to")) in pairs for v in _via_chain(root, c.get("via"))}
    obs = _observe(m, route, -30.0, -4.8)  # approaching J1: its arms and all its connectors are in view
    flags = {}
    for ln, on in zip(obs.map.lane, obs.map.on_route):
        lid = m.lane_ids[ln]
        flags[lid] = lid in on_route_connectors if lid.startswith(":") else _edge_of(lid) in ROUTE
        assert bool(on) is flags[lid], lid
    assert any(v for k, v in flags.items() if k.startswith(":")) and not all(flags.values())
    assert any(not v for k, v in flags.items() if k.startswith(":J1"))  # turns off the route at J1
    assert any(k.startswith("N1_J1") and not v for k, v in flags.items())


def _light_strings(m, root):
    """Per-TLS strings in MapData.tls_ids order, each different: TLS j has 'Gry'[(i + j) % 3] at link i."""
    length = {t.get("id"): len(t.find("phase").get("state")) for t in root.iter("tlLogic")}
    return {tid: "".join("Gry"[(i + j) % 3] for i in range(length[tid])) for j, tid in enumerate(m.tls_ids)}


def test_each_connector_reads_its_own_traffic_light(arterial):
    m, route, root = arterial
    assert len(m.tls_ids) == 3
    strings = _light_strings(m, root)
    tls = tuple(strings[t] for t in m.tls_ids)
    # by the net file: connector `via` of a connection controlled by `tl` shows strings[tl][linkIndex]
    expected = {c.get("via"): SUMO_CHAR[strings[c.get("tl")][int(c.get("linkIndex"))]]
                for c in root.iter("connection") if c.get("tl") and c.get("via") in m.lane_index}
    assert {c.split("_")[0] for c in expected} == {":J1", ":J2", ":J3"}
    states = LaneLights(m).lane_states(tls)
    for via, st in expected.items():
        assert states[m.lane_index[via]] == st, via
    # and in an observation next to each junction
    for jx in (0.0, 250.0, 500.0):
        obs = _observe(m, route, jx - 30.0, -4.8, tls=tls)
        seen = 0
        for ln, kind, st in zip(obs.map.lane, obs.map.kind, obs.map.tl_state):
            lid = m.lane_ids[ln]
            if kind == PolylineKind.CONNECTOR_CENTER and lid in expected:
                assert st == expected[lid], lid
                seen += 1
            elif kind != PolylineKind.CONNECTOR_CENTER:
                assert st == TLState.NONE, lid
        assert seen > 5


def test_a_logs_lane_states_are_each_instants_own(arterial):
    """lane_states_many (the scorer's red masks of a whole log) gives every instant its own lights, in order,
    however often a tuple repeats and whether the log holds tuples or (a recording's) lists."""
    m, _, root = arterial
    strings = _light_strings(m, root)
    a = tuple(strings[t] for t in m.tls_ids)
    b = tuple(s[::-1] for s in a)
    c = tuple(s.replace("G", "r") for s in a)
    seq = [a, a, b, list(a), c, b, b, a]
    got = LaneLights(m).lane_states_many(seq)
    expected = np.stack([LaneLights(m).lane_states(tuple(t)) for t in seq])
    assert got.dtype == np.int8 and got.shape == (len(seq), m.num_lanes)
    assert len({r.tobytes() for r in expected}) == 3  # the three light sets differ on some connector
    np.testing.assert_array_equal(got, expected)
    assert LaneLights(m).lane_states_many([]).shape == (0, m.num_lanes)


def test_the_last_lights_lane_states_are_handed_out_again_until_the_lights_change(arterial):
    """An observation a frame converts the lights once while they stay the same (they change every few seconds):
    the same strings give the same read-only array, other strings their own states, and going back the first's."""
    m, _, root = arterial
    strings = _light_strings(m, root)
    a = tuple(strings[t] for t in m.tls_ids)
    b = tuple(s.replace("G", "r") for s in a)
    lights, fresh = LaneLights(m), lambda t: LaneLights(m).lane_states(t)
    first = lights.lane_states(a)
    assert lights.lane_states(tuple(a)) is first and not first.flags.writeable
    got_b = lights.lane_states(b)
    np.testing.assert_array_equal(got_b, fresh(b))
    assert (got_b != first).any()
    np.testing.assert_array_equal(lights.lane_states(a), fresh(a))
    np.testing.assert_array_equal(lights.lane_states(list(b)), fresh(b))  # a recording's lists too
