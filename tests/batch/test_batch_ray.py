"""The Ray backend runs the tiny suite on a local (loopback) Ray and gives the local pool's numbers."""

import pytest

from batch_helpers import batch, records, stable


def test_ray_backend_same_numbers(tiny, tmp_path):
    pytest.importorskip("ray")
    suite, _, ref = tiny
    assert batch(suite, tmp_path / "ray", "--backend", "ray", "--workers", "2") == 0
    assert stable(records(tmp_path / "ray")) == ref
