"""The bench's "identical results" between the 1- and 2-worker batches is decided run by run."""

import copy
import json

from cosim.batch.results import read_records
from cosim.bench import compare_results


def _rec(i: str, epdms: float | None, status: str = "ok", job_s: float = 1.0) -> dict:
    return {"id": i, "status": status, "reason": None if status == "ok" else "crashed",
            "end_reason": "time limit reached", "simulated_s": 30.0, "metrics": {"epdms": epdms, "nc": 1.0, "open_loop": {"l2_1s": float("nan")}},
            "timing": {"job_s": job_s}}


def _batch() -> list[dict]:
    return [_rec("a", 0.91), _rec("b", 0.85), _rec("c", 0.70), _rec("d", None, "failed")]


def test_same_records_in_another_order_and_other_wall_times_are_identical():
    a = _batch()
    b = [copy.deepcopy(r) for r in reversed(a)]  # 2 workers finish in another order
    for r in b:
        r["timing"]["job_s"] *= 3.0
    c = compare_results(a, b)
    assert c["identical"] and c["runs_compared"] == 4  # NaN metrics compare equal too


def test_permuted_metrics_are_not_identical():
    # the same multiset of scores, attached to other runs: a sorted comparison would call it identical
    a, b = _batch(), _batch()
    b[0]["metrics"], b[1]["metrics"] = b[1]["metrics"], b[0]["metrics"]
    assert sorted(r["metrics"]["epdms"] or -1 for r in a) == sorted(r["metrics"]["epdms"] or -1 for r in b)
    c = compare_results(a, b)
    assert not c["identical"] and c["differing"] == ["a", "b"]


def test_a_changed_record_is_not_identical():
    for change in (lambda r: r["metrics"].update(nc=0.5), lambda r: r.update(status="failed"),
                   lambda r: r.update(end_reason="route completed"),
                   lambda r: r["metrics"]["open_loop"].update(l2_1s=0.2)):
        b = _batch()
        change(b[2])
        c = compare_results(_batch(), b)
        assert not c["identical"] and c["differing"] == ["c"]


def test_missing_or_extra_runs_are_not_identical():
    c = compare_results(_batch(), _batch()[:3])
    assert not c["identical"] and c["only_in_first"] == ["d"]
    c = compare_results(_batch(), _batch() + [_rec("e", 0.5)])
    assert not c["identical"] and c["only_in_second"] == ["e"]
    assert not compare_results([], [])["identical"]  # two empty batches prove nothing


def test_the_last_record_of_a_run_is_compared(tmp_path):
    # a resumed batch appends a run again: the comparison reads results.jsonl as the reports do
    p = tmp_path / "results.jsonl"
    p.write_text("".join(json.dumps(r) + "\n" for r in [_rec("a", None, "failed")] + _batch()))
    assert compare_results(read_records(str(p)), _batch())["identical"]


def test_batch_scaling_uses_every_worker_count_the_cores_allow():
    from cosim.bench import batch_worker_counts

    assert batch_worker_counts(2) == [1, 2]
    assert batch_worker_counts(1) == [1, 2]  # a 1-core machine still shows what a second process costs
    assert batch_worker_counts(6) == [1, 2, 4]
    assert batch_worker_counts(16) == [1, 2, 4, 8, 16]
    assert batch_worker_counts(None) == [1, 2]
