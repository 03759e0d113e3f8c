"""FM-Ref's Euler integration (paper eq. 27: x_{k+1} = x_k + f/S, tau_k = (k + 0.5)/S, S steps) and
SSM-Q's validity mask (eq. 2: an entry counts only if command-consistent AND temporally continuous).

FM-Ref's network is replaced by a hand-chosen field f(x) = -x so that the integral is known by hand:
Euler with S steps multiplies x0 by (1 - 1/S)^S; Heun (trapezoid over the same step) by
(1 - 1/S + 1/(2 S²))^S.
"""

from __future__ import annotations

import pytest
import torch

from planner.fmref import FMRef, FMRefConfig, cumsum
from planner.ssmq import SSMQ, SSMQConfig

D, T = 8, 4


def _fm(S: int, solver: str = "euler", seen: list | None = None) -> FMRef:
    torch.manual_seed(0)
    fm = FMRef(D, T, FMRefConfig(S=S, solver=solver), d=8, heads=2)

    def field(q, x, tau):
        if seen is not None:
            seen.append(round(float(tau[0]), 6))
        return -x

    fm.velocity = field
    return fm


def _factor(S: int, solver: str) -> float:
    return (1 - 1 / S) ** S if solver == "euler" else (1 - 1 / S + 1 / (2 * S * S)) ** S


X0 = torch.tensor([[[1.0, 0.5], [2.0, -1.0], [3.0, 0.25], [4.0, 2.0]]])


@pytest.mark.parametrize("solver", ["euler", "heun"])
@pytest.mark.parametrize("S", [1, 2, 4])
def test_integrate_takes_S_steps_of_size_1_over_S(S, solver):
    # S from the config
    x = _fm(S, solver).integrate(torch.zeros(1, D), X0)
    assert torch.allclose(x, X0 * _factor(S, solver), atol=1e-6)
    # S passed at call time overrides the config (the planner's `S=` option)
    other = 3 if S != 3 else 2
    x = _fm(other, solver).integrate(torch.zeros(1, D), X0, S=S)
    assert torch.allclose(x, X0 * _factor(S, solver), atol=1e-6)


@pytest.mark.parametrize("S", [1, 2, 4])
def test_euler_evaluates_the_field_at_the_S_midpoint_times(S):
    seen: list[float] = []
    _fm(5, seen=seen).integrate(torch.zeros(1, D), X0, S=S)
    assert seen == [round((k + 0.5) / S, 6) for k in range(S)]


def test_refine_applies_the_gated_integral():
    # y_cum = s [x0 + eta (x_S - x0)] with x0 = cumsum(y)/s: here x_S = x0 (1 - 1/4)^4 for S = 4
    fm = _fm(4)
    y = torch.tensor([[[5.0, 0.0], [5.0, 1.0], [5.0, -1.0], [5.0, 0.0]]])
    _, yc = fm.refine(torch.zeros(1, D), y)
    eta = float(fm.eta().detach())
    assert torch.allclose(yc, cumsum(y) * (1 - eta * (1 - 0.75 ** 4)), atol=1e-5)


# ---------------------------------------------------------------------------------------- SSM-Q
MC, K = 2, 3
N = 3 * MC


def _straight(speed, lateral=0.0):
    t = torch.arange(1, T + 1, dtype=torch.float32) * 0.5
    return torch.stack([speed * t, torch.full_like(t, lateral)], -1)


def _inputs(chain):
    torch.manual_seed(1)
    return dict(Q=torch.randn(1, MC, D), Y_cur=torch.stack([_straight(10.0), _straight(10.0, 3.0)])[None],
                cmd=torch.tensor([1]), hist_Q=torch.randn(1, K, N, D),
                hist_Y=torch.stack([_straight(10.0, (i % 2) * 3.0) for i in range(N)])[None, None].repeat(1, K, 1, 1, 1),
                hist_cmd=torch.tensor([[1, 1, 1]]), hist_present=torch.tensor([[True, True, True]]),
                hist_chain=torch.tensor([list(chain)]),
                rel=torch.tensor([[[-5.0 * (k + 1), 0.0, 0.0] for k in range(K)]]))


def _ssmq(strategy):
    torch.manual_seed(0)
    m = SSMQ(D, SSMQConfig(K=K, M_c=MC, strategy=strategy), K_max=K)
    with torch.no_grad():
        m.g_global.fill_(3.0)
    return m


@pytest.mark.parametrize("strategy", ["continuity", "alignment", "full"])
def test_entry_off_the_continuity_chain_is_not_retrieved(strategy):
    # Entries 1 and 2 (t-2, t-3) are present and command-consistent but not the current frame's
    # predecessors (chi_t^(-k) != chi_{t-k}): eq. 2 masks them, so entry 0 alone carries weight 1.
    m = _ssmq(strategy)
    info = m.retrieve(**_inputs((True, False, False)))
    assert info["m"][0].tolist() == [True, False, False]
    assert float(info["n_valid"][0]) == 1.0
    assert torch.all(info["w"][0, 1:] == 0)
    assert torch.allclose(info["w"][0, 0], torch.ones(MC), atol=1e-4)


def test_broken_chain_everywhere_leaves_the_query_unchanged():
    m = _ssmq("full")
    x = _inputs((False, False, False))
    Qt, info = m(**x)
    assert float(info["n_valid"][0]) == 0.0
    assert torch.equal(Qt, x["Q"])


def test_command_only_strategy_ignores_the_chain():
    info = _ssmq("command").retrieve(**_inputs((True, False, False)))
    assert info["m"][0].tolist() == [True, True, True]
