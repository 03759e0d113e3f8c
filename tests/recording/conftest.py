"""Recorded runs shared by the recording tests (built once per session on the tiny `cross` net)."""

from __future__ import annotations

import os

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
CANDIDATES = os.path.join(HERE, "recording_planners.py") + ":IdmWithCandidates"


@pytest.fixture(scope="session")
def sim_run(nets, tmp_path_factory):
    """`cosim sim` (the real CLI path) on the cross net: a 12 s idm rollout with its expert and scores."""
    from cosim.cli import main

    out = str(tmp_path_factory.mktemp("sim") / "run")
    rc = main(["sim", "--net", nets["cross"], "--planner", "idm", "--seconds", "12", "--out", out, "--quiet"])
    assert rc == 0
    return out


@pytest.fixture(scope="session")
def recorded(nets, tmp_path_factory):
    """An in-process recording of a 15 s rollout with plan candidates, its expert and scores;
    returns (path, recorder, planner log, expert log, scores)."""
    from cosim.evaluation.report import evaluate
    from cosim.map import load_map
    from cosim.recording import Recorder
    from cosim.session import ScenarioSpec, run_scenario

    out = str(tmp_path_factory.mktemp("rec"))
    m = load_map(nets["cross"])
    spec = ScenarioSpec(nets["cross"], None, 15.0, 3, 20.0)
    path = os.path.join(out, "rollout.mcap")
    rec = Recorder(path, m, spec, CANDIDATES)
    _, _, log = run_scenario(spec, CANDIDATES, out, m, (rec,))
    rec.end_rollout(log)
    _, _, expert = run_scenario(spec, "expert", out, m)
    rec.add_expert(expert)
    scores = evaluate(log, m, expert)
    rec.close(scores)
    return path, rec, log, expert, scores
