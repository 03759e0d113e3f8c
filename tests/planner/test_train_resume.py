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
