"""The numpy engine (planner.numpy_net) plans what the torch engine plans, without importing torch, and its
weight cache is keyed by the checkpoint's bytes."""

from __future__ import annotations

import dataclasses
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

from planner.agent import DEFAULT_CKPT, MomADv2Planner
from planner.bench import synthetic_obs

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _turning(i: int, obs):
    """The synthetic frame with the ego turning (0.15 rad a frame, so the memory's poses are rotated) and the
    command changing at frame 5 (so the command-aware strategies drop entries)."""
    ego = obs.ego_state.copy()
    ego[2] = 0.15 * i
    return dataclasses.replace(obs, ego_state=ego, ego_history=ego[None].repeat(20, 0), command=1 if i < 5 else 0)


def _plans(spec: str, n: int = 9, sizes=None):
    p = MomADv2Planner.from_spec(spec)
    p.reset(None, None, 0)
    rng = np.random.default_rng(5)
    sizes = sizes or [(3 + 4 * i, 10 + 6 * i) for i in range(n)]
    return [p.plan(_turning(i, synthetic_obs(i, rng, n_agents=a, n_polys=q))) for i, (a, q) in enumerate(sizes)], p


@pytest.mark.parametrize("opts", ["", "memory=alignment,K=3,S=3", "memory=naive,solver=heun", "temporal=vssm",
                                  "ssmq=off", "fmref=off,K=2"])
def test_numpy_engine_plans_what_the_torch_engine_plans(opts):
    """Consecutive frames of growing size (SSM-Q reads its memory from the second frame on): every mode, the
    chosen plan, the choice and the memory's valid entries agree to float32 rounding."""
    sep = "," if opts else ""
    got, p_np = _plans(opts)
    want, p_t = _plans(opts + sep + "engine=torch")
    assert p_np.engine == "numpy" and p_t.engine == "torch"
    for a, b in zip(got, want):
        np.testing.assert_allclose(a.candidates, b.candidates, atol=1e-4)
        np.testing.assert_allclose(a.poses, b.poses, atol=1e-4)
        assert a.info["choice"] == b.info["choice"] and a.info["n_valid"] == b.info["n_valid"]
    if "ssmq=off" not in opts:
        assert p_np.last_info["n_valid"] > 0  # SSM-Q took part


def test_numpy_engine_on_frames_without_agents_or_with_one_polyline():
    sizes = [(0, 1), (0, 5), (1, 1), (32, 64)]
    got, _ = _plans("", sizes=sizes)
    want, _ = _plans("engine=torch", sizes=sizes)
    for a, b in zip(got, want):
        np.testing.assert_allclose(a.poses, b.poses, atol=1e-4)


def test_temporal_models_the_numpy_engine_lacks_run_on_torch():
    assert MomADv2Planner.from_spec("temporal=gru").engine == "torch"
    assert MomADv2Planner.from_spec("temporal=transformer").engine == "torch"


def test_tracing_switches_to_the_torch_engine():
    """The diagnostics read SSM-Q's torch intermediates: a numpy planner asked to trace moves to torch."""
    p = MomADv2Planner()
    p.trace = True
    assert p.engine == "torch"
    p.reset(None, None, 0)
    rng = np.random.default_rng(0)
    p.plan(synthetic_obs(0, rng))
    assert "unrefined" in p.last_trace and "final" in p.last_trace


def test_planning_imports_no_torch(tmp_path):
    """With the weights cached (the first planner of a cache converts them), a process plans on numpy alone."""
    env = dict(os.environ, COSIM_CACHE_DIR=str(tmp_path))
    code = ("import sys; import numpy as np; from planner.agent import MomADv2Planner; from planner.bench import "
            "synthetic_obs; p = MomADv2Planner(); p.reset(None, None, 0); p.plan(synthetic_obs(0, "
            "np.random.default_rng(0))); print('torch' in sys.modules)")
    first = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert first.returncode == 0, first.stderr
    assert first.stdout.strip() == "True"  # converting the checkpoint needs torch, once
    assert len(list((tmp_path / "numpy").glob("*.npz"))) == 1
    again = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, again.stderr
    assert again.stdout.strip() == "False"


def test_weight_cache_follows_the_checkpoint_bytes_and_survives_damage(tmp_path, monkeypatch):
    monkeypatch.setenv("COSIM_CACHE_DIR", str(tmp_path))
    first, _ = _plans("", 3)
    cached = list((tmp_path / "numpy").glob("*.npz"))
    assert len(cached) == 1
    cached[0].write_bytes(b"damaged")
    again, _ = _plans("", 3)  # converted again, not an error
    for a, b in zip(first, again):
        np.testing.assert_array_equal(a.poses, b.poses)
    with np.load(cached[0]) as z:  # a readable entry cut short: converted again too
        np.savez(cached[0], config=z["config"], meta=z["meta"])
    again, _ = _plans("", 3)
    for a, b in zip(first, again):
        np.testing.assert_array_equal(a.poses, b.poses)
    # another planner file (other bytes: its weights halved) gets its own entry, and plans otherwise
    import torch

    obj = torch.load(DEFAULT_CKPT, map_location="cpu", weights_only=True)
    obj["state_dict"] = {k: (v * 0.5 if k.startswith("ref_heads.reg") else v) for k, v in obj["state_dict"].items()}
    other = tmp_path / "other.pt"
    torch.save(obj, other)
    changed, _ = _plans(f"ckpt={other},select=learned,retime=off", 3)
    ref, _ = _plans("select=learned,retime=off", 3)
    assert len(list((tmp_path / "numpy").glob("*.npz"))) == 2
    assert max(float(np.abs(a.poses - b.poses).max()) for a, b in zip(changed, ref)) > 0.1


def test_a_corrupt_checkpoint_is_bad_input(tmp_path, monkeypatch):
    from cosim.errors import InputError

    monkeypatch.setenv("COSIM_CACHE_DIR", str(tmp_path))
    bad = tmp_path / "bad.pt"
    shutil.copy(DEFAULT_CKPT, bad)
    bad.write_bytes(bad.read_bytes()[:1000])
    with pytest.raises(InputError, match="corrupt"):
        MomADv2Planner(ckpt=str(bad))


@pytest.mark.parametrize("strategy", ["naive", "command", "continuity", "alignment", "full"])
def test_numpy_stage2_equals_torch_on_a_hand_made_memory(strategy):
    """SSM-Q + f_ref on one memory that exercises every mask: an entry of another command, a broken chain, an
    empty slot, and historical poses turned by almost pi (so the relative yaw wraps)."""
    import torch

    from planner.memory import relative_pose

    p = MomADv2Planner.from_spec(f"memory={strategy}")
    net, model = p.net, p.model
    g = torch.Generator().manual_seed(1)
    M, N, d, T, K = net.M, net.N, net.d, net.T, 4
    Q, Y = torch.randn(M, d, generator=g), torch.randn(M, T, 2, generator=g) * 0.5 + 1.0
    hQ, hY = torch.randn(1, K, N, d, generator=g), torch.cumsum(torch.rand(1, K, N, T, 2, generator=g), 3)
    hQ[0, 3] = 0.0  # an empty slot
    pose = np.array([3.0, -2.0, 3.0])
    poses = np.array([[2.0, -2.5, -3.1], [1.0, -3.0, 2.9], [0.0, -3.0, -2.8], [0.0, 0.0, 0.0]])
    hist = dict(hist_Q=hQ, hist_Y=hY, hist_cmd=torch.tensor([[1, 1, 0, 1]]),
                hist_present=torch.tensor([[True, True, True, True]]),  # slot 3 present but empty
                hist_chain=torch.tensor([[True, False, False, False]]),
                rel=torch.from_numpy(relative_pose(poses, pose))[None])
    cmd = torch.tensor([1])
    with torch.inference_mode():
        Qt, cls, Ys, _, info = model.stage2(Q[None], Y[None], cmd, hist, use_ssmq=True, K=K)
    got = net.stage2(Q.numpy(), Y.numpy(), 1, {k: v.numpy() for k, v in hist.items()}, K)
    np.testing.assert_allclose(got[0], Qt[0].numpy(), atol=1e-5)
    np.testing.assert_allclose(got[1], cls[0].numpy(), atol=1e-5)
    np.testing.assert_allclose(got[2], Ys[0].numpy(), atol=1e-5)
    assert got[3] == float(info["n_valid"][0])
    assert np.abs(got[0] - Q.numpy()).max() > 1e-3 or got[3] == 0  # the memory acted where an entry was valid
    # the numpy memory's relative poses are the torch memory's (planner.ssmq.PlanningMemory)
    from planner.ssmq import relative_pose as torch_relative_pose

    want = torch_relative_pose(torch.tensor(poses, dtype=torch.float32), torch.tensor(pose, dtype=torch.float32))
    np.testing.assert_allclose(relative_pose(poses, pose), want.numpy(), atol=1e-6)


@pytest.mark.parametrize("opts", ["", "engine=torch", "temporal=gru,K=2", "temporal=vssm", "memory=naive,temporal=mlp",
                                  "engine=numpy,temporal=lstm"])
def test_the_batch_preloads_torch_exactly_for_the_torch_engine(opts):
    """cosim batch's forkserver imports torch once where a MomADv2 spec will run on it (else every run would)."""
    from cosim.batch.cli import preload_modules
    from planner.numpy_net import uses_torch

    assert uses_torch(opts) == (MomADv2Planner.from_spec(opts).engine == "torch")
    assert ("planner.traced" in preload_modules(["pdm", f"momadv2:{opts}"])) == uses_torch(opts)
    assert preload_modules(["pdm", "idm"]) == ()

