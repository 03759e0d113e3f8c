"""Training in pieces: a run stopped by its per-call budget and resumed (twice) ends with exactly the
weights, history and temporal variants of the same run done in one call (resumable to the step:
model, optimiser, sampler RNG, torch RNG, the losses since the last evaluation)."""

import json
import os

import numpy as np
import torch

from planner.train import main


def _scenario(rng, n):
    return {"ego": rng.normal(size=(n, 5)).astype(np.float32), "agents": rng.normal(size=(n, 32, 10)).astype(np.float32),
            "agent_mask": rng.random((n, 32)) < 0.3, "polys": rng.normal(size=(n, 64, 20, 2)).astype(np.float32),
            "poly_attrs": rng.normal(size=(n, 64, 4)).astype(np.float32), "poly_mask": rng.random((n, 64)) < 0.5,
            "command": rng.integers(0, 3, n), "pose": np.cumsum(rng.normal(size=(n, 3)), 0),
            "future": np.cumsum(rng.normal(1.0, 0.3, size=(n, 12, 3)), 1).astype(np.float32), "frame_id": np.arange(n)}


def _data(tmp_path):
    rng = np.random.default_rng(0)
    for split, k in (("train", 3), ("val", 1)):
        os.makedirs(tmp_path / "data" / split)
        for i in range(k):
            np.savez(tmp_path / "data" / split / f"{split}-{i}.npz", **_scenario(rng, 40))
    return str(tmp_path / "data")


ARGS = ["--steps1", "10", "--steps2", "6", "--variant-steps", "2", "--eval-every", "4", "--bs", "8", "--d", "16",
        "--threads", "1", "--seed", "3"]


def test_a_run_in_pieces_equals_the_run_in_one_call(tmp_path):
    data = _data(tmp_path)
    one, pieces = str(tmp_path / "one"), str(tmp_path / "pieces")
    assert main(["--data", data, "--out", one] + ARGS) == 0
    assert main(["--data", data, "--out", pieces, "--budget-steps", "7"] + ARGS) == 0  # stops in stage I
    assert not os.path.isfile(os.path.join(pieces, "history.json"))
    assert main(["--data", data, "--out", pieces, "--budget-steps", "6"] + ARGS) == 0  # stops in stage II
    assert main(["--data", data, "--out", pieces] + ARGS) == 0
    h1 = json.load(open(os.path.join(one, "history.json")))
    h2 = json.load(open(os.path.join(pieces, "history.json")))
    assert h1 == h2 and len(h1) >= 4
    a = torch.load(os.path.join(one, "momadv2.pt"), weights_only=True)
    b = torch.load(os.path.join(pieces, "momadv2.pt"), weights_only=True)
    assert all(torch.equal(a["state_dict"][k], b["state_dict"][k]) for k in a["state_dict"])
    assert a["variants"].keys() == b["variants"].keys()
    for kind in a["variants"]:
        assert all(torch.equal(a["variants"][kind][p], b["variants"][kind][p]) for p in a["variants"][kind])


def test_a_perturbed_frame_sees_its_memory_from_where_the_ego_was_put():
    """Stage II's augmentation re-frames the current frame by (dx, dy, dyaw); the memory's past poses must be
    seen from that displaced pose: the same as re-framing their old relative poses with features.reframe."""
    from planner.features import reframe_poses
    from planner.ssmq import relative_pose
    from planner.train import displaced_pose

    g = torch.Generator().manual_seed(0)
    pose = torch.rand(5, 3, generator=g) * torch.tensor([50.0, 50.0, 6.0]) - torch.tensor([25.0, 25.0, 3.0])
    hist = pose + torch.rand(5, 3, generator=g) * 4 - 2
    d = (torch.rand(5, 3, generator=g) * 2 - 1) * torch.tensor([1.0, 0.75, 0.35])
    got = relative_pose(hist, displaced_pose(pose, d))
    # the past pose in the recorded frame, re-framed as the future targets are
    want = reframe_poses(relative_pose(hist, pose)[:, None], d[:, 0], d[:, 1], d[:, 2])[:, 0]
    assert torch.allclose(got[:, :2], want[:, :2], atol=1e-4)
    assert torch.allclose(torch.cos(got[:, 2]), torch.cos(want[:, 2]), atol=1e-5)
    assert torch.allclose(torch.sin(got[:, 2]), torch.sin(want[:, 2]), atol=1e-5)


def test_stage2_augment_trains_on_perturbed_frames(tmp_path):
    """--stage2-augment changes what stage II learns (and only stage II: stage I's best file is the same)."""
    data = _data(tmp_path)
    plain, aug = str(tmp_path / "plain"), str(tmp_path / "aug")
    assert main(["--data", data, "--out", plain] + ARGS) == 0
    assert main(["--data", data, "--out", aug, "--stage2-augment"] + ARGS) == 0
    s1 = [torch.load(os.path.join(d, "best_stage1.pt"), weights_only=True)["state_dict"] for d in (plain, aug)]
    assert all(torch.equal(s1[0][k], s1[1][k]) for k in s1[0])
    s2 = [torch.load(os.path.join(d, "momadv2.pt"), weights_only=True)["state_dict"] for d in (plain, aug)]
    assert not torch.equal(s2[0]["ref_heads.reg.0.weight"], s2[1]["ref_heads.reg.0.weight"])


def test_stage2_augment_looks_at_the_memory_from_the_perturbed_pose(tmp_path, monkeypatch):
    import planner.train as T
    from planner.model import ModelConfig, MomADv2Model

    ds = T.Dataset([_scenario(np.random.default_rng(1), 40)])
    model = MomADv2Model(ModelConfig(d=16), torch.zeros(3, 6, 12, 2))
    cache = T.cache_base(model, ds)
    seen = {}
    real_window, real_augment = T.window, T.augment

    def window(*a, cur_pose=None, **k):
        seen["cur_pose"] = cur_pose
        return real_window(*a, cur_pose=cur_pose, **k)

    def augment(*a, **k):
        out = real_augment(*a, **k)
        seen["u"] = out[-1]
        return out

    monkeypatch.setattr(T, "window", window)
    monkeypatch.setattr(T, "augment", augment)
    idx = torch.arange(10, 20)
    T.stage2_forward(model, ds, cache, idx, torch.Generator().manual_seed(0), 4, aug={})
    assert seen["u"].abs().sum() > 0
    assert torch.allclose(seen["cur_pose"], T.displaced_pose(ds.pose[idx], seen["u"][:, :3]))
    T.stage2_forward(model, ds, cache, idx, torch.Generator().manual_seed(0), 4)
    assert seen["cur_pose"] is None
