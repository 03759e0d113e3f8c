"""The Ray backend runs the tiny suite on a local (loopback-only) Ray and gives the local pool's numbers."""

import importlib.util
import json

import pytest

from batch_helpers import batch, records, stable


@pytest.mark.skipif(importlib.util.find_spec("ray") is None, reason="Ray is not installed (pip install '.[ray]')")
def test_ray_backend_same_numbers(tiny, tmp_path):
    suite, _, ref = tiny
    assert batch(suite, tmp_path / "ray", "--backend", "ray", "--workers", "2") == 0
    assert stable(records(tmp_path / "ray")) == ref
    with open(tmp_path / "ray" / "batch.json") as f:
        assert "local, node 127.0.0.1" in json.load(f)["sessions"][-1]["backend"]  # the local Ray was on loopback
