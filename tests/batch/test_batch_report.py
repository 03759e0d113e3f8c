"""The summary from hand-made records: means over scenarios, std over seeds, ablation deltas, failures."""

import csv
import json

from cosim.batch.report import write_report
from cosim.batch.suite import load_suite


def _rec(t, epdms, status="ok", reason=None):
    s = t.scenario
    m = None if status != "ok" else {"epdms": epdms, "pdms": epdms, "nc": 1.0, "dac": 1.0, "ddc": 1.0, "tlc": 1.0, "ep": 0.9,
                                     "ttc": 1.0, "c": 1.0, "lk": 1.0, "hc": 1.0, "ec": 1.0,
                                     "closed_loop_pdms_cols": {"ttc_v1": 1.0, "ep_v1": 0.8},
                                     "pseudo_sim": {"epdms": epdms, "pdms": epdms}, "nuplan": {"cls": 0.5},
                                     "bench2drive": {"driving_score": 50.0, "success": False},
                                     "scenario": {"route_completion": 0.5, "at_fault_collision": False},
                                     "open_loop": {"l2_avg": 1.5}}
    return {"id": t.id, "scenario": s.id, "net": s.net_name, "routes": s.routes_name, "seed": s.seed, "seconds": s.seconds,
            "planner": t.planner.spec, "label": t.planner.label, "group": t.planner.group, "status": status,
            "reason": reason, "metrics": m, "timing": {}}


def test_tables_from_records(nets, tmp_path):
    (tmp_path / "s.toml").write_text(f"""
seeds = [1, 2]
planners = ["momadv2", {{spec = "momadv2:K=1", label = "K = 1", group = "memory length K"}}, "pdm"]
[[scenarios]]
nets = ["{nets['cross']}", "{nets['straight']}"]
""")
    suite = load_suite(str(tmp_path / "s.toml"))
    score = {"momadv2": {1: 0.8, 2: 0.9}, "momadv2:K=1": {1: 0.7, 2: 0.7}}
    recs = []
    for t in suite.tasks:
        if t.planner.spec == "pdm":
            recs.append(_rec(t, None, "failed", "timed out after 600 s (worker killed)"))
        else:
            recs.append(_rec(t, score[t.planner.spec][t.scenario.seed]))
    out = tmp_path / "o"
    out.mkdir()
    (out / "results.jsonl").write_text("".join(json.dumps(r) + "\n" for r in recs[:-1]) + '{"id": "trunc')
    rep = write_report(suite, str(out))
    assert len(rep.missing) == 1 and len(rep.failed) == 3  # the truncated last line is not a record
    md = (out / "summary.md").read_text()
    assert "| momadv2 | 4 | 0 | 0 |" in md
    assert "0.850 ± 0.071" in md  # mean over 4 scenarios, std over the two per-seed means
    assert "## Ablation: memory length K" in md and "| K = 1 | `momadv2:K=1` | 4 | 0 |" in md and "-0.150" in md
    assert "timed out after 600 s" in md and "not run yet" in md
    rows = list(csv.DictReader(open(out / "summary.csv")))
    top = {r["planner"]: r for r in rows if r["scope"] == "all"}
    assert float(top["momadv2"]["epdms"]) == 0.85 and top["pdm"]["epdms"] == "" and top["pdm"]["failed"] == "3"
    assert {r["scope"] for r in rows} == {"all", "cross", "straight"}
    assert (out / "plots" / "ablation_memory_length_k.png").exists()
