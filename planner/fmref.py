"""FM-Ref: the Flow-Matching Trajectory Residual Refiner (paper eqs. 16-30).

x0 = Cumsum(Y_ref)/s (stop-gradient), x1 = Cumsum(Y*)/s, x_tau = (1-tau) x0 + tau x1, v* = x1 - x0;
v_theta = MLP_vel(TransEnc(LN(MLP([phi_q(Q~), phi_x(x_tau), phi_tau(tau)])))) with Q~ stop-gradient;
Euler with S steps at tau_k = (k+0.5)/S (Heun as the solver ablation); eta = eta_min + eta_max sigma(g_flow);
Y_flow_cum = s [x0 + eta (x_S - x0)], Y_flow = Diff(Y_flow_cum).
The waypoints are the transformer's tokens: phi_x embeds each waypoint (plus a learned step embedding),
phi_q and phi_tau are broadcast over them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
import torch.nn as nn
import torch.nn.functional as F


@dataclass
class FMRefConfig:
    scale: float = 20.0  # s, metres
    S: int = 2
    eta_min: float = 0.1
    eta_max: float = 0.9
    solver: str = "euler"
    lambda_fm: float = 1.0
    lambda_flow: float = 0.5
    lambda_delta: float = 1.0
    lambda_cum: float = 1.0


def cumsum(y: torch.Tensor) -> torch.Tensor:
    """Displacement form -> cumulative (absolute) form along T (dim -2)."""
    return torch.cumsum(y, dim=-2)


def diff(yc: torch.Tensor) -> torch.Tensor:
    """Cumulative form -> displacement form (inverse of cumsum)."""
    return torch.cat([yc[..., :1, :], yc[..., 1:, :] - yc[..., :-1, :]], dim=-2)


def flow_times(S: int) -> list[float]:
    return [(k + 0.5) / S for k in range(S)]


def time_embedding(tau: torch.Tensor, dim: int) -> torch.Tensor:
    half = dim // 2
    f = torch.exp(-math.log(1000.0) * torch.arange(half, dtype=tau.dtype, device=tau.device) / half)
    a = tau[..., None] * 1000.0 * f
    return torch.cat([torch.sin(a), torch.cos(a)], -1)


class FMRef(nn.Module):
    def __init__(self, d_q: int, T: int, cfg: FMRefConfig, d: int = 64, heads: int = 4):
        super().__init__()
        self.cfg, self.T, self.d = cfg, T, d
        self.phi_q = nn.Linear(d_q, d)
        self.phi_x = nn.Linear(2, d)
        self.step_emb = nn.Parameter(torch.zeros(1, T, d))
        self.phi_tau = nn.Sequential(nn.Linear(d, d), nn.SiLU(), nn.Linear(d, d))
        self.mlp = nn.Sequential(nn.Linear(3 * d, d), nn.SiLU(), nn.Linear(d, d))
        self.ln = nn.LayerNorm(d)
        self.trans = nn.TransformerEncoderLayer(d, heads, 2 * d, dropout=0.0, batch_first=True, norm_first=True)
        self.vel = nn.Sequential(nn.Linear(d, d), nn.SiLU(), nn.Linear(d, 2))
        self.g_flow = nn.Parameter(torch.tensor(0.0))

    def eta(self) -> torch.Tensor:
        return self.cfg.eta_min + self.cfg.eta_max * torch.sigmoid(self.g_flow)

    def velocity(self, q: torch.Tensor, x: torch.Tensor, tau: torch.Tensor) -> torch.Tensor:
        """q (B, d_q), x (B, T, 2) normalised cumulative, tau (B,) -> v (B, T, 2)."""
        B = x.shape[0]
        zq = self.phi_q(q)[:, None].expand(B, self.T, self.d)
        zx = self.phi_x(x) + self.step_emb
        zt = self.phi_tau(time_embedding(tau, self.d))[:, None].expand(B, self.T, self.d)
        h = self.trans(self.ln(self.mlp(torch.cat([zq, zx, zt], -1))))
        return self.vel(h)

    def integrate(self, q: torch.Tensor, x0: torch.Tensor, S: int | None = None, solver: str | None = None):
        S = S or self.cfg.S
        solver = solver or self.cfg.solver
        x = x0
        for tk in flow_times(S):
            tau = x.new_full((x.shape[0],), tk)
            v = self.velocity(q, x, tau)
            if solver == "heun":  # trapezoidal predictor-corrector over the same step
                x_pred = x + v / S
                v2 = self.velocity(q, x_pred, torch.clamp(tau + 1.0 / S, max=1.0))
                x = x + 0.5 * (v + v2) / S
            else:
                x = x + v / S
        return x

    def refine(self, q: torch.Tensor, y_ref: torch.Tensor, S: int | None = None, solver: str | None = None):
        """Inference (and the L_flow path): y_ref (B, T, 2) displacement form -> (Y_flow disp, Y_flow cum)."""
        s = self.cfg.scale
        x0 = (cumsum(y_ref) / s).detach()  # stop-gradient on the planner trajectory
        xS = self.integrate(q.detach(), x0, S, solver)  # stop-gradient on the enhanced query
        yc = s * (x0 + self.eta() * (xS - x0))
        return diff(yc), yc

    def losses(self, q: torch.Tensor, y_ref: torch.Tensor, y_gt: torch.Tensor) -> dict:
        """L_FM (eq. 26) and L_flow (eqs. 29-30) on the sampler-chosen candidate. y_* (B, T, 2) displacements."""
        cfg = self.cfg
        s = cfg.scale
        x0 = (cumsum(y_ref) / s).detach()
        x1 = cumsum(y_gt) / s
        tau = torch.rand(x0.shape[0], device=x0.device)
        xt = (1 - tau)[:, None, None] * x0 + tau[:, None, None] * x1
        v = self.velocity(q.detach(), xt, tau)
        l_fm = F.mse_loss(v, x1 - x0)
        y_flow, yc_flow = self.refine(q, y_ref)
        l_flow = cfg.lambda_delta * F.l1_loss(y_flow, y_gt) + cfg.lambda_cum * F.l1_loss(yc_flow, cumsum(y_gt))
        return dict(fm=l_fm, flow=l_flow, y_flow=y_flow)
