"""Batches: the worker count changes no number, a failing run does not stop the others, a killed
batch resumes with nothing lost and nothing duplicated."""

import os
import signal
import subprocess
import sys
import time

from batch_helpers import batch, misbehaving, records, stable, write_suite

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_one_and_two_workers_identical(tiny, tmp_path):
    suite, ref_out, ref = tiny
    assert len(ref) == 6 and all(r["status"] == "ok" for r in ref.values()), ref
    assert all(r["human_reference"] == (r["planner"] != "expert") for r in ref.values())
    assert len(os.listdir(os.path.join(ref_out, "cache", "reference"))) == 2  # one expert run per scenario
    assert batch(suite, tmp_path / "w1", "--workers", "1") == 0
    assert stable(records(tmp_path / "w1")) == ref
    with open(os.path.join(ref_out, "summary.csv")) as a, open(tmp_path / "w1" / "summary.csv") as b:
        assert a.read() == b.read()
    md = (tmp_path / "w1" / "summary.md").read_text()
    for head in ("EPDMS", "PDMS", "NC", "DAC", "DDC", "TLC", "EP", "TTC", "LK", "HC", "EC", "CLS"):
        assert f" {head} |" in md
    assert os.path.isfile(tmp_path / "w1" / "plots" / "scores.png")


def test_failing_runs_do_not_stop_the_others(nets, tmp_path, capsys):
    bad_routes = tmp_path / "bad.rou.xml"
    bad_routes.write_text('<routes><route id="ego" edges="w_in ghost"/></routes>')
    suite = write_suite(tmp_path, nets, ["idm", misbehaving("Boom"), misbehaving("Hang"), misbehaving("Segfault"),
                                         misbehaving("NaNPlan"), {"spec": "momadv2:ckpt=absent.pt", "label": "momadv2"}],
                        seeds=[1], human=False, timeout_s=4,
                        extra_blocks=f'[[scenarios]]\nnet = "{nets["cross"]}"\nroutes = "{bad_routes}"\nplanners = ["idm"]\n')
    assert batch(suite, tmp_path / "o", "--workers", "2") == 0
    recs = stable(records(tmp_path / "o"))
    assert len(recs) == 7
    why = {r["label"] if r["routes"] == "cross" else "bad routes": (r["status"], r["reason"] or r["planner_error"] or "")
           for r in recs.values()}
    assert why["idm"] == ("ok", "")
    # a planner that raises is scored as one that returns NaN (below), its traceback kept in the run's error.txt
    assert why["boom"][0] == "ok" and "raised RuntimeError at frame 0: planner exploded" in why["boom"][1]
    boom = next(r for r in recs.values() if r["label"] == "boom")["metrics"]
    assert boom["failed_run"] and boom["epdms"] == 0.0
    assert why["hang"][0] == "failed" and "timed out after 4 s" in why["hang"][1]
    assert why["segfault"][0] == "failed" and "SIGSEGV" in why["segfault"][1]
    # a planner that returns NaN is scored, not excluded: every frame it never drove counts as failed
    assert why["nanplan"][0] == "ok" and "NaN" in why["nanplan"][1]
    nan = next(r for r in recs.values() if r["label"] == "nanplan")["metrics"]
    assert nan["failed_run"] and nan["epdms"] == 0.0 and nan["frames"]["failed"] == nan["frames"]["nominal"] > 0
    assert why["momadv2"][0] == "failed" and "absent.pt" in why["momadv2"][1]  # bad input: recorded, not fatal
    assert why["bad routes"][0] == "failed" and "ghost" in why["bad routes"][1]
    assert "RuntimeError" in (tmp_path / "o" / "runs" / "cross-cross-s1-6s-w2" / "batch_planners__Boom" / "error.txt").read_text()
    md = (tmp_path / "o" / "summary.md").read_text()
    assert "## Failures" in md and "timed out" in md
    assert batch(suite, tmp_path / "o", "--workers", "2", "--resume", "--strict") == 1  # nothing left to run


def test_killed_batch_resumes_nothing_lost_nothing_duplicated(tiny, tmp_path):
    suite, _, ref = tiny
    out = tmp_path / "o"
    res = out / "results.jsonl"
    p = subprocess.Popen([sys.executable, "-m", "cosim", "batch", "--suite", suite, "--out", str(out), "--workers", "1"],
                         cwd=ROOT, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        t0 = time.monotonic()
        while time.monotonic() - t0 < 60 and p.poll() is None:
            if res.exists() and res.read_text().count("\n") >= 2:
                break
            time.sleep(0.05)
        os.killpg(p.pid, signal.SIGKILL)  # the batch and its workers, as a power cut would
    finally:
        p.wait()
    before = res.read_text().splitlines()
    assert 2 <= len(before) < 6, "the batch should have been killed mid-way"
    with open(res, "a") as f:
        f.write('{"id": "cross-cross-s2-6s-w2/idm", "status": "ok", "metr')  # killed while writing a line
    assert batch(suite, out, "--workers", "2") == 2  # no silent overwrite: --resume is needed
    assert batch(suite, out, "--workers", "2", "--resume") == 0
    after = res.read_text().splitlines()
    assert after[:len(before)] == before  # nothing finished was rewritten or lost
    ids = [r["id"] for r in records(out)]
    assert len(ids) == len(set(ids)) == 6
    assert stable(records(out)) == ref


def test_runs_of_a_generated_scenario_take_its_traffic_from_the_reference(nets, tmp_path, monkeypatch):
    """The reference run of a generated-traffic scenario returns randomTrips' files; a run given them generates
    nothing (a second generation fails this test) and scores what a run generating its own traffic scores."""
    import json

    import cosim.traffic as traffic
    from cosim.batch.worker import execute
    from cosim.random_trips import GENERATED

    base = {"kind": "reference", "planner": "expert", "net": nets["cross"], "routes": None, "seed": 4, "seconds": 6.0,
            "warmup_s": 2.0, "scenario": None, "score": False, "additional": [], "begin_s": 0.0}
    ref = execute(base)
    assert ref["ok"] and set(ref["traffic"]) == set(GENERATED) and "<trip " in ref["traffic"][GENERATED[0]]
    run = dict(base, kind="run", planner="idm", score=True)
    alone = execute(run, ref["reference"])

    def no_second_generation(*a, **k):
        raise AssertionError("traffic generated a second time")

    monkeypatch.setattr(traffic, "generate_traffic", no_second_generation)
    shared = execute(dict(run, traffic=ref["traffic"]), ref["reference"])
    assert alone["ok"] and shared["ok"], (alone["reason"], shared["reason"])
    assert json.dumps(shared["scores"], sort_keys=True) == json.dumps(alone["scores"], sort_keys=True)
    assert shared["scores"]["summary"]["route_completion"] > 0


def test_a_batch_generates_each_scenarios_traffic_once(nets, tmp_path):
    """A generated-traffic scenario's traffic is generated by its reference run alone and cached beside the
    reference; the scenario's planner runs take it from there (each run's timing says which)."""
    suite = write_suite(tmp_path / "s", nets, ["idm", "cv", "expert"], seeds=(5,), extra_blocks=f"""
[[scenarios]]
net = "{nets['cross']}"
routes = "generated"
""")
    assert batch(suite, tmp_path / "out", "--workers", "2") == 0
    recs = records(tmp_path / "out")
    assert len(recs) == 6 and all(r["status"] == "ok" for r in recs), recs
    refs = sorted(os.listdir(tmp_path / "out" / "cache" / "reference"))
    assert len([f for f in refs if f.endswith(".traffic.json")]) == 1 and len(refs) == 3  # 2 references, 1 traffic
    by = {(r["routes"] == "gen", r["planner"]): r["timing"].get("traffic") for r in recs}
    # the expert's run is the reference run; the others copy its traffic; the routes-file runs have none
    assert by == {(True, "expert"): "generated", (True, "idm"): "copied", (True, "cv"): "copied",
                  (False, "expert"): None, (False, "idm"): None, (False, "cv"): None}, by


def test_the_batchs_own_process_never_loads_the_simulator(nets, tmp_path):
    """It schedules and reports; the runs import SUMO and the scorer in the pool's processes (0.3-0.4 s of every batch
    command's start-up when the batch's own process imported them too)."""
    suite = write_suite(tmp_path, nets, ["idm"], seeds=(1,), human=False)
    code = ("import sys; from cosim.cli import main; "
            f"rc = main(['batch', '--suite', {suite!r}, '--out', {str(tmp_path / 'out')!r}, '--quiet', '--workers', '1']); "
            "print('LOADED', sorted(m for m in sys.modules if m.split('.')[0] in ('libsumo', 'fcl') "
            "or m in ('cosim.world', 'cosim.batch.worker', 'cosim.evaluation.report'))); sys.exit(rc)")
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "LOADED []" in r.stdout
    assert [x["status"] for x in records(tmp_path / "out")] == ["ok"]
    assert os.path.isfile(tmp_path / "out" / "plots" / "scores.png")
