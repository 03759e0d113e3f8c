"""The model overfits one batch; the shipped checkpoint loads and plans; bad input is a one-line error."""

from __future__ import annotations

import os

import numpy as np
import pytest
import torch

from cosim.errors import InputError
from planner.agent import DEFAULT_CKPT, MomADv2Planner, parse_opts
from planner.anchors import fit_anchors
from planner.features import N_AGENTS, N_POLYS, N_PTS, T_FUT, reframe, reframe_poses
from planner.fmref import diff
from planner.model import ModelConfig, MomADv2Model, planning_loss

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def synthetic_batch(B=4, seed=0):
    g = torch.Generator().manual_seed(seed)
    b = dict(ego=torch.rand(B, 5, generator=g) * 10, agents=torch.randn(B, N_AGENTS, 10, generator=g),
             agent_mask=torch.rand(B, N_AGENTS, generator=g) > 0.5,
             polys=torch.randn(B, N_POLYS, N_PTS, 2, generator=g) * 20, poly_attrs=torch.zeros(B, N_POLYS, 4),
             poly_mask=torch.rand(B, N_POLYS, generator=g) > 0.3, command=torch.tensor([0, 1, 2, 1])[:B])
    b["agents"][..., 9] = 0
    t = torch.arange(1, T_FUT + 1) * 0.5
    v = torch.rand(B, 1, generator=g) * 10 + 2
    fut = torch.stack([v * t, 0.1 * (b["command"][:, None] - 1.0) * (v * t) ** 1.5 / 10], -1)
    return b, fut


def test_one_batch_overfits():
    torch.manual_seed(0)
    b, fut = synthetic_batch()
    anchors = torch.from_numpy(fit_anchors(np.cumsum(np.ones((60, T_FUT, 2)) * [4.0, 0.0], 1)
                                           + np.random.default_rng(0).normal(size=(60, T_FUT, 2)),
                                           np.arange(60) % 3, m_c=2))
    cfg = ModelConfig(d=32, heads=2, enc_layers=1, dec_layers=1, M_c=2)
    model = MomADv2Model(cfg, anchors)
    opt = torch.optim.Adam(model.parameters(), lr=3e-3)
    y = diff(fut)
    first = None
    for _ in range(150):
        Q, cls, Y, st = model.base(b)
        loss, win, parts = planning_loss(model.cmd_slice(cls, b["command"]), model.cmd_slice(Y, b["command"]),
                                         st, y, b["ego"])
        opt.zero_grad()
        loss.backward()
        opt.step()
        first = first or parts["reg"]
    assert parts["reg"] < 0.2 * first


def test_reframe_round_trip():
    b, fut = synthetic_batch()
    poses = torch.cat([fut, torch.zeros(4, T_FUT, 1)], -1)
    dx, dy, dyaw = torch.tensor([1.0, -0.5, 0, 0]), torch.tensor([0.5, 0.2, 0, 0]), torch.tensor([0.3, -0.2, 0, 0])
    p2 = reframe_poses(reframe_poses(poses, dx, dy, dyaw), *(-torch.stack([
        torch.cos(-dyaw) * dx - torch.sin(-dyaw) * dy, torch.sin(-dyaw) * dx + torch.cos(-dyaw) * dy])), -dyaw)
    assert torch.allclose(p2, poses, atol=1e-4)
    r = reframe(b, torch.zeros(4), torch.zeros(4), torch.zeros(4))
    assert torch.allclose(r["polys"], b["polys"] * b["poly_mask"][..., None, None])


def test_options_parse_and_reject():
    o = parse_opts("ssmq=off,fmref=off,memory=naive,temporal=gru,K=2,solver=heun")
    assert o == dict(ssmq=False, fmref=False, memory="naive", temporal="gru", K=2, solver="heun")
    assert parse_opts("") == {}
    for bad in ("ssmq=maybe", "memory=psychic", "K=0", "K=x", "solver=rk4", "foo=1", "ssmq"):
        with pytest.raises(InputError) as e:
            parse_opts(bad)
        assert "\n" not in str(e.value)


def test_missing_and_corrupt_checkpoint_are_one_line_errors(tmp_path):
    with pytest.raises(InputError) as e:
        MomADv2Planner(ckpt=str(tmp_path / "nope.pt"))
    assert "\n" not in str(e.value) and "not found" in str(e.value)
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"definitely not a checkpoint")
    with pytest.raises(InputError) as e:
        MomADv2Planner(ckpt=str(bad))
    assert "\n" not in str(e.value) and "corrupt" in str(e.value)


@pytest.mark.skipif(not os.path.isfile(DEFAULT_CKPT), reason="no shipped checkpoint")
def test_shipped_checkpoint_loads_and_plans_on_junction(tmp_path):
    assert os.path.getsize(DEFAULT_CKPT) <= 20 * 1024 * 1024
    from cosim.map import load_map
    from cosim.map.route import build_route, continuation
    from cosim.rollout import RolloutConfig, run_rollout
    from cosim.traffic import prepare_scenario
    from cosim.world import World, WorldConfig

    planner = MomADv2Planner()
    net = os.path.join(ROOT, "networks", "junction.net.xml")
    m = load_map(net)
    scen = prepare_scenario(m, os.path.join(ROOT, "routes", "junction.rou.xml"), str(tmp_path), 0, 3.0)
    route = build_route(m, list(scen.ego_route))
    world = World(WorldConfig(net, scen.route_files, scen.additional_files, seed=0, warmup_s=5.0), m.tls_ids,
                  continuation=lambda e: continuation(m, e))
    world.start()
    try:
        log = run_rollout(world, m, route, planner, 0, RolloutConfig(seconds=3.0))
    finally:
        world.close()
    assert log.error is None
    plans = [f.plan_poses for f in log.frames]
    assert len(plans) == 6 and all(p.shape == (12, 3) and np.isfinite(p).all() for p in plans)
    # memory filled across frames (read before write: frame k sees min(k, K) entries)
    assert len(planner.memory.entries) == planner.K


@pytest.fixture(scope="module")
def tiny_ckpt(tmp_path_factory):
    from planner.train import save_planner

    torch.manual_seed(0)
    anchors = torch.cumsum(torch.ones(3, 6, T_FUT, 2) * torch.tensor([4.0, 0.0]), 2)
    model = MomADv2Model(ModelConfig(d=16, heads=2, enc_layers=1, dec_layers=1), anchors)
    path = str(tmp_path_factory.mktemp("ck") / "tiny.pt")
    save_planner(model, path, meta=dict(stage="II"))
    return path


@pytest.mark.parametrize("opts", ["", "ssmq=off", "fmref=off", "memory=naive", "memory=command", "memory=continuity",
                                  "memory=alignment", "memory=none", "K=2", "solver=heun", "rescore=off"])
def test_planner_options_plan_consecutive_frames(tiny_ckpt, opts):
    from planner.bench import synthetic_obs

    p = MomADv2Planner.from_spec(f"ckpt={tiny_ckpt}" + ("," + opts if opts else ""))
    p.reset(None, None, 0)
    rng = np.random.default_rng(0)
    valid = []
    for i in range(6):
        plan = p.plan(synthetic_obs(i, rng))
        assert plan.poses.shape == (12, 3) and np.isfinite(plan.poses).all()
        assert plan.candidates.shape == (6, 12, 3)
        valid.append(p.last_info["n_valid"])
    if opts in ("ssmq=off", "memory=none"):
        assert valid == [0.0] * 6
    else:
        K = 2 if opts == "K=2" else 4
        assert valid == [min(i, K) for i in range(6)]  # read before write: frame i sees min(i, K) entries


def test_untrained_temporal_variant_is_an_error(tiny_ckpt):
    with pytest.raises(InputError):
        MomADv2Planner.from_spec(f"ckpt={tiny_ckpt},temporal=gru")
