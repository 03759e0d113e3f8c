"""Bad input: one line naming the problem, exit code 2, no traceback, nothing computed lost."""

import os
import subprocess
import sys

import pytest

from cosim.cli import main

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return str(p)


def _run(args, capsys):
    rc = main(args)
    err = capsys.readouterr().err.strip().splitlines()
    return rc, err


@pytest.mark.parametrize("case", ["missing_net", "malformed_net", "not_a_net", "no_drivable_lane",
                                  "routes_unknown_edge", "ego_route_unconnected", "malformed_routes",
                                  "missing_routes", "unknown_planner", "bad_user_planner"])
def test_bad_input_is_one_line_and_exit_2(case, nets, tmp_path, capsys):
    net, extra = nets["cross"], []
    expect = {
        "missing_net": "not found", "malformed_net": "malformed network XML", "not_a_net": "not a SUMO network",
        "no_drivable_lane": "no lane that passenger cars", "routes_unknown_edge": "names edge 'ghost'",
        "ego_route_unconnected": "not connected", "malformed_routes": "malformed routes XML",
        "missing_routes": "routes file not found", "unknown_planner": "unknown planner 'nope'",
        "bad_user_planner": "cannot load planner",
    }[case]
    planner = "idm"
    if case == "missing_net":
        net = str(tmp_path / "absent.net.xml")
    elif case == "malformed_net":
        net = _write(tmp_path, "bad.net.xml", "<net><edge id='x'></net>")
    elif case == "not_a_net":
        net = _write(tmp_path, "routes.net.xml", "<routes/>")
    elif case == "no_drivable_lane":
        net = nets["footpath"]
    elif case == "routes_unknown_edge":
        extra = ["--routes", _write(tmp_path, "r.rou.xml", '<routes><route id="r" edges="w_in ghost"/></routes>')]
    elif case == "ego_route_unconnected":
        extra = ["--routes", _write(tmp_path, "r.rou.xml", '<routes><route id="ego" edges="w_in c_w"/></routes>')]
    elif case == "malformed_routes":
        extra = ["--routes", _write(tmp_path, "r.rou.xml", "<routes><route id=")]
    elif case == "missing_routes":
        extra = ["--routes", str(tmp_path / "none.rou.xml")]
    elif case == "unknown_planner":
        planner = "nope"
    elif case == "bad_user_planner":
        planner = "tests/planners_for_tests.py:DoesNotExist"
    rc, err = _run(["sim", "--net", net, "--planner", planner, "--seconds", "2", "--out", str(tmp_path / "run"),
                    "--quiet"] + extra, capsys)
    assert rc == 2
    assert len(err) == 1 and err[0].startswith("cosim: error:") and expect in err[0], err


def test_nan_planner_exits_2_and_keeps_the_rollout(nets, tmp_path):
    out = tmp_path / "run"
    r = subprocess.run([sys.executable, "-m", "cosim", "sim", "--net", nets["cross"], "--seconds", "10", "--warmup", "0",
                        "--planner", "tests/planners_for_tests.py:NaNAfterTwoFrames", "--out", str(out), "--quiet"],
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "NaN" in lines[0] and "frame 2" in lines[0]
    assert (out / "rollout.npz").exists() and (out / "summary.json").exists()


def test_a_planner_that_raises_exits_2_in_one_line_and_keeps_the_rollout(nets, tmp_path):
    """A user's planner with a bug: its exception ends the rollout as a NaN plan does (one line naming the planner,
    the frame and the exception, exit code 2), and what was computed before is written and scored."""
    out = tmp_path / "run"
    r = subprocess.run([sys.executable, "-m", "cosim", "sim", "--net", nets["cross"], "--seconds", "10", "--warmup", "0",
                        "--planner", "tests/planners_for_tests.py:RaisesAtFrameThree", "--out", str(out), "--quiet"],
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "raised ZeroDivisionError" in lines[0] and "frame 3" in lines[0], lines
    assert (out / "rollout.npz").exists() and (out / "summary.json").exists() and (out / "scores.json").exists()
    assert "ZeroDivisionError" in (out / "error.txt").read_text() and "error.txt" in lines[0]


def test_help_explains_itself():
    r = subprocess.run([sys.executable, "-m", "cosim", "sim", "--help"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0 and "--planner" in r.stdout and "randomTrips" in r.stdout


def test_score_plan_cli_scores_a_json_scene_and_rejects_bad_ones(tmp_path):
    import json

    scene = os.path.join(ROOT, "tests", "scoring", "scenes", "stopped_car.json")
    r = subprocess.run([sys.executable, "-m", "cosim", "score-plan", "--scene", scene, "--out", str(tmp_path / "o.json")],
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["subscores"]["nc"] == 0.0 and out["epdms"] == 0.0  # driving into a stopped car
    assert json.load(open(tmp_path / "o.json")) == out
    bad = tmp_path / "bad.json"
    bad.write_text('{"map": 1}')
    r = subprocess.run([sys.executable, "-m", "cosim", "score-plan", "--scene", str(bad)], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr


def test_a_closed_output_pipe_does_not_lose_the_scores(nets, tmp_path):
    """`cosim sim ... | head -1`: once the reader has gone, the command still scores and writes its files (it used
    to end on a BrokenPipeError at its next print, before scoring) and exits 0."""
    out = tmp_path / "run"
    p = subprocess.Popen([sys.executable, "-m", "cosim", "sim", "--net", nets["cross"], "--seconds", "3", "--warmup",
                          "0", "--planner", "idm", "--out", str(out), "--quiet"], cwd=ROOT, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    assert p.stdout.readline().startswith("cosim sim:")
    p.stdout.close()  # what `head -1` does after its line
    err = p.stderr.read()
    assert p.wait(timeout=120) == 0, err
    assert "Traceback" not in err and "BrokenPipe" not in err
    assert (out / "scores.json").exists() and (out / "rollout.mcap").exists()


def test_the_fast_exit_joins_threads_runs_exit_handlers_and_keeps_the_status(tmp_path):
    """cosim.cli.exit_now skips only the interpreter's teardown: a non-daemon thread still finishes, the atexit
    handlers still run (the recorder's crash-safety close is one), buffered output is flushed, the status is kept."""
    code = ("import atexit, sys, threading, time\n"
            "from cosim.cli import exit_now\n"
            f"d = {str(tmp_path)!r}\n"
            "atexit.register(lambda: open(d + '/atexit', 'w').write('ran'))\n"
            "def late():\n"
            "    time.sleep(0.3)\n"
            "    open(d + '/thread', 'w').write('done')\n"
            "threading.Thread(target=late).start()\n"
            "sys.stdout.write('buffered, no newline')\n"
            "exit_now(3)\n")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}  # stdout block-buffered, as usual
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, env=env)
    assert r.returncode == 3, r.stderr
    assert r.stdout == "buffered, no newline"
    assert (tmp_path / "atexit").read_text() == "ran" and (tmp_path / "thread").read_text() == "done"
