"""Open-loop and scenario-level metrics on hand-made arrays; expected values from the definitions."""

import numpy as np
import pytest

from cosim.evaluation.closedloop import ClosedLoopConfig, bench2drive, nuplan_cls, speed_limit_compliance
from cosim.evaluation.openloop import diversity, l2_at, to_local, tpc, tpc_time_aligned
from cosim.types import AgentType

CFG = ClosedLoopConfig()


def _straight(F, N, v=10.0, dy=0.0):
    t = 0.5 * np.arange(1, N + 1)
    p = np.zeros((F, N, 3))
    p[..., 0] = v * t
    p[..., 1] = dy
    return p


def test_l2_is_the_mean_position_error_at_each_horizon():
    plans, truth = _straight(3, 12), _straight(3, 12)
    truth[..., 1] = 2.0  # 2 m lateral error everywhere
    truth[0, 1, 1] = 5.0  # frame 0 at 1 s: 5 m
    out = l2_at(plans, truth, np.ones((3, 12), bool))
    assert out["l2_1s"] == pytest.approx((5 + 2 + 2) / 3)
    assert out["l2_6s"] == pytest.approx(2.0)


def test_tpc_compares_the_same_waypoint_index_and_skips_broken_chains():
    p = _straight(3, 12)
    p[1, :, 1] = 1.0  # frame 1 differs by 1 m everywhere from frames 0 and 2
    out = tpc(p, np.array([False, True, True]))
    assert out["tpc_1s"] == pytest.approx(1.0) and out["tpc_6s"] == pytest.approx(1.0)
    out = tpc(p, np.array([False, False, True]))  # only the pair (1, 2) counts
    assert out["tpc_3s"] == pytest.approx(1.0)


def test_time_aligned_tpc_is_zero_for_a_consistent_plan():
    # plan f starts 5 m further along the same line: shifted by one waypoint, the plans agree
    plans = np.stack([_straight(1, 12)[0] + [5.0 * f, 0, 0] for f in range(3)])
    assert tpc_time_aligned(plans, np.array([False, True, True])) == pytest.approx(0.0, abs=1e-12)


def test_diversity_zero_for_collapsed_modes_and_bounded_by_one():
    c = np.repeat(_straight(2, 12)[:, None], 4, axis=1)
    assert diversity(c)["div_avg"] == pytest.approx(0.0, abs=1e-9)
    c2 = c.copy()
    c2[:, 1, :, 1] = 3.0
    c2[:, 2, :, 1] = -3.0
    d = diversity(c2)
    assert 0.0 < d["div_1s"] <= 1.0
    # at 1 s: points (10,0),(10,3),(10,-3),(10,0): pairwise mean = (3+3+0+6+3+3)/6 = 3,
    # scale = mean norm = (10 + 2*sqrt(109) + 10)/4
    assert d["div_1s"] == pytest.approx(3.0 / ((20 + 2 * np.sqrt(109)) / 4), rel=1e-6)


def test_to_local_puts_the_origin_pose_at_zero():
    o = np.array([[10.0, 5.0, np.pi / 2]])
    p = np.array([[[10.0, 8.0, np.pi / 2]]])
    assert np.allclose(to_local(p, o), [[[3.0, 0.0, 0.0]]])


def test_speed_limit_compliance():
    v = np.full(100, 15.0)
    assert speed_limit_compliance(v, np.full(100, 15.0), 0.1, CFG) == 1.0
    # 1.115 m/s over the limit all the time = half the max overspeed -> 0.5
    assert speed_limit_compliance(v, np.full(100, 15.0 - 1.115), 0.1, CFG) == pytest.approx(0.5)
    assert speed_limit_compliance(v, np.full(100, 5.0), 0.1, CFG) == 0.0


def test_nuplan_cls_multiplies_and_weights():
    kw = dict(dac=1.0, ddc=1.0, ttc=1.0, speed_limit=1.0, comfort=1.0, cfg=CFG)
    assert nuplan_cls(at_fault_nc=1.0, ego_progress_m=100, expert_progress_m=100, **kw)["cls"] == pytest.approx(1.0)
    half = nuplan_cls(at_fault_nc=1.0, ego_progress_m=50, expert_progress_m=100, **kw)["cls"]
    assert half == pytest.approx((5 + 5 * 0.5 + 4 + 2) / 16)
    assert nuplan_cls(at_fault_nc=1.0, ego_progress_m=10, expert_progress_m=100, **kw)["cls"] == 0.0  # < 20 %
    assert nuplan_cls(at_fault_nc=0.0, ego_progress_m=100, expert_progress_m=100, **kw)["cls"] == 0.0


def test_bench2drive_penalties_and_success():
    ok = bench2drive(route_completion=1.0, collided_kinds=[], red_light_runs=0, ego_speed_mps=np.full(5, 8.0),
                     others_speed_mps=np.full(5, 10.0), comfort=1.0, cfg=CFG)
    assert ok["driving_score"] == 100.0 and ok["success"] and ok["efficiency"] == pytest.approx(80.0)
    bad = bench2drive(route_completion=0.5, collided_kinds=[AgentType.CAR, AgentType.PEDESTRIAN], red_light_runs=1,
                      ego_speed_mps=np.ones(3), others_speed_mps=np.ones(3), comfort=None, cfg=CFG)
    assert bad["driving_score"] == pytest.approx(50.0 * 0.6 * 0.5 * 0.7) and not bad["success"]
