"""Tiny hand-made SUMO networks, built with netconvert once per test session."""

from __future__ import annotations

import os
import subprocess

import pytest

NODES_STRAIGHT = """<nodes>
  <node id="a" x="0" y="0" type="priority"/>
  <node id="b" x="1000" y="0" type="priority"/>
</nodes>"""
EDGES_STRAIGHT = """<edges>
  <edge id="ab" from="a" to="b" numLanes="1" speed="20"/>
</edges>"""

# a 4-arm crossing, 2 lanes per arm, traffic light in the middle
NODES_CROSS = """<nodes>
  <node id="c" x="0" y="0" type="traffic_light"/>
  <node id="w" x="-300" y="0" type="priority"/>
  <node id="e" x="300" y="0" type="priority"/>
  <node id="n" x="0" y="300" type="priority"/>
  <node id="s" x="0" y="-300" type="priority"/>
</nodes>"""
EDGES_CROSS = """<edges>
  <edge id="w_in" from="w" to="c" numLanes="2" speed="13.89"/>
  <edge id="c_w" from="c" to="w" numLanes="2" speed="13.89"/>
  <edge id="e_in" from="e" to="c" numLanes="2" speed="13.89"/>
  <edge id="c_e" from="c" to="e" numLanes="2" speed="13.89"/>
  <edge id="n_in" from="n" to="c" numLanes="2" speed="13.89"/>
  <edge id="c_n" from="c" to="n" numLanes="2" speed="13.89"/>
  <edge id="s_in" from="s" to="c" numLanes="2" speed="13.89"/>
  <edge id="c_s" from="c" to="s" numLanes="2" speed="13.89"/>
</edges>"""

EDGES_FOOTPATH = """<edges>
  <edge id="ab" from="a" to="b" numLanes="1" speed="2" allow="pedestrian"/>
</edges>"""


def _build(out_dir: str, name: str, nodes: str, edges: str) -> str:
    import sumolib

    nod = os.path.join(out_dir, f"{name}.nod.xml")
    edg = os.path.join(out_dir, f"{name}.edg.xml")
    net = os.path.join(out_dir, f"{name}.net.xml")
    with open(nod, "w") as f:
        f.write(nodes)
    with open(edg, "w") as f:
        f.write(edges)
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", nod, "-e", edg, "-o", net, "--no-turnarounds", "true",
                    "--no-warnings", "true"], check=True, capture_output=True)
    return net


@pytest.fixture(scope="session")
def nets(tmp_path_factory) -> dict[str, str]:
    d = str(tmp_path_factory.mktemp("nets"))
    return {
        "straight": _build(d, "straight", NODES_STRAIGHT, EDGES_STRAIGHT),
        "cross": _build(d, "cross", NODES_CROSS, EDGES_CROSS),
        "footpath": _build(d, "footpath", NODES_STRAIGHT, EDGES_FOOTPATH),
    }


@pytest.fixture(scope="session", autouse=True)
def _trace_cache(tmp_path_factory):
    """MomADv2's traced network is cached per test session, not in the user's ~/.cache (planner.traced)."""
    old = os.environ.get("COSIM_CACHE_DIR")
    os.environ["COSIM_CACHE_DIR"] = str(tmp_path_factory.mktemp("cosim-cache"))
    yield
    if old is None:
        os.environ.pop("COSIM_CACHE_DIR", None)
    else:
        os.environ["COSIM_CACHE_DIR"] = old
