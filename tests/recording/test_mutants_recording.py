"""Replay details a user relies on: `replay --rescore` compares exactly (no rounding), and the light
states read back from an MCAP are those of the same instant of the recorded rollout."""

import json
import os

import pytest

from cosim.map import load_map
from cosim.recording import Recorder
from cosim.recording.reader import load_recording

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def _nudge_hidden_by_3_decimals(v: float, delta: float) -> float:
    """v moved by delta in the direction that keeps round(., 3) unchanged (a 3-decimal comparison would miss it)."""
    w = v - delta if v > round(v, 3) else v + delta
    assert round(w, 3) == round(v, 3) and w != v
    return w


@pytest.mark.parametrize("delta", [4e-4, 3e-5, 2e-6])
def test_replay_rescore_reports_a_difference_in_the_4th_to_6th_decimal(sim_run, tmp_path, capsys, delta):
    from cosim.cli import main

    with open(os.path.join(sim_run, "scores.json")) as f:
        s = json.load(f)
    s["epdms"] = _nudge_hidden_by_3_decimals(float(s["epdms"]), delta)
    bad = tmp_path / "scores.json"
    bad.write_text(json.dumps(s))
    capsys.readouterr()
    assert main(["replay", os.path.join(sim_run, "rollout.mcap"), "--rescore", "--scores", str(bad)]) == 1
    err = capsys.readouterr().err
    assert "DIFFERS from " + str(bad) in err and "/epdms" in err


def test_replay_rescore_reports_a_tiny_difference_deep_in_the_per_frame_scores(sim_run, tmp_path, capsys):
    from cosim.cli import main

    with open(os.path.join(sim_run, "scores.json")) as f:
        s = json.load(f)
    per_frame = s["closed_loop"]["per_frame"]["epdms"]
    per_frame[0] = _nudge_hidden_by_3_decimals(float(per_frame[0]), 5e-6)
    bad = tmp_path / "scores.json"
    bad.write_text(json.dumps(s))
    assert main(["replay", os.path.join(sim_run, "rollout.mcap"), "--rescore", "--scores", str(bad)]) == 1
    assert "/closed_loop/per_frame/epdms" in capsys.readouterr().err


@pytest.fixture(scope="module")
def arterial_recording(tmp_path_factory):
    """12 s of idm on the arterial (3 signals, offsets 0/20/40 s, cycle 66 s) from t = 26 s: J1 leaves its
    30 s arterial green and J3 its side-street green inside the window, so the lights change several times."""
    from cosim.session import ScenarioSpec, run_scenario

    net = os.path.join(ROOT, "networks", "arterial.net.xml")
    out = str(tmp_path_factory.mktemp("arterial"))
    m = load_map(net)
    spec = ScenarioSpec(net, os.path.join(ROOT, "routes", "arterial.rou.xml"), 12.0, 0, 26.0)
    path = os.path.join(out, "rollout.mcap")
    rec = Recorder(path, m, spec, "idm")
    _, _, log = run_scenario(spec, "idm", out, m, (rec,))
    rec.end_rollout(log)
    rec.close(None)
    return path, log


def test_replayed_light_states_match_the_rollout_at_every_instant(arterial_recording):
    path, log = arterial_recording
    changes = [i for i in range(1, len(log.tls)) if log.tls[i] != log.tls[i - 1]]
    assert len(changes) >= 3  # the scenario really exercises light changes
    r = load_recording(path, with_map=False).planner
    assert r.times_s == log.times_s
    assert len(r.tls) == len(log.tls)
    for i, (got, want) in enumerate(zip(r.tls, log.tls)):
        assert got == want, f"instant {i} (t = {log.times_s[i]:.1f} s)"
