"""The ego's place in its lane (planner.model.lane_frame): signs, the on-route filter, the re-framing of the
perturbation augmentation, and a zero start, so that a fine-tune with it begins from the planner without it."""

from __future__ import annotations

import math

import numpy as np
import torch

from planner.anchors import fit_anchors
from planner.features import N_POLYS, N_PTS, T_FUT, reframe
from planner.model import ModelConfig, MomADv2Model, lane_frame


def _scene(offset_m=-0.5, heading_rad=0.0, on_route=1.0, kind=0.0):
    """One lane centre line through (0, offset) at heading_rad, and a nearer off-route lane to its left."""
    s = torch.linspace(-20.0, 40.0, N_PTS)
    polys = torch.zeros(1, N_POLYS, N_PTS, 2)
    polys[0, 0] = torch.stack([s * math.cos(heading_rad), offset_m + s * math.sin(heading_rad)], -1)
    polys[0, 1] = torch.stack([s, torch.full_like(s, 0.2)], -1)  # closer to the ego, but not on the route
    attrs = torch.zeros(1, N_POLYS, 4)
    attrs[0, 0] = torch.tensor([kind, on_route, 0.0, 13.9])
    attrs[0, 1] = torch.tensor([0.0, 0.0, 0.0, 13.9])
    mask = torch.zeros(1, N_POLYS, dtype=torch.bool)
    mask[0, :2] = True
    return polys, attrs, mask


def test_offset_and_heading_of_the_on_route_lane():
    f = lane_frame(*_scene(-0.5))[0]
    assert torch.allclose(f, torch.tensor([0.25, 0.0, 0.0, 1.0]), atol=1e-6)  # ego 0.5 m left of the centre
    f = lane_frame(*_scene(+0.8))[0]
    assert math.isclose(float(f[0]), -0.4, abs_tol=1e-6)  # right of it
    f = lane_frame(*_scene(-1.0, 0.1))[0]  # a lane turning left through (0, -1)
    assert math.isclose(float(f[0]), math.cos(0.1) / 2, abs_tol=1e-5)
    assert math.isclose(float(f[1]), math.cos(0.1) - 1, abs_tol=1e-6) and math.isclose(float(f[2]), math.sin(0.1), abs_tol=1e-6)
    f = lane_frame(*_scene(-0.5, kind=3.0))[0]  # a connector's centre line counts too
    assert math.isclose(float(f[0]), 0.25, abs_tol=1e-6)


def test_no_on_route_lane_near_is_all_zero():
    assert torch.equal(lane_frame(*_scene(-0.5, on_route=0.0))[0], torch.zeros(4))
    assert torch.equal(lane_frame(*_scene(-6.0))[0], torch.zeros(4))
    assert torch.equal(lane_frame(*_scene(-0.5, kind=1.0))[0], torch.zeros(4))  # a border is not a centre line


def test_follows_the_augmentation_reframe():
    polys, attrs, mask = _scene(-0.5)
    b = dict(polys=polys, poly_attrs=attrs, poly_mask=mask, agents=torch.zeros(1, 32, 10), agent_mask=torch.zeros(1, 32, dtype=torch.bool))
    moved = reframe(b, torch.tensor([1.0]), torch.tensor([0.3]), torch.tensor([0.05]))  # ego 0.3 m further left, yawed
    f = lane_frame(moved["polys"], attrs, mask)[0]
    assert math.isclose(float(f[0]) * 2, 0.8, abs_tol=1e-5)  # across the lane, whatever the yaw
    assert math.isclose(float(f[2]), math.sin(-0.05), abs_tol=1e-5)


def test_zero_start_keeps_the_planner_it_fine_tunes():
    torch.manual_seed(0)
    anchors = torch.from_numpy(fit_anchors(np.cumsum(np.ones((60, T_FUT, 2)) * [4.0, 0.0], 1)
                                           + np.random.default_rng(0).normal(size=(60, T_FUT, 2)), np.arange(60) % 3, m_c=2))
    cfg = ModelConfig(d=32, heads=2, enc_layers=1, dec_layers=1, M_c=2)
    old = MomADv2Model(cfg, anchors).eval()
    new = MomADv2Model(ModelConfig(**{**cfg.__dict__, "lane_feat": True}), anchors).eval()
    missing, unexpected = new.load_state_dict(old.state_dict(), strict=False)
    assert not unexpected and missing and all(k.startswith("lane_enc.") for k in missing)
    polys, attrs, mask = _scene(-0.5)
    b = dict(ego=torch.tensor([[10.0, 0, 0, 0, 0]]), agents=torch.zeros(1, 32, 10), agent_mask=torch.zeros(1, 32, dtype=torch.bool),
             polys=polys, poly_attrs=attrs, poly_mask=mask, command=torch.tensor([1]))
    with torch.no_grad():
        assert torch.equal(old.base(b)[2], new.base(b)[2])
        torch.nn.init.normal_(new.lane_enc[-1].weight)  # once trained, the lane moves the plan
        assert not torch.allclose(old.base(b)[2], new.base(b)[2])
