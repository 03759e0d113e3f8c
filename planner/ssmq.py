"""SSM-Q: the Selective State-Space Planning Memory Query module (paper eqs. 1-15, appendix A.5).

Shapes: B batch, K memory slots (slot k-1 holds frame t-k), N = 3*M_c candidates, T waypoints, d width.
Trajectories here are cumulative (absolute) ego-frame positions of their own frame; the memory stores the
baseline (pre-enhancement) ones in displacement form's cumulative sum.

`PlanningMemory` is the online, token-keyed FIFO (read before write, reset rules); `SSMQ` the
differentiable retrieval / alignment / aggregation / gating / SSM encoding / injection, batched so that
stage II trains it on cached windows and the planner runs it at batch 1.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
import torch.nn as nn

from planner.memory import MEMORY_STRATEGIES, MemoryEntry  # noqa: F401 (re-exported)
from planner.memory import PlanningMemory as _Memory
from planner.selective_ssm import SelectiveSSMEncoder, make_temporal



@dataclass
class SSMQConfig:
    K: int = 4  # memory length (FIFO entries)
    M_c: int = 6
    alpha: float = 2.0  # m, similarity sensitivity  exp(-d/alpha)
    beta: float = 2.0  # frames, temporal decay  exp(-k/beta)
    K0: float = 2.0  # valid entries for full count reliability
    d0: float = 2.0  # m, distance-reliability threshold
    gamma_d: float = 0.5  # m, sharpness of the distance gate
    rho: float = 0.2  # |U| <= rho |Q|
    res_scale: float = 1.0  # the fixed residual scale inside g
    eps: float = 1e-6
    dt_frame: float = 0.5
    dt_traj: float = 0.5
    strategy: str = "full"
    temporal: str = "ssm"


def se2_apply(xy: torch.Tensor, pose: torch.Tensor) -> torch.Tensor:
    """Points given in a frame whose origin sits at pose=(x, y, yaw) (in the target frame) -> target frame.

    xy (..., P, 2), pose (..., 3) broadcast over P.
    """
    c, s = torch.cos(pose[..., 2])[..., None], torch.sin(pose[..., 2])[..., None]
    x, y = xy[..., 0], xy[..., 1]
    return torch.stack([c * x - s * y + pose[..., 0:1], s * x + c * y + pose[..., 1:2]], -1)


def relative_pose(pose_hist: torch.Tensor, pose_cur: torch.Tensor) -> torch.Tensor:
    """T_{t<-t-k}: the historical ego pose expressed in the current ego frame. World poses (..., 3)."""
    d = pose_hist[..., :2] - pose_cur[..., :2]
    c, s = torch.cos(pose_cur[..., 2]), torch.sin(pose_cur[..., 2])
    dyaw = torch.atan2(torch.sin(pose_hist[..., 2] - pose_cur[..., 2]), torch.cos(pose_hist[..., 2] - pose_cur[..., 2]))
    return torch.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1], dyaw], -1)


def shifted_distance(y_hist: torch.Tensor, y_cur: torch.Tensor, rel: torch.Tensor, k: torch.Tensor,
                     dt_frame: float = 0.5, dt_traj: float = 0.5) -> tuple[torch.Tensor, torch.Tensor]:
    """D_shift (eqs. 45-48) between every historical and every current candidate.

    y_hist (B, K, Nh, T, 2) cumulative in the historical frame; y_cur (B, Nc, T, 2) cumulative in the current
    frame; rel (B, K, 3) historical ego pose in the current frame; k (K,) frame offsets.
    Returns D (B, K, Nc, Nh) and overlap-valid (K,) bool (s_k < T).
    """
    B, K, Nh, T, _ = y_hist.shape
    yh = se2_apply(y_hist, rel[:, :, None, :])  # into the current frame
    # waypoint times of the current plan, seen from the historical frame's clock
    shift = k.to(y_hist.dtype) * dt_frame / dt_traj  # s_k before rounding
    frac = shift - torch.floor(shift)
    integral = frac.abs() < 1e-6
    s_k = torch.round(shift).long()
    valid = s_k < T
    # historical trajectory with its origin prepended (waypoint index 0 = the ego at t-k)
    origin = rel[:, :, None, None, :2].expand(B, K, Nh, 1, 2)
    yh0 = torch.cat([origin, yh], 3)  # (B,K,Nh,T+1,2), index l <-> time l*dt_traj in the historical clock
    idx = torch.arange(1, T + 1, device=y_hist.device)
    D = y_hist.new_zeros(B, K, y_cur.shape[1], Nh)
    for kk in range(K):
        if not bool(valid[kk]):
            D[:, kk] = float("inf")
            continue
        if bool(integral[kk]):  # drop the first s_k waypoints: current l <-> historical l + s_k
            n = T - int(s_k[kk])
            ali = yh[:, kk, :, int(s_k[kk]):, :]  # (B,Nh,n,2)
        else:  # linear interpolation at the current waypoints' times
            tq = idx.to(y_hist.dtype) + shift[kk]
            keep = tq <= T
            n = int(keep.sum())
            tq = tq[keep]
            lo = torch.floor(tq).long()
            hi = torch.clamp(lo + 1, max=T)
            f = (tq - lo.to(tq.dtype))[None, None, :, None]
            ali = yh0[:, kk, :, lo] * (1 - f) + yh0[:, kk, :, hi] * f
        cur = y_cur[:, :, :n, :]  # (B,Nc,n,2)
        D[:, kk] = torch.linalg.norm(cur[:, :, None] - ali[:, None], dim=-1).mean(-1)
    return D, valid


class SSMQ(nn.Module):
    def __init__(self, d: int, cfg: SSMQConfig, K_max: int = 4):
        super().__init__()
        self.cfg, self.K_max = cfg, K_max
        self.encoder = make_temporal(cfg.temporal, d, K_max)
        self.g_global = nn.Parameter(torch.tensor(-1.0))  # sigma(-1)=0.27 at init: starts near identity
        self.cand_gate = nn.Linear(2 * d, 1)
        nn.init.zeros_(self.cand_gate.weight)
        nn.init.constant_(self.cand_gate.bias, 0.0)

    def retrieve(self, Q: torch.Tensor, Y_cur: torch.Tensor, cmd: torch.Tensor, hist_Q: torch.Tensor,
                 hist_Y: torch.Tensor, hist_cmd: torch.Tensor, hist_present: torch.Tensor,
                 hist_chain: torch.Tensor, rel: torch.Tensor, k: torch.Tensor | None = None) -> dict:
        """Validity (eq. 2), alignment (eqs. 3-4), weights (eqs. 5-7), reliability (eqs. 8-10).

        Q (B, M_c, d) current command's raw queries; Y_cur (B, M_c, T, 2) their baseline cumulative trajectories;
        cmd (B,); hist_Q (B, K, N, d); hist_Y (B, K, N, T, 2); hist_cmd (B, K); hist_present (B, K) bool
        (entry exists); hist_chain (B, K) bool (chi_t^(-k) == chi_{t-k}); rel (B, K, 3).
        """
        cfg = self.cfg
        B, K, N, d = hist_Q.shape
        M = cfg.M_c
        st = cfg.strategy
        if k is None:
            k = torch.arange(1, K + 1, device=Q.device)
        nonzero = hist_Q.abs().flatten(2).sum(-1) > 0
        m = hist_present & nonzero
        if st in ("command", "continuity", "alignment", "full"):
            m = m & (hist_cmd == cmd[:, None])
        if st in ("continuity", "alignment", "full"):
            m = m & hist_chain
        # only the current command's block of every historical frame is eligible (idx(c,h) = c*M_c + h)
        gidx = cmd[:, None] * M + torch.arange(M, device=Q.device)[None]  # (B, M)
        hQ = torch.gather(hist_Q, 2, gidx[:, None, :, None].expand(B, K, M, d))
        hY = torch.gather(hist_Y, 2, gidx[:, None, :, None, None].expand(B, K, M, *hist_Y.shape[-2:]))
        D, ovl = shifted_distance(hY, Y_cur, rel, k, cfg.dt_frame, cfg.dt_traj)  # (B,K,Mc,Mh)
        m = m & ovl[None]
        if st in ("alignment", "full"):
            dmin, hstar = D.min(-1)  # (B,K,Mc)
        else:  # fixed candidate index across time
            hstar = torch.arange(M, device=Q.device)[None, None].expand(B, K, M)
            dmin = torch.gather(D, 3, hstar[..., None])[..., 0]
        Qh = torch.gather(hQ, 2, hstar[..., None].expand(B, K, M, d))  # (B,K,Mc,d)
        mk = m[..., None].to(Q.dtype)  # (B,K,1)
        dsafe = torch.where(torch.isfinite(dmin), dmin, torch.full_like(dmin, 1e4))
        decay = torch.exp(-k.to(Q.dtype) / cfg.beta)[None, :, None]
        if st == "full":
            phi = mk * torch.exp(-dsafe / cfg.alpha) * decay
        else:
            phi = mk * decay.expand(B, K, M)
        w = phi / (phi.sum(1, keepdim=True) + cfg.eps)  # (B,K,Mc)
        n_valid = m.sum(1).to(Q.dtype)  # (B,)
        r_cnt = torch.clamp(n_valid / cfg.K0, max=1.0)[:, None]
        if st == "full":
            dm = torch.where(m[..., None].expand_as(dsafe), dsafe, torch.full_like(dsafe, 1e4)).min(1).values
            r_dist = torch.sigmoid((cfg.d0 - dm) / cfg.gamma_d)
        else:
            r_dist = torch.ones_like(r_cnt).expand(B, M)
        Qbar = (w[..., None] * Qh).sum(1)
        return dict(m=m, w=w, hstar=hstar, d=dmin, Qh=Qh, Qbar=Qbar, r=r_cnt * r_dist, n_valid=n_valid)

    def forward(self, Q: torch.Tensor, Y_cur: torch.Tensor, cmd: torch.Tensor, hist_Q, hist_Y, hist_cmd,
                hist_present, hist_chain, rel, K: int | None = None) -> tuple[torch.Tensor, dict]:
        """Returns the enhanced queries Q~ (B, M_c, d) and the retrieval info."""
        cfg = self.cfg
        K = cfg.K if K is None else K
        if cfg.strategy == "none" or K == 0 or hist_Q.shape[1] == 0:
            return Q, dict(n_valid=torch.zeros(Q.shape[0]), U=torch.zeros_like(Q))
        sl = slice(0, K)
        info = self.retrieve(Q, Y_cur, cmd, hist_Q[:, sl], hist_Y[:, sl], hist_cmd[:, sl], hist_present[:, sl],
                             hist_chain[:, sl], rel[:, sl])
        B, M, d = Q.shape
        # historical tokens scaled by their aggregation weight (x n_valid, so that equal weights leave them as
        # retrieved); invalid entries become zero tokens. Sequence oldest -> newest, current last (eq. 11).
        scale = (info["w"] * info["n_valid"][:, None, None])[..., None]
        hist_tok = (scale * info["Qh"]).flip(1)  # (B,K,M,d), oldest first
        Z = torch.cat([hist_tok, Q[:, None]], 1).permute(0, 2, 1, 3).reshape(B * M, K + 1, d)
        if isinstance(self.encoder, SelectiveSSMEncoder) and not torch.is_grad_enabled():
            H = self.encoder(Z, last_only=True)[:, -1].reshape(B, M, d)  # eq. 12 (only H[-1] is computed)
        else:
            H = self.encoder(Z)[:, -1].reshape(B, M, d)  # eq. 12
        dQ = torch.tanh(H - Q)  # eq. 13
        has = (info["n_valid"] > 0).to(Q.dtype)[:, None, None]
        g = has * torch.sigmoid(self.g_global) * info["r"][..., None] \
            * torch.sigmoid(self.cand_gate(torch.cat([Q, H], -1))) * cfg.res_scale
        U = g * dQ
        lim = cfg.rho * torch.linalg.norm(Q, dim=-1, keepdim=True)  # eq. 14: Clip(., rho |Q|)
        nrm = torch.linalg.norm(U, dim=-1, keepdim=True)
        U = U * torch.clamp(lim / (nrm + 1e-12), max=1.0)
        Qt = torch.where(has > 0, Q + U, Q)  # eq. 15; exactly Q when no entry is valid
        info["U"] = U
        info["g"] = g
        return Qt, info


class PlanningMemory(_Memory):
    """planner.memory.PlanningMemory whose `read` gives torch tensors (the torch engine, training's checks), its
    relative poses computed in torch (the torch engine's bits, as before the numpy engine)."""

    def read(self, chi: int, prev: int, time_s: float, pose: np.ndarray, N: int, d: int, T: int) -> dict:
        """Tensors for SSMQ at batch 1. Applies the reset rules for the current frame first."""
        return {k: torch.from_numpy(v) for k, v in super().read(chi, prev, time_s, pose, N, d, T).items()}

    def _relative(self, poses: np.ndarray, pose: np.ndarray) -> np.ndarray:
        return relative_pose(torch.as_tensor(poses, dtype=torch.float32),
                             torch.as_tensor(pose, dtype=torch.float32)).numpy()
