"""Closed-loop checkpoint selection (planner.closed_loop, planner.train --cl-suite): the training keeps the
candidate that drives best, not the one with the lowest validation L2."""

import json
import os

import pytest
import torch

import planner.closed_loop as cl
from planner.train import main
from tests.planner.test_train_resume import ARGS, _data

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _rec(status="ok", epdms=0.8, end="route completed", at_fault=0, **sub):
    m = None if status != "ok" else {"epdms": epdms, "at_fault_collisions": at_fault, **sub}
    return {"status": status, "end_reason": end, "metrics": m}


def test_summarize_counts_a_failed_run_as_zero_and_flags_early_ends():
    s = cl.summarize([_rec(epdms=0.9, nc=1.0, dac=1.0), _rec(epdms=0.6, end="left the road", at_fault=1, nc=0.5),
                      _rec(status="failed", end=None), _rec(epdms=0.5, end="time limit reached")])
    assert s.runs == 4
    assert s.epdms == pytest.approx((0.9 + 0.6 + 0.0 + 0.5) / 4)
    assert s.epdms_se == pytest.approx(0.18708, abs=1e-5)  # sample std 0.37417 / sqrt(4)
    assert (s.ended_early, s.at_fault_runs) == (2, 1)
    assert s.subscores["nc"] == pytest.approx(0.75) and s.subscores["dac"] == pytest.approx(1.0)
    assert s.as_dict()["cl_epdms"] == s.epdms


def test_training_keeps_the_candidate_that_drives_best(tmp_path, monkeypatch):
    """A stand-in closed loop that prefers the *first* evaluation of each stage: the files the training keeps
    must be those, whatever their validation L2 (later candidates have a lower one here)."""
    calls = []

    def fake(path, suite, out_dir=None, workers=2, opts=cl.NETWORK_ALONE):
        meta = json.loads(torch.load(path, weights_only=True)["meta"])
        calls.append((meta["stage"], meta["step"], os.path.basename(path)))
        return cl.ClosedLoopScore(1.0 / meta["step"], 0.0, 2, 0, 0, {})

    monkeypatch.setattr(cl, "score_checkpoint", fake)
    data, out = _data(tmp_path), str(tmp_path / "out")
    suite = tmp_path / "stand_in.toml"  # loaded to check it, never driven (the stand-in criterion above)
    suite.write_text(f'name = "s"\nplanners = ["momadv2"]\n[[scenarios]]\nnet = "{ROOT}/networks/t_junction.net.xml"\n')
    assert main(["--data", data, "--out", out, "--cl-suite", str(suite)] + ARGS) == 0
    assert [(s, k) for s, k, _ in calls] == [("I", 4), ("I", 8), ("I", 10), ("II", 4), ("II", 6)]
    hist = json.load(open(os.path.join(out, "history.json")))
    assert all("cl_epdms" in r for r in hist)
    best1 = json.loads(torch.load(os.path.join(out, "best_stage1.pt"), weights_only=True)["meta"])
    shipped = json.loads(torch.load(os.path.join(out, "momadv2.pt"), weights_only=True)["meta"])
    assert (best1["step"], shipped["step"]) == (4, 4)
    assert shipped["cl_epdms"] == pytest.approx(0.25)
    l2 = {r["step"]: r["L2avg"] for r in hist if r["stage"] == "II"}
    assert l2[6] < l2[4]  # the L2 alone would have kept step 6


def test_a_planner_file_is_scored_by_driving_the_suite(tmp_path):
    suite = tmp_path / "tiny.toml"
    suite.write_text(f'name = "tiny"\nseconds = 4\nwarmup_s = 0\nseeds = [4000]\nhuman = false\n'
                     f'planners = ["momadv2"]\n[[scenarios]]\nnet = "{ROOT}/networks/t_junction.net.xml"\n'
                     f'routes = ["generated"]\n')
    s = cl.score_checkpoint(os.path.join(ROOT, "planner", "checkpoints", "momadv2.pt"), str(suite), str(tmp_path / "b"), 1)
    assert s.runs == 1 and 0.0 < s.epdms <= 1.0
    rec = [json.loads(line) for line in open(tmp_path / "b" / "results.jsonl")]
    assert rec[0]["planner"].startswith("momadv2:select=learned,retime=off,ckpt=")


def test_a_bad_planner_file_is_one_line_and_exit_2(tmp_path, capsys):
    bad = tmp_path / "bad.pt"
    bad.write_text("not a checkpoint")
    for f in (str(bad), str(tmp_path / "absent.pt")):
        assert cl.main([f]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and err[0].startswith("planner.closed_loop: ")


def test_training_with_a_bad_suite_stops_at_once(tmp_path, capsys):
    assert main(["--data", str(tmp_path), "--out", str(tmp_path / "o"), "--cl-suite", str(tmp_path / "absent.toml")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "suite file not found" in err[0]
