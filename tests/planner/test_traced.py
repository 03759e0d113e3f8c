"""The traced network (planner.traced) plans what the eager one plans, for any frame size, and its disk
cache never serves a trace made for other options."""

from __future__ import annotations

import numpy as np
import pytest
import torch

import planner.traced as traced
from planner.agent import MomADv2Planner
from planner.bench import synthetic_obs
from planner.traced import TracedNetwork, synthetic_batch


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("COSIM_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(traced, "_MEMO", {})
    return tmp_path


@pytest.mark.parametrize("n_agents,n_polys", [(0, 1), (1, 64), (32, 64), (7, 3)])
def test_traced_base_matches_eager_for_other_sizes_than_traced(cache, n_agents, n_polys):
    p = MomADv2Planner()
    net = TracedNetwork(p.model, True, 4, 2, "euler")  # traced on 3 agents / 5 polylines
    b = synthetic_batch(n_agents, n_polys)
    with torch.inference_mode():
        want, got = p.model.base(b), net.base(b)
    for w, g in zip(want, got):
        assert w.shape == g.shape
        torch.testing.assert_close(g, w, atol=1e-5, rtol=1e-5)


def _plans(spec: str, n: int = 10):
    p = MomADv2Planner.from_spec(",".join(filter(None, ("engine=torch", spec))))  # the traces are the torch engine's
    p.reset(None, None, 0)
    rng = np.random.default_rng(3)
    out = [p.plan(synthetic_obs(i, rng, n_agents=5 + i, n_polys=20 + 3 * i)) for i in range(n)]
    return out, p


@pytest.mark.parametrize("opts", ["", "temporal=gru,K=2,solver=heun", "memory=alignment,K=3,S=3"])
def test_planner_plans_the_same_with_and_without_the_traces(cache, opts):
    """Consecutive frames (the memory fills: SSM-Q acts from the second frame on), every piece traced."""
    sep = "," if opts else ""
    on, p_on = _plans(opts)
    off, _ = _plans(opts + sep + "jit=off")
    assert p_on.last_info["n_valid"] > 0  # the memory was read: stage2's trace took part
    for a, b in zip(on, off):
        np.testing.assert_allclose(a.poses, b.poses, atol=1e-4)
        np.testing.assert_allclose(a.candidates, b.candidates, atol=1e-4)
        assert a.info["choice"] == b.info["choice"]


def test_disk_cache_is_reused_per_option_set_and_survives_damage(cache):
    first, _ = _plans("", 4)
    files = sorted((cache / "traced").glob("*.pt"))
    assert len(files) == 3  # base, stage2, refine
    traced._MEMO.clear()
    again, _ = _plans("", 4)  # from disk
    assert sorted((cache / "traced").glob("*.pt")) == files
    for a, b in zip(first, again):
        np.testing.assert_array_equal(a.poses, b.poses)
    _plans("K=2", 2)  # another memory length: its own stage2 trace (base and refine shared)
    assert len(list((cache / "traced").glob("*.pt"))) == 4
    traced._MEMO.clear()
    for f in files:
        f.write_bytes(b"damaged")
    damaged, _ = _plans("", 4)  # traced again, not an error
    for a, b in zip(first, damaged):
        np.testing.assert_array_equal(a.poses, b.poses)
