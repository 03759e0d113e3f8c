"""`make bench` on a few seconds: every target of the performance issue is reported with a value and a
verdict, and the targets of a planner that fails to run are MISSED rather than silently dropped."""

import json
import os
import subprocess
import sys

from cosim.bench import TARGET_SPECS
from cosim.threads import SINGLE_THREAD_ENV, blas_threads

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def test_bench_reports_every_target_and_a_failing_planner_as_missed(tmp_path):
    out = tmp_path / "bench.json"
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    # no thread setting of the caller's (the suite's own process may have set one): the bench sets its own
    env = {k: v for k, v in os.environ.items() if k not in SINGLE_THREAD_ENV} | {"TMPDIR": str(scratch)}
    r = subprocess.run([sys.executable, "-m", "cosim.bench", "--seconds", "6", "--planners", "pdm,idm,momadv2:ckpt=absent.pt",
                        "--no-scaling", "--repeat", "2", "--whole-seconds", "3,5", "--out", str(out)],
                       cwd=ROOT, capture_output=True, text=True, timeout=600, env=env)
    assert r.returncode == 0, r.stderr[-2000:]
    assert not any(p.name.startswith(("cosim-bench-", "tmp")) for p in scratch.iterdir())  # its rollouts are not kept
    res = json.loads(out.read_text())
    targets = res["targets"]
    assert set(targets) == {k for k, *_ in TARGET_SPECS}
    for key in ("stepping_ms_pdm", "stepping_overhead_ratio_pdm", "controller_ms_pdm", "score_subscores_ms",
                "sim_startup_s_idm", "recording_share", "peak_rss_mb"):
        assert targets[key]["value"] is not None and targets[key]["value"] > 0, key
    # every measured figure is the median of repeated measurements and comes with its spread
    assert res["planners"]["pdm"]["repeats"] == 2
    # the overhead over bare libsumo pair by pair: each rollout against the bare run just before it
    for p in ("pdm", "idm"):
        pairs = res["planners"][p]["stepping_bare_pairs_ms"]
        assert len(pairs) == 2 and res["planners"][p]["stepping_overhead_ratio"] == sum(s / b for s, b in pairs) / 2
    assert res["bare_libsumo"]["repeats"] == 1 + 2 * 2  # the first, then one before each of the 4 rollouts
    for key, t in targets.items():
        if t["value"] is not None:
            lo, hi = t["spread"]
            assert lo <= t["value"] <= hi, key
    # the MomADv2 planner could not run: its figures are MISSED, with the reason, not left out
    assert "error" in res["planners"]["momadv2:ckpt=absent.pt"]
    for key in ("momadv2_plan_p50_ms", "sim_marginal_rtf_momadv2", "sim_startup_s_momadv2"):
        assert targets[key]["value"] is None and targets[key]["met"] is False
    text = r.stdout
    assert text.count("MISSED") >= 3 and "cosim sim, idm" in text
    # the machine's phase at the bench's start and end, beside the figures it moves
    for when in ("speed_at_start", "speed_at_end"):
        speed = res["machine"][when]
        assert speed["python_loop_ns"] > 0 and speed["numpy_call_us"] > 0, when
    assert "machine's phase (start / end of the bench)" in text
    # it times what `cosim sim` and the batch run: NumPy's BLAS on one thread
    if (os.cpu_count() or 1) > 1 and blas_threads() is not None:  # an OpenBLAS that can be asked, on several cores
        assert res["machine"]["blas_threads"] == 1 and "BLAS on 1 thread" in text
    # where scoring's time goes: the EP reference (PDM-Closed re-planned at every frame) beside the whole
    assert res["scoring"]["score_reference_ms"] > 0 and "for the EP reference" in text
