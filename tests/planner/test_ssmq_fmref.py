"""SSM-Q and FM-Ref properties the paper's equations imply, on small tensors."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from planner.fmref import FMRef, FMRefConfig, cumsum, diff, flow_times
from planner.ssmq import SSMQ, MemoryEntry, PlanningMemory, SSMQConfig, relative_pose, shifted_distance

D, MC, T, K = 8, 2, 4, 3
N = 3 * MC


def straight(speed, n=T, lateral=0.0):
    t = torch.arange(1, n + 1, dtype=torch.float32) * 0.5
    return torch.stack([speed * t, torch.full_like(t, lateral)], -1)


def make(strategy="full", **kw):
    torch.manual_seed(0)
    cfg = SSMQConfig(K=K, M_c=MC, strategy=strategy, **kw)
    m = SSMQ(D, cfg, K_max=K)
    with torch.no_grad():
        m.g_global.fill_(3.0)
    return m


def inputs(cmd=1, hist_cmd=(1, 1, 1), present=(True, True, True), chain=(True, True, True)):
    torch.manual_seed(1)
    Q = torch.randn(1, MC, D)
    Y = torch.stack([straight(10.0), straight(10.0, lateral=3.0)])[None]  # (1,Mc,T,2)
    hQ = torch.randn(1, K, N, D)
    hY = torch.stack([straight(10.0, lateral=(i % 2) * 3.0) for i in range(N)])[None, None].repeat(1, K, 1, 1, 1)
    # historical frames: the ego was k*0.5 s * 10 m/s behind, so their plans line up after the shift
    rel = torch.tensor([[[-5.0 * (k + 1), 0.0, 0.0] for k in range(K)]])
    hY = hY  # in their own frame, identical plans
    return dict(Q=Q, Y_cur=Y, cmd=torch.tensor([cmd]), hist_Q=hQ, hist_Y=hY,
                hist_cmd=torch.tensor([list(hist_cmd)]), hist_present=torch.tensor([list(present)]),
                hist_chain=torch.tensor([list(chain)]), rel=rel)


def test_other_command_entries_get_zero_weight():
    m = make()
    info = m.retrieve(**inputs(cmd=1, hist_cmd=(1, 0, 2)))
    assert bool(info["m"][0, 0]) and not bool(info["m"][0, 1]) and not bool(info["m"][0, 2])
    assert torch.all(info["w"][0, 1:] == 0)
    assert torch.allclose(info["w"][0, 0], torch.ones(MC), atol=1e-4)


def test_only_current_command_block_is_retrieved():
    m = make()
    x = inputs(cmd=2, hist_cmd=(2, 2, 2))
    info = m.retrieve(**x)
    block = x["hist_Q"][0, :, 2 * MC:3 * MC]  # idx(c, h) = c*M_c + h
    for k in range(K):
        for j in range(MC):
            h = int(info["hstar"][0, k, j])
            assert torch.equal(info["Qh"][0, k, j], block[k, h])


def test_weights_sum_to_one_over_valid_entries():
    m = make()
    info = m.retrieve(**inputs(present=(True, False, True)))
    w = info["w"][0]
    assert torch.allclose(w.sum(0), torch.ones(MC), atol=1e-4)
    assert torch.all(w[1] == 0)


def test_no_valid_entry_leaves_query_exactly_unchanged():
    m = make()
    x = inputs(hist_cmd=(0, 0, 0))  # all command-inconsistent
    Qt, info = m(**x)
    assert torch.equal(Qt, x["Q"])
    x = inputs(present=(False, False, False))
    Qt, _ = m(**x)
    assert torch.equal(Qt, x["Q"])


def test_residual_never_exceeds_rho_norm():
    for rho in (0.05, 0.2, 1.0):
        m = make(rho=rho, res_scale=50.0)
        with torch.no_grad():
            m.cand_gate.bias.fill_(10.0)
        x = inputs()
        x["Q"] = x["Q"] * 0.01  # small queries make the clip bind
        Qt, info = m(**x)
        U = Qt - x["Q"]
        assert torch.all(torch.linalg.norm(U, dim=-1) <= rho * torch.linalg.norm(x["Q"], dim=-1) + 1e-6)
        assert torch.linalg.norm(U) > 0


def test_shifted_distance_matches_hand_computation():
    # historical ego 2 m behind and rotated by 90 deg; plan (T=3) in its own frame; k=1 -> s_k = 1
    yh = torch.tensor([[1.0, 0.0], [2.0, 0.0], [3.0, 1.0]])
    rel = torch.tensor([[[-2.0, 0.0, math.pi / 2]]])
    yc = torch.tensor([[0.0, 1.0], [0.0, 3.0], [5.0, 5.0]])
    D, valid = shifted_distance(yh[None, None, None], yc[None, None], rel, torch.tensor([1]))
    # hand: drop the first waypoint; rotate (x,y)->(-y,x) and shift by (-2, 0): (2,0)->(-2,2), (3,1)->(-3,3)
    # compare with the current first two: |(-2,2)-(0,1)| = sqrt(5), |(-3,3)-(0,3)| = 3
    assert valid.all()
    assert D.item() == pytest.approx((math.sqrt(5) + 3.0) / 2, abs=1e-5)
    # no overlap -> invalid
    _, valid = shifted_distance(yh[None, None, None].expand(1, 1, 1, 3, 2), yc[None, None], rel, torch.tensor([3]))
    assert not valid.any()


def test_shifted_distance_fractional_interpolates():
    yh = straight(10.0)[None, None, None]  # 5 m per waypoint
    yc = straight(10.0)[None, None]
    rel = torch.tensor([[[-2.5, 0.0, 0.0]]])  # 0.25 s earlier at 10 m/s
    D, valid = shifted_distance(yh, yc, rel, torch.tensor([1]), dt_frame=0.25, dt_traj=0.5)
    assert valid.all() and D.item() == pytest.approx(0.0, abs=1e-5)


def test_relative_pose():
    r = relative_pose(torch.tensor([1.0, 1.0, 0.0]), torch.tensor([1.0, 0.0, math.pi / 2]))
    assert torch.allclose(r, torch.tensor([1.0, 0.0, -math.pi / 2]), atol=1e-6)


def _entry(chi, prev, t, cmd=1):
    return MemoryEntry(chi, prev, t, cmd, torch.ones(N, D), torch.zeros(N, T, 2), np.zeros(3))


def test_broken_continuity_chain_resets_memory():
    mem = PlanningMemory(K=K)
    mem.write(_entry(0, -1, 0.0))
    mem.write(_entry(1, 0, 0.5))
    h = mem.read(2, 1, 1.0, np.zeros(3), N, D, T)
    assert h["hist_present"][0, :2].all() and h["hist_chain"][0, :2].all()
    mem.write(_entry(2, 1, 1.0))
    h = mem.read(7, 5, 3.5, np.zeros(3), N, D, T)  # predecessor 5 is not in memory
    assert not h["hist_present"].any() and mem.entries == []
    mem.write(_entry(7, 5, 3.5))
    h = mem.read(8, 7, 4.5, np.zeros(3), N, D, T)  # wrong frame interval (1.0 s)
    assert not h["hist_present"].any()
    mem.write(_entry(8, 7, 4.5))
    h = mem.read(0, -1, 0.0, np.zeros(3), N, D, T)  # sequence start
    assert not h["hist_present"].any()


def test_chain_mismatch_inside_memory_is_invalid():
    mem = PlanningMemory(K=K, check_continuity=False)
    mem.write(_entry(0, -1, 0.0))
    mem.write(_entry(5, 4, 0.5))  # claims predecessor 4, which is not entry 0
    mem.write(_entry(6, 5, 1.0))
    h = mem.read(7, 6, 1.5, np.zeros(3), N, D, T)
    assert h["hist_chain"][0].tolist() == [True, True, False]


def test_current_frame_never_retrieves_itself():
    mem = PlanningMemory(K=K, check_continuity=False)
    mem.write(_entry(3, 2, 1.5))
    h = mem.read(3, 2, 1.5, np.zeros(3), N, D, T)
    assert not h["hist_present"].any()
    # read before write: the entry of the current frame appears only after the frame is planned
    mem = PlanningMemory(K=K)
    mem.write(_entry(0, -1, 0.0))
    h = mem.read(1, 0, 0.5, np.zeros(3), N, D, T)
    assert h["hist_present"][0].sum() == 1 and len(mem.entries) == 1


def test_fifo_holds_k_entries():
    mem = PlanningMemory(K=2)
    for i in range(5):
        mem.write(_entry(i, i - 1, 0.5 * i))
    assert [e.chi for e in mem.entries] == [4, 3]


def test_temporal_models_run():
    from planner.selective_ssm import TEMPORAL_MODELS

    for kind in TEMPORAL_MODELS:
        torch.manual_seed(0)
        m = SSMQ(D, SSMQConfig(K=K, M_c=MC, temporal=kind), K_max=K)
        Qt, _ = m(**inputs())
        assert Qt.shape == (1, MC, D) and torch.isfinite(Qt).all()


def test_euler_flow_times():
    assert flow_times(2) == [0.25, 0.75]
    assert flow_times(4) == [(k + 0.5) / 4 for k in range(4)]
    seen = []
    fm = FMRef(D, T, FMRefConfig(S=2), d=8, heads=2)
    orig = fm.velocity

    def spy(q, x, tau):
        seen.append(tau[0].item())
        return orig(q, x, tau)
    fm.velocity = spy
    fm.refine(torch.randn(1, D), torch.randn(1, T, 2))
    assert seen == [0.25, 0.75]


def test_eta_bounds():
    cfg = FMRefConfig(eta_min=0.1, eta_max=0.9)
    fm = FMRef(D, T, cfg, d=8, heads=2)
    for g in (-1e4, -3.0, 0.0, 3.0, 1e4):
        with torch.no_grad():
            fm.g_flow.fill_(g)
        e = fm.eta().item()
        assert cfg.eta_min - 1e-9 <= e <= cfg.eta_min + cfg.eta_max + 1e-9


def test_cumsum_diff_round_trip():
    y = torch.randn(3, 5, T, 2)
    assert torch.allclose(diff(cumsum(y)), y, atol=1e-6)
    assert torch.allclose(cumsum(diff(y)), y, atol=1e-6)


def test_fm_stop_gradient():
    fm = FMRef(D, T, FMRefConfig(), d=8, heads=2)
    q = torch.randn(2, D, requires_grad=True)
    y = torch.randn(2, T, 2, requires_grad=True)
    out = fm.losses(q, y, torch.randn(2, T, 2))
    (out["fm"] + out["flow"]).backward()
    assert q.grad is None and y.grad is None
    assert fm.g_flow.grad is not None


def test_fm_refine_identity_when_flow_matches_x0():
    """With a zero velocity field the refined trajectory is the planner's trajectory."""
    fm = FMRef(D, T, FMRefConfig(), d=8, heads=2)
    with torch.no_grad():
        fm.vel[-1].weight.zero_()
        fm.vel[-1].bias.zero_()
    y = torch.randn(1, T, 2)
    yd, yc = fm.refine(torch.randn(1, D), y)
    assert torch.allclose(yd, y, atol=1e-5)


def test_selective_ssm_last_only_matches_full_scan():
    from planner.selective_ssm import SelectiveSSMEncoder

    for sel in (True, False):
        torch.manual_seed(0)
        enc = SelectiveSSMEncoder(16, selective=sel)
        x = torch.randn(3, 5, 16)
        assert torch.allclose(enc(x)[:, -1], enc(x, last_only=True)[:, -1], atol=1e-6)


def test_selective_ssm_is_causal():
    from planner.selective_ssm import SelectiveSSMEncoder

    torch.manual_seed(0)
    enc = SelectiveSSMEncoder(16)
    x = torch.randn(2, 5, 16)
    y = x.clone()
    y[:, 3:] += 1.0  # change the future tokens only
    assert torch.allclose(enc(x)[:, :3], enc(y)[:, :3], atol=1e-6)


def test_causal_conv_equals_the_cropped_depthwise_conv1d():
    """The SSM block's shifted-product convolution against torch's own Conv1d with the same weights."""
    from planner.selective_ssm import SelectiveSSMBlock

    torch.manual_seed(0)
    blk = SelectiveSSMBlock(16)
    for L in (1, 3, 5, 9):
        u = torch.randn(4, L, blk.d_in)
        ref = blk.conv(u.transpose(1, 2))[..., :L].transpose(1, 2)
        assert torch.allclose(blk._causal_conv(u, L), ref, atol=1e-6), L
