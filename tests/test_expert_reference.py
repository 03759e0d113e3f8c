"""The expert reference driven beside the rollout (cosim.expert_reference) is the expert a sequential run
drives, its failures come back as one line, and `cosim sim` scores the same either way."""

import json
import math
import os

import numpy as np
import pytest

from cosim.cli import main
from cosim.errors import InputError
from cosim.expert_reference import ExpertReference
from cosim.map import load_map
from cosim.scoring.config import ScorerConfig
from cosim.session import ScenarioSpec, run_scenario

ROUTES = '<routes><route id="ego" edges="w_in c_n"/></routes>'


@pytest.fixture
def spec(nets, tmp_path):
    routes = tmp_path / "lt.rou.xml"
    routes.write_text(ROUTES)
    return ScenarioSpec(nets["cross"], str(routes), seconds=12.0, seed=3, warmup_s=5.0)


def test_the_forked_expert_is_the_sequential_expert(spec, nets, tmp_path, monkeypatch):
    import tempfile

    scratch = tmp_path / "scratch"
    scratch.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(scratch))  # inherited by the fork
    m = load_map(nets["cross"])
    beside = ExpertReference(spec, m)  # forked before this process starts SUMO, as cosim sim does
    _, _, here = run_scenario(spec, "expert", str(tmp_path / "seq"), m)
    there = beside.result()
    assert len(here.times_s) == len(there.times_s) > 100
    np.testing.assert_array_equal(np.asarray(there.ego), np.asarray(here.ego))
    np.testing.assert_array_equal(there.progress_m, here.progress_m)
    assert [len(a) for a in there.agents] == [len(a) for a in here.agents]
    assert os.listdir(scratch) == []  # the child's generated traffic is removed with its folder


@pytest.mark.parametrize("defer", [False, True])
def test_the_frames_scored_beside_are_the_scorings_own(spec, nets, tmp_path, defer, monkeypatch):
    """The log streamed to the child as the rollout goes comes back scored: the EP reference plans, the
    expert's verdicts and both views of every scored frame, bit for bit what the scoring computes itself.
    defer: the child scores nothing before the end, so this process takes the last frames (the tail split)."""
    from cosim.evaluation.frames import _reference_plans, expert_verdicts, score_frames

    import cosim.evaluation.beside as er

    m = load_map(nets["cross"])
    if defer:
        monkeypatch.setattr(er, "CHUNK", 3)  # both processes take a few chunks each (the fork inherits it)
    beside = ExpertReference(spec, m, defer=defer)
    _, _, log = run_scenario(spec, "idm", str(tmp_path / "r"), m, observers=(beside.observer,))
    beside.finish(log)
    expert = beside.result()
    frames = [f for f in log.frames if f.step + 40 < len(log.ego)]
    steps = np.array([f.step for f in frames])
    done = beside.beside
    assert done is not None and len(done["references"]) == len(frames) > 10
    assert 0 <= done["split"] <= len(frames) - (3 if defer else 0)  # [split, n): this process's share
    want = _reference_plans(log, m, frames, steps, ScorerConfig())
    for got, w in zip(done["references"], want):
        np.testing.assert_array_equal(got, w)
    hum, has = expert_verdicts(log, expert, m, steps, ScorerConfig())
    assert has.sum() > 10
    np.testing.assert_array_equal(done["verdicts"][1], has)
    for k, v in hum.items():
        np.testing.assert_array_equal(done["verdicts"][0][k], v, err_msg=k)
    here = score_frames(log, m, expert)
    there = score_frames(log, m, expert, references=done["references"], verdicts=done["verdicts"], blocks=done["blocks"])
    assert len(done["blocks"]["ps"]["nc"]) == len(frames)
    for view in ("pseudo_sim", "closed_loop"):
        for k, v in here[view].items():
            if isinstance(v, np.ndarray):
                np.testing.assert_array_equal(there[view][k], v, err_msg=f"{view} {k}")
    np.testing.assert_array_equal(done["blocks"]["plan_states"].shape, (len(frames), 41, 11))


def test_a_failing_expert_is_one_line_in_the_parent(spec, nets, tmp_path):
    bad = tmp_path / "bad.rou.xml"
    bad.write_text('<routes><route id="ego" edges="no_such_edge"/></routes>')
    beside = ExpertReference(ScenarioSpec(nets["cross"], str(bad), 5.0, 0, 0.0), load_map(nets["cross"]))
    with pytest.raises(InputError, match="the expert reference failed: ") as e:
        beside.result()
    assert "\n" not in str(e.value)


def test_cancel_stops_the_child(spec, nets):
    beside = ExpertReference(ScenarioSpec(spec.net, spec.routes, 600.0, 0, 5.0), load_map(nets["cross"]))
    beside.cancel()
    assert not beside._proc.is_alive() and not os.path.exists(beside._tmp)


def _scores(path):
    with open(path) as f:
        s = json.load(f)
    s.pop("summary", None)  # wall-clock figures
    return s


def _same(a, b) -> bool:
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    return a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b))


def test_cosim_sim_scores_the_same_beside_and_serial(spec, tmp_path, capsys):
    runs = {}
    for mode in ("beside", "serial"):
        out = tmp_path / mode
        argv = ["sim", "--net", spec.net, "--routes", spec.routes, "--planner", "idm", "--seconds", "12", "--warmup", "5",
                "--seed", "3", "--no-record", "--out", str(out)] + (["--serial"] if mode == "serial" else [])
        assert main(argv) == 0
        runs[mode] = _scores(out / "scores.json")
    text = capsys.readouterr().out
    assert "expert reference (beside the rollout" in text and "expert reference " in text
    assert runs["beside"]["human_filter"] and _same(runs["beside"], runs["serial"])


def test_generated_traffic_is_generated_once_and_is_randomtrips_own(nets, tmp_path, monkeypatch, capsys):
    """Without routes, `cosim sim` starts randomTrips before its imports (cosim.random_trips) and both processes
    copy its files: neither generates again (a generation here or in the forked child fails this test), the run
    folder holds what randomTrips itself writes for that seed (its header naming the run folder), and the scores
    are the serial run's."""
    import cosim.traffic as traffic
    from cosim.random_trips import GENERATED

    ref = tmp_path / "ref"
    ref.mkdir()
    traffic.generate_traffic(nets["cross"], str(ref), 3, 12.0)

    def no_second_generation(*a, **k):
        raise AssertionError("traffic generated a second time")

    monkeypatch.setattr(traffic, "generate_traffic", no_second_generation)
    runs = {}
    for mode in ("beside", "serial"):
        out = tmp_path / mode
        argv = ["sim", "--net", nets["cross"], "--planner", "idm", "--seconds", "12", "--warmup", "5",
                "--seed", "3", "--no-record", "--out", str(out)] + (["--serial"] if mode == "serial" else [])
        assert main(argv) == 0
        runs[mode] = _scores(out / "scores.json")
    assert "expert reference (beside the rollout" in capsys.readouterr().out
    assert runs["beside"]["human_filter"] and _same(runs["beside"], runs["serial"])
    for name in GENERATED:
        got, want = (tmp_path / "beside" / name).read_text(), (ref / name).read_text()
        assert os.path.join(str(tmp_path / "beside"), name) in got and "cosim-traffic-" not in got
        assert got.rsplit("-->", 1)[1] == want.rsplit("-->", 1)[1]  # the same traffic after the tools' headers
