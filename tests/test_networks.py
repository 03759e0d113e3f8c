"""Road networks (networks/*.net.xml), their demand (routes/*.rou.xml) and the OSM test net.

Fast checks only (a few seconds in all): the nets load with sumolib and have the properties the
scenarios rely on, the ego routes exist and are connected, the nets are reproducible from their
plain-XML sources, and a short headless SUMO run of every net + demand is clean.
"""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

sumolib = pytest.importorskip("sumolib")

ROOT = Path(__file__).resolve().parents[1]
NET_DIR = ROOT / "networks"
ROUTE_DIR = ROOT / "routes"
OSM_DIR = ROOT / "tests" / "data" / "osm"

NETWORKS = ["junction", "t_junction", "roundabout", "highway_merge", "arterial"]


def _net(name: str, internal: bool = False):
    return sumolib.net.readNet(str(NET_DIR / f"{name}.net.xml"), withInternal=internal, withPrograms=True)


def _vehicle_lanes(edge) -> int:
    return sum(1 for lane in edge.getLanes() if lane.allows("passenger"))


def _routes(name: str) -> ET.Element:
    return ET.parse(ROUTE_DIR / f"{name}.rou.xml").getroot()


def _ego_edges(name: str) -> list[str]:
    routes = [r for r in _routes(name).findall("route") if r.get("id") == "ego"]
    assert len(routes) == 1, f"{name}: expected exactly one top-level <route id='ego'>"
    return routes[0].get("edges").split()


def test_all_networks_present():
    built = sorted(p.name.removesuffix(".net.xml") for p in NET_DIR.glob("*.net.xml"))
    assert built == sorted(NETWORKS)
    for name in NETWORKS:
        src = NET_DIR / "src" / name
        for suffix in (".netccfg", ".nod.xml", ".edg.xml"):
            assert (src / f"{name}{suffix}").is_file()
        assert (ROUTE_DIR / f"{name}.rou.xml").is_file()


@pytest.mark.parametrize("name", NETWORKS)
def test_network_loads(name):
    net = _net(name, internal=True)
    edges = net.getEdges(withInternal=False)
    assert edges, name
    assert any(e.getFunction() == "internal" for e in net.getEdges(withInternal=True)), "internal lanes missing"
    # metric coordinates near the origin, no geo-projection
    (xmin, ymin), (xmax, ymax) = net.getBBoxXY()
    assert -2000 < xmin < xmax < 2000 and -2000 < ymin < ymax < 2000
    assert list(net.getLocationOffset()) == [0.0, 0.0]
    assert not net.hasGeoProj()


def test_junction_properties():
    net = _net("junction")
    tls_nodes = [n for n in net.getNodes() if n.getType() == "traffic_light"]
    assert tls_nodes
    ok = [
        n
        for n in tls_nodes
        if len(n.getIncoming()) >= 4 and all(_vehicle_lanes(e) >= 2 for e in n.getIncoming())
    ]
    assert ok, "need a signalised node with >= 4 approaches of >= 2 lanes"
    node = ok[0]
    # dedicated left-turn lane on every approach: a lane whose only movement is a left turn
    for e in node.getIncoming():
        dirs = [{c.getDirection() for c in lane.getOutgoing()} for lane in e.getLanes()]
        assert {"l"} in dirs, f"{e.getID()}: no dedicated left-turn lane"
    # realistic fixed-time program: yellow 3 s, all-red phases, cycle 60..90 s
    (tls,) = net.getTrafficLights()
    (program,) = tls.getPrograms().values()
    phases = program.getPhases()
    cycle = sum(p.duration for p in phases)
    assert 60 <= cycle <= 90
    assert all(p.duration == 3 for p in phases if "y" in p.state)
    assert any(set(p.state) == {"r"} for p in phases), "no all-red clearance"


def test_arterial_properties():
    net = _net("arterial")
    tls = net.getTrafficLights()
    assert len(tls) >= 3
    nodes = [n for n in net.getNodes() if n.getType() == "traffic_light"]
    xs = sorted(n.getCoord()[0] for n in nodes)
    assert all(150 <= b - a <= 350 for a, b in zip(xs, xs[1:])), "signals should be ~200-300 m apart"
    for n in nodes:
        assert len(n.getIncoming()) == 4  # side streets on both sides
        assert max(_vehicle_lanes(e) for e in n.getIncoming()) >= 2


def test_t_junction_properties():
    net = _net("t_junction")
    assert not net.getTrafficLights()
    assert not [n for n in net.getNodes() if n.getType() == "traffic_light"]
    prio = [n for n in net.getNodes() if n.getType() in ("priority", "priority_stop") and len(n.getIncoming()) == 3]
    assert len(prio) == 1
    # the minor arm yields: its links are minor ('m' / 's'), the major through links are major
    node = prio[0]
    minor = min(node.getIncoming(), key=lambda e: e.getPriority())
    for lane in minor.getLanes():
        for c in lane.getOutgoing():
            assert c.getState() in ("m", "s"), c


def test_roundabout_properties():
    net = _net("roundabout")
    rbs = net.getRoundabouts()
    assert len(rbs) == 1
    ring_nodes = set(rbs[0].getNodes())
    arms = {e.getID() for n in ring_nodes for e in net.getNode(n).getIncoming() if e.getID() not in rbs[0].getEdges()}
    assert len(arms) == 4


def test_highway_merge_properties():
    net = _net("highway_merge")
    fast = [e for e in net.getEdges(withInternal=False) if e.getSpeed() >= 27.0]
    assert fast and max(_vehicle_lanes(e) for e in fast) >= 2
    # a merge: two edges feed the same downstream edge ...
    merges = [
        n
        for n in net.getNodes()
        if len(n.getIncoming()) >= 2 and len(n.getOutgoing()) == 1 and n.getOutgoing()[0].getSpeed() >= 27.0
    ]
    assert merges
    # ... and an acceleration lane that ends (a lane without successor on a fast edge)
    ends = [
        lane
        for e in fast
        if e.getToNode().getOutgoing()
        for lane in e.getLanes()
        if not lane.getOutgoing()
    ]
    assert ends, "no lane drop after the merge"


@pytest.mark.parametrize("name", NETWORKS)
def test_ego_route_connected(name):
    net = _net(name)
    edges = _ego_edges(name)
    assert len(edges) >= 2
    for eid in edges:
        assert net.hasEdge(eid), f"{name}: ego edge {eid} not in net"
        assert net.getEdge(eid).allows("passenger")
    for a, b in zip(edges, edges[1:]):
        assert net.getEdge(a).getConnections(net.getEdge(b)), f"{name}: no connection {a} -> {b}"
    path, length = net.getShortestPath(net.getEdge(edges[0]), net.getEdge(edges[-1]), vClass="passenger")
    assert [e.getID() for e in path] == edges
    assert 400 <= length <= 900


def test_ego_route_semantics():
    # junction: a left turn; highway_merge: from the on-ramp onto the main carriageway;
    # arterial: through every signalised junction
    j = _net("junction")
    e = _ego_edges("junction")
    assert "l" in [j.getEdge(a).getConnections(j.getEdge(b))[0].getDirection() for a, b in zip(e, e[1:])]
    h = _net("highway_merge")
    e = _ego_edges("highway_merge")
    assert h.getEdge(e[0]).getSpeed() < 27.0 and h.getEdge(e[-1]).getSpeed() >= 27.0
    a = _net("arterial")
    e = _ego_edges("arterial")
    crossed = {a.getEdge(x).getToNode().getID() for x in e[:-1]}
    assert {n.getID() for n in a.getNodes() if n.getType() == "traffic_light"} <= crossed


@pytest.mark.parametrize("name", NETWORKS)
def test_demand(name):
    net = _net(name)
    root = _routes(name)
    assert not [v for v in root.iter("vehicle") if v.get("id") == "ego"], "the ego is inserted by the tool"
    vtypes = {t.get("id"): t for t in root.iter("vType")}
    assert {"car", "truck", "impatient"} <= set(vtypes)
    assert float(vtypes["impatient"].get("impatience")) > 0
    dists = {d.get("id"): d for d in root.iter("vTypeDistribution")}
    flows = root.findall("flow")
    assert flows
    has_bikes = any(lane.allows("bicycle") for e in net.getEdges(withInternal=False) for lane in e.getLanes())
    has_sidewalks = any(
        lane.getPermissions() == {"pedestrian"} for e in net.getEdges(withInternal=False) for lane in e.getLanes()
    )
    assert any(f.get("type") == "bicycle" for f in flows) == has_bikes
    assert bool(root.findall("personFlow")) == has_sidewalks
    for f in flows:
        assert f.get("type") in vtypes or f.get("type") in dists
        vclass = vtypes.get(f.get("type"), vtypes["car"]).get("vClass")
        src, dst = net.getEdge(f.get("from")), net.getEdge(f.get("to"))
        path, _ = net.getShortestPath(src, dst, vClass=vclass)
        assert path, f"{name}: flow {f.get('id')} has no route"


@pytest.mark.parametrize("name", NETWORKS)
def test_short_simulation_is_clean(name, tmp_path):
    """300 s headless run with the evaluator's settings: no errors/teleports/collisions, traffic flows."""
    stats = tmp_path / "stats.xml"
    proc = subprocess.run(
        [
            sumolib.checkBinary("sumo"),
            "-n", str(NET_DIR / f"{name}.net.xml"),
            "-r", str(ROUTE_DIR / f"{name}.rou.xml"),
            "--step-length", "0.1", "--time-to-teleport", "-1", "--collision.action", "warn",
            "--lanechange.duration", "3", "--no-step-log", "--end", "300",
            "--statistic-output", str(stats),
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    log = proc.stdout + proc.stderr
    assert proc.returncode == 0, log
    assert "Error" not in log, log
    root = ET.parse(stats).getroot()
    assert root.find("teleports").get("total") == "0"
    assert root.find("safety").get("collisions") == "0"
    veh = root.find("vehicles")
    assert int(veh.get("inserted")) > 80
    assert 12 <= int(veh.get("running")) <= 70
    assert int(veh.get("waiting")) <= 3  # no insertion backlog, i.e. no gridlock


def test_rebuild_is_byte_identical(tmp_path):
    proc = subprocess.run(
        [sys.executable, str(NET_DIR / "build.py"), "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    for name in NETWORKS:
        fresh = (tmp_path / f"{name}.net.xml").read_bytes()
        assert fresh == (NET_DIR / f"{name}.net.xml").read_bytes(), f"{name}.net.xml is stale: run networks/build.py"
        assert b"generated on" not in fresh


def test_osm_network():
    nets = sorted(OSM_DIR.glob("*.net.xml"))
    assert nets, "tests/data/osm holds no network"
    assert (OSM_DIR / "README.md").is_file()
    for path in nets:
        assert path.stat().st_size < 3_000_000
        net = sumolib.net.readNet(str(path), withInternal=True)
        assert net.getTrafficLights()
        assert any(e.getLaneNumber() >= 2 for e in net.getEdges(withInternal=False))
        assert any(e.getFunction() == "internal" for e in net.getEdges(withInternal=True))
        assert net.hasGeoProj()  # a real projected import, unlike our hand-built nets
