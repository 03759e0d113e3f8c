"""Suites with SUMO configs ([[scenarios]] sumocfg = "...") and gzipped nets: readable ids, the config's
files and begin reach the run, bad configs are one-line suite errors."""

import gzip
import json
import shutil
import xml.etree.ElementTree as ET

import pytest

from cosim.batch.runner import Job
from cosim.batch.suite import load_suite
from cosim.cli import main
from cosim.errors import InputError


def _scenario(tmp_path, nets):
    d = tmp_path / "scn"
    d.mkdir()
    with open(nets["cross"], "rb") as f, gzip.open(d / "cross.net.xml.gz", "wb") as g:
        shutil.copyfileobj(f, g)
    (d / "r.rou.xml").write_text('<routes><route id="ego" edges="w_in c_e"/>'
                                 '<flow id="ns" begin="0" end="200" vehsPerHour="900" from="n_in" to="c_s"/></routes>')
    tl = ET.parse(nets["cross"]).getroot().find("tlLogic")
    tl_n = len(tl.find("phase").get("state"))
    (d / "red.add.xml").write_text(f'<additional><tlLogic id="{tl.get("id")}" programID="red" offset="0" type="static">'
                                   f'<phase duration="999" state="{"r" * tl_n}"/></tlLogic></additional>')
    (d / "rush.sumocfg").write_text('<configuration><input><net-file value="cross.net.xml.gz"/>'
                                    '<route-files value="r.rou.xml"/><additional-files value="red.add.xml"/></input>'
                                    '<time><begin value="4"/></time></configuration>')
    return d


def _suite(tmp_path, text):
    p = tmp_path / "s.toml"
    p.write_text(text)
    return str(p)


def test_sumocfg_block_ids_and_payload(nets, tmp_path):
    d = _scenario(tmp_path, nets)
    s = load_suite(_suite(tmp_path, f"""
seeds = [1]
seconds = 3
planners = ["cv"]
[[scenarios]]
sumocfg = "scn/rush.sumocfg"
[[scenarios]]
net = "scn/cross.net.xml.gz"
routes = ["scn/r.rou.xml", "generated"]
"""))
    ids = [t.id for t in s.tasks]
    assert ids == ["cross-rush-s1-3s/cv", "cross-r-s1-3s/cv", "cross-gen-s1-3s/cv"]  # net names without .net.xml.gz
    p = Job("k", "run", s.tasks[0].scenario, s.tasks[0]).payload()
    assert p["net"] == str(d / "cross.net.xml.gz") and p["routes"] == str(d / "r.rou.xml")
    assert p["additional"] == [str(d / "red.add.xml")] and p["begin_s"] == 4.0


def test_a_sumocfg_suite_runs_with_the_configs_inputs(nets, tmp_path):
    d = _scenario(tmp_path, nets)
    (d / "nosuch.add.xml").write_text('<additional><tlLogic id="nosuch" programID="x" offset="0" type="static">'
                                      '<phase duration="5" state="G"/></tlLogic></additional>')
    (d / "badtls.sumocfg").write_text('<configuration><n v="cross.net.xml.gz"/><a v="nosuch.add.xml"/></configuration>')
    suite = _suite(tmp_path, """
seeds = [1]
seconds = 6
warmup_s = 1
human = false
planners = ["cv"]
[[scenarios]]
sumocfg = ["scn/rush.sumocfg", "scn/badtls.sumocfg"]
""")
    out = tmp_path / "out"
    assert main(["batch", "--suite", suite, "--workers", "1", "--out", str(out), "--quiet"]) == 0
    recs = {r["id"]: r for r in (json.loads(x) for x in (out / "results.jsonl").read_text().splitlines())}
    ok, bad = recs["cross-rush-s1-6s-w1/cv"], recs["cross-badtls-s1-6s-w1/cv"]
    assert ok["status"] == "ok", ok
    detail = json.loads((out / "runs" / "cross-rush-s1-6s-w1" / "cv" / "scores.json").read_text())
    assert detail["network"] == "cross"
    assert 5.0 <= detail["closed_loop"]["time_s"][0] < 6.0  # the config's begin (4 s) + the suite's warm-up (1 s)
    # the config's additional files reach SUMO in the worker: a program for a light the net lacks is rejected
    assert bad["status"] == "failed" and "SUMO rejects the additional file" in bad["reason"], bad
    assert "nosuch.add.xml" in bad["reason"]


@pytest.mark.parametrize("text, expect", [
    ("[[scenarios]]\nsumocfg = 'scn/rush.sumocfg'\nnet = 'scn/cross.net.xml.gz'", "not both"),
    ("[[scenarios]]\nsumocfg = 'scn/absent.sumocfg'", "SUMO config file not found"),
    ("[[scenarios]]\nsumocfg = 'scn/broken.sumocfg'", "route-files names a missing file: gone.rou.xml"),
    ("[[scenarios]]\nsumocfg = 'scn/slow.sumocfg'", "step-length 1 s is not supported"),
])
def test_bad_sumocfg_blocks(nets, tmp_path, text, expect):
    d = _scenario(tmp_path, nets)
    (d / "broken.sumocfg").write_text('<configuration><n v="cross.net.xml.gz"/><r v="gone.rou.xml"/></configuration>')
    (d / "slow.sumocfg").write_text('<configuration><n v="cross.net.xml.gz"/><step-length v="1"/></configuration>')
    with pytest.raises(InputError) as e:
        load_suite(_suite(tmp_path, text))
    assert expect in str(e.value) and "\n" not in str(e.value)
