"""results.jsonl is append-only: a run recorded again (a resumed batch, --retry-failed, a rerun)
is read as its LAST record, by the results reader and by the report."""

import json

from cosim.batch.report import Report
from cosim.batch.results import latest, read_records
from cosim.batch.suite import load_suite


def _line(rec: dict) -> str:
    return json.dumps(rec) + "\n"


def test_the_last_record_of_an_id_wins(tmp_path):
    p = tmp_path / "results.jsonl"
    p.write_text(_line({"id": "r1", "status": "failed", "reason": "timed out after 4 s", "metrics": None})
                 + _line({"id": "r2", "status": "ok", "metrics": {"epdms": 0.5}})
                 + _line({"id": "r1", "status": "ok", "reason": None, "metrics": {"epdms": 0.9}}))
    recs = latest(read_records(str(p)))
    assert set(recs) == {"r1", "r2"}
    assert recs["r1"]["status"] == "ok" and recs["r1"]["metrics"]["epdms"] == 0.9
    assert recs["r2"]["metrics"]["epdms"] == 0.5


def test_report_counts_a_rerun_run_by_its_last_record(nets, tmp_path):
    (tmp_path / "s.toml").write_text(f"""
seeds = [1]
planners = ["idm"]
[[scenarios]]
net = "{nets['straight']}"
""")
    suite = load_suite(str(tmp_path / "s.toml"))
    (t,) = suite.tasks
    base = {"id": t.id, "scenario": t.scenario.id, "net": t.scenario.net_name, "routes": t.scenario.routes_name,
            "seed": t.scenario.seed, "seconds": t.scenario.seconds, "planner": t.planner.spec, "label": t.planner.label,
            "group": t.planner.group, "timing": {}}
    out = tmp_path / "o"
    out.mkdir()
    (out / "results.jsonl").write_text(_line({**base, "status": "failed", "reason": "crashed", "metrics": None})
                                       + _line({**base, "status": "ok", "reason": None, "metrics": {"epdms": 0.8}}))
    rep = Report(suite, str(out))
    assert len(rep.ok) == 1 and not rep.failed and not rep.missing
    assert rep.ok[0]["metrics"]["epdms"] == 0.8
