"""Temporal encoders for SSM-Q, plain PyTorch (no CUDA kernels).

SelectiveSSMEncoder is the paper's encoder (eqs. 11-12): layer norm, causal depthwise convolution,
input-dependent (selective) scan, SiLU gate, residual connection (a Mamba block). The scan is the
sequential loop: L = K + 1 = 5 tokens, where a parallel scan gains nothing (planner-notes §4).
The other encoders are the paper's temporal-model ablation (concat+MLP, GRU, LSTM, transformer,
vanilla (non-selective, time-invariant) SSM). All map (B, L, d) -> (B, L, d); SSM-Q uses the last token.
"""

from __future__ import annotations

import math

import torch
import torch.nn as nn
import torch.nn.functional as F

from planner.memory import TEMPORAL_MODELS  # noqa: F401 (re-exported)


class SelectiveSSMBlock(nn.Module):
    def __init__(self, d: int, d_state: int = 16, expand: int = 2, d_conv: int = 4, selective: bool = True):
        super().__init__()
        self.d_in = d_in = expand * d
        self.d_state, self.selective = d_state, selective
        self.dt_rank = math.ceil(d / 16)
        self.norm = nn.LayerNorm(d)
        self.in_proj = nn.Linear(d, 2 * d_in)
        self.conv = nn.Conv1d(d_in, d_in, d_conv, groups=d_in, padding=d_conv - 1)  # causal: crop the tail
        if selective:  # delta, B, C depend on the input token
            self.x_proj = nn.Linear(d_in, self.dt_rank + 2 * d_state, bias=False)
            self.dt_proj = nn.Linear(self.dt_rank, d_in)
            dt = torch.exp(torch.rand(d_in) * (math.log(0.1) - math.log(1e-3)) + math.log(1e-3))
            with torch.no_grad():
                self.dt_proj.bias.copy_(dt + torch.log(-torch.expm1(-dt)))  # softplus^-1(dt)
        else:  # vanilla SSM: time-invariant delta, B, C
            self.dt_log = nn.Parameter(torch.log(torch.full((d_in,), 0.05)))
            self.B = nn.Parameter(torch.randn(d_in, d_state) / math.sqrt(d_state))
            self.C = nn.Parameter(torch.randn(d_in, d_state) / math.sqrt(d_state))
        self.A_log = nn.Parameter(torch.log(torch.arange(1, d_state + 1, dtype=torch.float32)).repeat(d_in, 1))
        self.D = nn.Parameter(torch.ones(d_in))
        self.out_proj = nn.Linear(d_in, d)

    def _causal_conv(self, u: torch.Tensor, L: int) -> torch.Tensor:
        """self.conv (depthwise, causal: the tail cropped) as d_conv shifted products: the same values to float
        rounding (~2e-7), at a third of Conv1d's cost on a few tokens (its call, and mkldnn's, dominate)."""
        k = self.conv.kernel_size[0]
        up = F.pad(u, (0, 0, k - 1, 0))  # (B, k - 1 + L, d_in): zeros before the first token
        w = self.conv.weight[:, 0, :]  # (d_in, k)
        out = self.conv.bias + up[:, 0:L] * w[:, 0]
        for j in range(1, k):
            out = out + up[:, j:j + L] * w[:, j]
        return out

    def forward(self, x: torch.Tensor, last_only: bool = False) -> torch.Tensor:  # (B, L, d)
        """last_only: return only the last token (B, 1, d), skipping the other outputs (same value)."""
        L = x.shape[1]
        xz = self.in_proj(self.norm(x))
        u, z = xz.chunk(2, dim=-1)
        u = self._causal_conv(u, L)
        u = F.silu(u)
        A = -torch.exp(self.A_log)  # (d_in, N)
        if self.selective:
            dbc = self.x_proj(u)
            dt, Bm, Cm = torch.split(dbc, [self.dt_rank, self.d_state, self.d_state], dim=-1)
            dt = F.softplus(self.dt_proj(dt))  # (B, L, d_in)
        else:
            dt = torch.exp(self.dt_log).expand(u.shape)
            Bm = Cm = None
        h = u.new_zeros(u.shape[0], self.d_in, self.d_state)
        ys = []
        for t in range(L):  # selective scan, sequential
            dA = torch.exp(dt[:, t, :, None] * A)
            if self.selective:
                dBu = dt[:, t, :, None] * Bm[:, t, None, :] * u[:, t, :, None]
                h = dA * h + dBu
                if not last_only or t == L - 1:
                    ys.append((h * Cm[:, t, None, :]).sum(-1))
            else:
                h = dA * h + dt[:, t, :, None] * self.B * u[:, t, :, None]
                if not last_only or t == L - 1:
                    ys.append((h * self.C).sum(-1))
        if last_only:
            x, u, z = x[:, -1:], u[:, -1:], z[:, -1:]
        y = torch.stack(ys, 1) + u * self.D
        y = y * F.silu(z)  # SiLU gate
        return x + self.out_proj(y)  # residual


class SelectiveSSMEncoder(nn.Module):
    def __init__(self, d: int, n_layers: int = 1, selective: bool = True):
        super().__init__()
        self.layers = nn.ModuleList([SelectiveSSMBlock(d, selective=selective) for _ in range(n_layers)])
        self.norm = nn.LayerNorm(d)

    def forward(self, x, last_only: bool = False):
        for i, blk in enumerate(self.layers):
            x = blk(x, last_only=last_only and i == len(self.layers) - 1)
        return self.norm(x)


class RNNEncoder(nn.Module):
    def __init__(self, d: int, kind: str):
        super().__init__()
        self.rnn = (nn.GRU if kind == "gru" else nn.LSTM)(d, d, batch_first=True)
        self.out = nn.Linear(d, d)

    def forward(self, x):
        return x + self.out(self.rnn(x)[0])


class ConcatMLPEncoder(nn.Module):
    def __init__(self, d: int, L: int):
        super().__init__()
        self.L = L
        self.mlp = nn.Sequential(nn.Linear(d * L, 2 * d), nn.ReLU(), nn.Linear(2 * d, d))

    def forward(self, x):
        B, L, d = x.shape
        if L < self.L:  # shorter memory: pad the oldest slots with zeros
            x = torch.cat([x.new_zeros(B, self.L - L, d), x], 1)
        out = x[:, -1] + self.mlp(x[:, -self.L:].reshape(B, -1))
        return torch.cat([x[:, :-1], out[:, None]], 1)


class TransformerTemporalEncoder(nn.Module):
    def __init__(self, d: int, L: int):
        super().__init__()
        self.pos = nn.Parameter(torch.zeros(1, L, d))
        self.enc = nn.TransformerEncoderLayer(d, 4, 2 * d, dropout=0.0, batch_first=True, norm_first=True)

    def forward(self, x):
        L = x.shape[1]
        mask = torch.triu(torch.ones(L, L, dtype=torch.bool, device=x.device), 1)
        return self.enc(x + self.pos[:, -L:], src_mask=mask)




def make_temporal(kind: str, d: int, K_max: int) -> nn.Module:
    L = K_max + 1
    if kind == "ssm":
        return SelectiveSSMEncoder(d, selective=True)
    if kind == "vssm":
        return SelectiveSSMEncoder(d, selective=False)
    if kind in ("gru", "lstm"):
        return RNNEncoder(d, kind)
    if kind == "mlp":
        return ConcatMLPEncoder(d, L)
    if kind == "transformer":
        return TransformerTemporalEncoder(d, L)
    raise ValueError(kind)
