"""Helpers for the batch tests: tiny suites on the test nets (tests/conftest.py builds them), 6 s rollouts."""

import json
import os

from cosim.cli import main

HERE = os.path.dirname(os.path.abspath(__file__))

ROUTES_CROSS = """<routes>
  <route id="ego" edges="w_in c_e"/>
  <flow id="ns" begin="0" end="200" vehsPerHour="900" from="n_in" to="c_s"/>
  <flow id="ew" begin="0" end="200" vehsPerHour="600" from="e_in" to="c_w"/>
  <flow id="we" begin="0" end="200" vehsPerHour="600" from="w_in" to="c_e"/>
</routes>
"""


def _toml_planner(p):
    if isinstance(p, str):
        return json.dumps(p)
    return "{" + ", ".join(f"{k} = {json.dumps(v)}" for k, v in p.items()) + "}"


def misbehaving(cls):
    """A planner of batch_planners.py, as a suite entry."""
    return {"spec": f"{HERE}/batch_planners.py:{cls}", "label": cls.lower()}


def write_suite(d, nets, planners, seeds=(1, 2), human=True, timeout_s=60, extra_blocks=""):
    d = str(d)
    os.makedirs(d, exist_ok=True)
    routes = os.path.join(d, "cross.rou.xml")
    with open(routes, "w") as f:
        f.write(ROUTES_CROSS)
    path = os.path.join(d, "suite.toml")
    with open(path, "w") as f:
        f.write(f"""name = "tiny"
seconds = 6
warmup_s = 2
seeds = {list(seeds)}
human = {str(human).lower()}
timeout_s = {timeout_s}
planners = [{", ".join(_toml_planner(p) for p in planners)}]

[[scenarios]]
net = "{nets['cross']}"
routes = "{routes}"
{extra_blocks}""")
    return path


def batch(suite, out, *args):
    return main(["batch", "--suite", suite, "--out", str(out), "--quiet", *args])


def records(out):
    from cosim.batch.results import read_records

    return read_records(os.path.join(str(out), "results.jsonl"))


def stable(recs):
    """Records without the wall-clock timings, by id."""
    return {r["id"]: {k: v for k, v in r.items() if k != "timing"} for r in recs}


