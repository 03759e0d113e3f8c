"""The inputs SUMO users already have (issue 15 part 2): gzipped nets and routes, .sumocfg files,
additional files (a traffic-light program that really changes the lights), taking over a vehicle of
the demand as the ego (--ego-id), and one-line errors (exit 2) for each bad input."""

import gzip
import json
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from cosim.cli import main
from cosim.vehicle import PACIFICA

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
QUICK = ["--planner", "cv", "--warmup", "0", "--no-human", "--no-score", "--no-record", "--quiet"]

# every vehicle of the demand in departure order (SUMO ignores an unsorted routes file's later entries)
ROUTES = """<routes>
  <route id="ego" edges="w_in c_e"/>
  <vehicle id="lead" depart="0" departPos="20" departSpeed="0"><route edges="s_in c_n"/></vehicle>
  <vehicle id="v1" depart="4" departPos="20" departSpeed="0"><route edges="s_in c_n"/></vehicle>
  <vehicle id="late" depart="5000"><route edges="n_in c_s"/></vehicle>
</routes>
"""


def _gz(src: str, dst: str) -> str:
    with open(src, "rb") as f, gzip.open(dst, "wb") as g:
        shutil.copyfileobj(f, g)
    return dst


def _run(args, capsys):
    rc = main(args)
    out = capsys.readouterr()
    return rc, out.err.strip().splitlines()


def _tls_program(net: str, state_char: str) -> str:
    """A one-phase program for the net's only traffic light, every link `state_char`."""
    tl = ET.parse(net).getroot().find("tlLogic")
    n = len(tl.find("phase").get("state"))
    return (f'<additional><tlLogic id="{tl.get("id")}" programID="mine" offset="0" type="static">'
            f'<phase duration="1000" state="{state_char * n}"/></tlLogic></additional>')


def test_gzipped_net_and_routes_run_end_to_end(nets, tmp_path, capsys, monkeypatch):
    net = _gz(nets["cross"], str(tmp_path / "cross.net.xml.gz"))
    (tmp_path / "r.rou.xml").write_text(ROUTES)
    routes = _gz(str(tmp_path / "r.rou.xml"), str(tmp_path / "demand.rou.xml.gz"))
    os.remove(tmp_path / "r.rou.xml")
    monkeypatch.chdir(tmp_path)
    rc, err = _run(["sim", "--net", net, "--routes", routes, "--seconds", "3"] + QUICK, capsys)
    assert rc == 0, err
    (run,) = os.listdir(tmp_path / "runs")
    assert run.startswith("cross-cv-s0-")  # the net's name without .net.xml.gz
    cfg = json.loads((tmp_path / "runs" / run / "config.json").read_text())
    assert cfg["ego_route"] == ["w_in", "c_e"] and cfg["routes"] == routes  # the ego route read from the gzipped file
    z = np.load(tmp_path / "runs" / run / "rollout.npz")
    assert z["times_s"][-1] - z["times_s"][0] == pytest.approx(3.0)


def test_replay_rescores_a_recording_of_a_gzipped_net(nets, tmp_path, capsys):
    net = _gz(nets["cross"], str(tmp_path / "cross.net.xml.gz"))
    out = tmp_path / "run"
    rc, err = _run(["sim", "--net", net, "--planner", "idm", "--seconds", "4", "--warmup", "5", "--no-human",
                    "--quiet", "--out", str(out)], capsys)
    assert rc == 0, err
    rc = main(["replay", str(out / "rollout.mcap"), "--rescore"])
    printed = capsys.readouterr()
    assert rc == 0, printed.err
    assert "identical to" in printed.out and "DIFFERS" not in printed.err
    from cosim.recording.reader import load_recording
    from cosim.recording.writer import sha256_file

    run = load_recording(str(out / "rollout.mcap"), with_map=False).meta["cosim.run"]
    assert run["net"] == net and run["net_sha256"] == sha256_file(net)  # the bytes as stored (compressed)


def _layout(nets, tmp_path, cfg_body: str) -> str:
    """scenario/net/cross.net.xml.gz, scenario/demand/r.rou.xml, scenario/cfg/s.sumocfg with cfg_body."""
    for d in ("net", "demand", "cfg"):
        (tmp_path / "scenario" / d).mkdir(parents=True, exist_ok=True)
    _gz(nets["cross"], str(tmp_path / "scenario/net/cross.net.xml.gz"))
    (tmp_path / "scenario/demand/r.rou.xml").write_text(ROUTES)
    (tmp_path / "scenario/demand/types.add.xml").write_text(
        '<additional><vType id="slowcar" maxSpeed="5"/></additional>')
    cfg = tmp_path / "scenario/cfg/s.sumocfg"
    cfg.write_text(f"<configuration>{cfg_body}</configuration>")
    return str(cfg)


LONG = ('<input><net-file value="../net/cross.net.xml.gz"/><route-files value="../demand/r.rou.xml"/>'
        '<additional-files value="../demand/types.add.xml"/></input>'
        '<time><begin value="7"/><step-length value="0.1"/><end value="99"/></time>'
        '<processing><time-to-teleport value="300"/></processing>')
SHORT = ('<input><n v="../net/cross.net.xml.gz"/><r v="../demand/r.rou.xml"/><a v="../demand/types.add.xml"/></input>'
         '<time><b v="0:00:07"/></time>')


@pytest.mark.parametrize("body", [LONG, SHORT], ids=["long", "short"])
def test_sumocfg_paths_are_relative_to_the_config(body, nets, tmp_path, capsys, monkeypatch):
    cfg = _layout(nets, tmp_path, body)
    monkeypatch.chdir(tmp_path)  # ../net, ../demand from here are not there: only the config's folder works
    out = tmp_path / "run"
    rc, err = _run(["sim", "--sumocfg", cfg, "--seconds", "2", "--warmup", "3", "--out", str(out)] + QUICK[4:]
                   + ["--planner", "cv"], capsys)
    assert rc == 0, err
    c = json.loads((out / "config.json").read_text())
    sc = tmp_path / "scenario"
    assert c["net"] == str(sc / "net/cross.net.xml.gz") and c["routes"] == str(sc / "demand/r.rou.xml")
    assert c["additional"] == [str(sc / "demand/types.add.xml")] and c["begin_s"] == 7.0
    assert c["ego_route"] == ["w_in", "c_e"]
    t0 = float(np.load(out / "rollout.npz")["times_s"][0])
    assert 10.0 <= t0 <= 11.0  # the warm-up (3 s) starts at the config's begin (7 s)


def test_command_line_options_win_over_the_config(nets, tmp_path, capsys):
    cfg = _layout(nets, tmp_path, LONG)
    (tmp_path / "other.rou.xml").write_text('<routes><route id="ego" edges="n_in c_s"/></routes>')
    out = tmp_path / "run"
    rc, err = _run(["sim", "--sumocfg", cfg, "--net", nets["cross"], "--routes", str(tmp_path / "other.rou.xml"),
                    "--begin", "2", "--seconds", "2", "--out", str(out)] + QUICK, capsys)
    assert rc == 0, err
    c = json.loads((out / "config.json").read_text())
    assert c["net"] == nets["cross"] and c["ego_route"] == ["n_in", "c_s"] and c["begin_s"] == 2.0
    assert c["additional"] == [str(tmp_path / "scenario/demand/types.add.xml")]  # not overridden: the config's
    # an option given on the command line replaces the config's, which is then not even looked at (as in SUMO)
    (tmp_path / "scenario/cfg/gone.sumocfg").write_text('<configuration><n v="../net/cross.net.xml.gz"/>'
                                                        '<r v="gone.rou.xml"/></configuration>')
    rc, err = _run(["sim", "--sumocfg", str(tmp_path / "scenario/cfg/gone.sumocfg"), "--routes",
                    str(tmp_path / "other.rou.xml"), "--seconds", "2", "--out", str(tmp_path / "run2")] + QUICK, capsys)
    assert rc == 0, err


def _tls_states(out) -> set:
    return set(str(s) for s in np.load(out / "rollout.npz")["tls"])


def test_a_traffic_light_program_changes_the_lights(nets, tmp_path, capsys):
    (tmp_path / "allred.add.xml").write_text(_tls_program(nets["cross"], "r"))
    shutil.copy(nets["cross"], tmp_path / "cross.net.xml")
    cfg = tmp_path / "s.sumocfg"
    cfg.write_text('<configuration><input><net-file value="cross.net.xml"/>'
                   '<additional-files value="allred.add.xml"/></input></configuration>')
    n = len(_tls_program(nets["cross"], "r").split('state="')[1].split('"')[0])
    rc, err = _run(["sim", "--sumocfg", str(cfg), "--seconds", "20", "--out", str(tmp_path / "prog")] + QUICK, capsys)
    assert rc == 0, err
    rc, err = _run(["sim", "--net", str(tmp_path / "cross.net.xml"), "--seconds", "20", "--out",
                    str(tmp_path / "default")] + QUICK, capsys)
    assert rc == 0, err
    assert _tls_states(tmp_path / "prog") == {"r" * n}  # SUMO switched to the loaded program, all red
    assert any("G" in s or "g" in s for s in _tls_states(tmp_path / "default"))  # the net's own program has green
    # the same program through --additional (a comma list, with a second harmless file)
    (tmp_path / "types.add.xml").write_text('<additional><vType id="x"/></additional>')
    rc, err = _run(["sim", "--net", str(tmp_path / "cross.net.xml"), "--additional",
                    f"{tmp_path / 'types.add.xml'},{tmp_path / 'allred.add.xml'}", "--seconds", "5",
                    "--out", str(tmp_path / "opt")] + QUICK, capsys)
    assert rc == 0, err
    assert _tls_states(tmp_path / "opt") == {"r" * n}


def _lane_point(net: str, lane: str, pos: float) -> np.ndarray:
    import sumolib

    shape = np.array(sumolib.net.readNet(net).getLane(lane).getShape())
    d = np.linalg.norm(shape[1] - shape[0])
    return shape[0] + (shape[1] - shape[0]) * pos / d


@pytest.mark.parametrize("planner", ["cv", "expert"])
def test_ego_id_takes_over_a_vehicle_of_the_demand(planner, nets, tmp_path, capsys):
    (tmp_path / "r.rou.xml").write_text(ROUTES)
    out = tmp_path / "run"
    rc, err = _run(["sim", "--net", nets["cross"], "--routes", str(tmp_path / "r.rou.xml"), "--ego-id", "v1",
                    "--seconds", "4", "--out", str(out)] + QUICK[2:] + ["--planner", planner], capsys)
    assert rc == 0, err
    c = json.loads((out / "config.json").read_text())
    assert c["ego_route"] == ["s_in", "c_n"] and c["ego_id"] == "v1"  # v1's route, not the file's "ego" route
    z = np.load(out / "rollout.npz")
    assert 4.0 <= z["times_s"][0] <= 4.3  # from its departure (4 s)
    x, y, yaw = z["ego"][0][:3]
    front = np.array([x, y]) + PACIFICA.front_length_m * np.array([np.cos(yaw), np.sin(yaw)])
    assert np.linalg.norm(front - _lane_point(nets["cross"], "s_in_0", 20.0)) < 0.5  # where v1 departed (departPos 20)
    # v1 is the ego, not also an agent: the only agent near it is the leader, metres ahead
    counts = z["agent_counts"]
    assert counts.max() >= 1
    starts = np.concatenate([[0], np.cumsum(counts)])
    for i in range(len(counts)):
        xy = z["agent_xy"][starts[i]:starts[i + 1]]
        if len(xy):
            assert np.linalg.norm(xy - z["ego"][i][:2], axis=1).min() > 5.0, i


def test_takeover_time_and_the_rest_of_the_route(nets, tmp_path, capsys):
    (tmp_path / "r.rou.xml").write_text(ROUTES)
    (tmp_path / "green.add.xml").write_text(_tls_program(nets["cross"], "G"))  # v1 crosses without stopping
    out = tmp_path / "run"
    rc, err = _run(["sim", "--net", nets["cross"], "--routes", str(tmp_path / "r.rou.xml"), "--ego-id", "v1",
                    "--additional", str(tmp_path / "green.add.xml"), "--takeover-s", "35", "--seconds", "2",
                    "--out", str(out)] + QUICK, capsys)
    assert rc == 0, err
    z = np.load(out / "rollout.npz")
    assert 35.0 <= z["times_s"][0] <= 35.2
    # by 35 s v1 has crossed the junction: the ego route is what remains of its route, from its route index
    assert json.loads((out / "config.json").read_text())["ego_route"] == ["c_n"]
    assert z["ego"][0][1] > _lane_point(nets["cross"], "c_n_0", 20.0)[1]


BAD = {
    "cfg_missing_net": ("cfg", '<input><net-file value="absent.net.xml"/></input>',
                        "net-file names a missing file: absent.net.xml"),
    "cfg_missing_routes": ("cfg", '<input><net-file value="cross.net.xml"/><route-files value="r.rou.xml, gone.rou.xml"/>'
                           '</input>', "route-files names a missing file: gone.rou.xml"),
    "cfg_missing_additional": ("cfg", '<input><n v="cross.net.xml"/><a v="nope.add.xml"/></input>',
                               "additional-files names a missing file: nope.add.xml"),
    "cfg_step_length": ("cfg", '<input><n v="cross.net.xml"/></input><time><step-length value="0.5"/></time>',
                        "step-length 0.5 s is not supported"),
    "cfg_no_net": ("cfg", '<input><r v="r.rou.xml"/></input>', "names no net-file"),
    "cfg_malformed": ("cfg", '<input><n v="cross.net.xml"/>', "malformed SUMO config XML"),
    "additional_rejected": ("args", ["--additional", "{d}/bad.add.xml"], "SUMO rejects the additional file"),
    "additional_missing": ("args", ["--additional", "{d}/absent.add.xml"], "additional file not found"),
    "ego_not_in_demand": ("args", ["--routes", "{d}/r.rou.xml", "--ego-id", "ghost"], "--ego-id ghost: no vehicle"),
    "ego_never_departs": ("args", ["--routes", "{d}/r.rou.xml", "--ego-id", "late"], "never departed"),
    "ego_left_before": ("args", ["--routes", "{d}/r.rou.xml", "--ego-id", "lead", "--takeover-s", "300"],
                        "left the simulation"),
    "takeover_without_ego": ("args", ["--takeover-s", "3"], "--takeover-s needs --ego-id"),
    "ego_and_scenario": ("args", ["--routes", "{d}/r.rou.xml", "--ego-id", "v1", "--scenario", "cut-in"],
                         "cannot be combined with --ego-id"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_bad_sumo_inputs_are_one_line_and_exit_2(case, nets, tmp_path, capsys):
    kind, what, expect = BAD[case]
    d = str(tmp_path)
    shutil.copy(nets["cross"], tmp_path / "cross.net.xml")
    (tmp_path / "r.rou.xml").write_text(ROUTES)
    (tmp_path / "bad.add.xml").write_text(  # a program for a traffic light the net lacks
        '<additional><tlLogic id="nosuch" programID="x" offset="0" type="static"><phase duration="5" state="G"/>'
        '</tlLogic></additional>')
    if kind == "cfg":
        (tmp_path / "s.sumocfg").write_text(f"<configuration>{what}</configuration>")
        args = ["--sumocfg", str(tmp_path / "s.sumocfg")]
    else:
        args = ["--net", str(tmp_path / "cross.net.xml")] + [a.format(d=d) for a in what]
    rc, err = _run(["sim", *args, "--seconds", "2", "--out", str(tmp_path / "run")] + QUICK, capsys)
    assert rc == 2
    assert len(err) == 1 and err[0].startswith("cosim: error:") and expect in err[0], err


def test_a_rejected_additional_file_is_one_line_on_the_real_stderr(nets, tmp_path):
    """SUMO writes its own error lines to the process's stderr; the CLI keeps them off it."""
    (tmp_path / "bad.add.xml").write_text(
        '<additional><busStop id="b" lane="ghost_0" startPos="1" endPos="20"/></additional>')
    r = subprocess.run([sys.executable, "-m", "cosim", "sim", "--net", nets["cross"], "--additional",
                        str(tmp_path / "bad.add.xml"), "--seconds", "2", "--out", str(tmp_path / "run")] + QUICK,
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("cosim: error: SUMO rejects the additional file"), r.stderr
    assert "bad.add.xml" in lines[0] and "ghost_0" in lines[0]


def test_help_documents_the_sumo_inputs():
    r = subprocess.run([sys.executable, "-m", "cosim", "sim", "--help"], cwd=ROOT, capture_output=True, text=True)
    for opt in ("--sumocfg", "--additional", "--ego-id", "--takeover-s", "--begin", ".net.xml.gz", "step-length"):
        assert opt in r.stdout, opt
