"""MomADv2 on vectorised input: scene encoder, anchor-based planning decoder (baseline), SSM-Q, refinement
head, FM-Ref. Ego-centric frame, 3 commands x M_c anchors, T = 12 waypoints at 0.5 s.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import torch
import torch.nn as nn
import torch.nn.functional as F

from planner.features import AGENT_DIM, EGO_DIM, T_FUT
from planner.features import EGO_SCALE as _EGO_SCALE
from planner.fmref import FMRef, FMRefConfig, cumsum
from planner.ssmq import SSMQ, SSMQConfig

N_CMD = 3
EGO_SCALE = torch.from_numpy(_EGO_SCALE)  # feature / status normalisation (planner.features)


@dataclass
class ModelConfig:
    d: int = 64
    heads: int = 4
    enc_layers: int = 2
    dec_layers: int = 2
    M_c: int = 6
    T: int = T_FUT
    pos_scale: float = 20.0
    lane_feat: bool = False  # the ego's offset and heading in its route lane as an ego-token input (lane_frame)
    ssmq: SSMQConfig = field(default_factory=SSMQConfig)
    fmref: FMRefConfig = field(default_factory=FMRefConfig)

    def to_dict(self):
        return asdict(self)

    @staticmethod
    def from_dict(dct):
        dct = dict(dct)
        dct["ssmq"] = SSMQConfig(**dct.get("ssmq", {}))
        dct["fmref"] = FMRefConfig(**dct.get("fmref", {}))
        return ModelConfig(**dct)


LANE_FEAT_DIM = 4
LANE_NEAR_M = 4.0  # farther than this from every on-route centre line: no lane (the flag is 0)


def lane_frame(polys: torch.Tensor, attrs: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """The ego's place in its lane, from the map polylines of its own frame: (B, P, PTS, 2) points,
    (B, P, 4) attrs [kind, on_route, ...], (B, P) mask -> (B, 4) [lateral offset / 2 m (ego left of the
    centre line > 0, clipped at 4 m), cos - 1 and sin of the lane's heading, lane found (0 / 1)].

    Nearest segment of an on-route lane or connector centre line to the rear axle. Why: the network sees
    this only as a ~1 % shift of its normalised polyline coordinates. Measured (planner/README, seventh
    session): it raised the network alone's LK (0.748 vs 0.668 for the same fine-tune without it) but not
    its EPDMS beyond the spread, so the shipped checkpoint does not use it."""
    a, b = polys[:, :, :-1], polys[:, :, 1:]
    d = b - a
    len2 = (d * d).sum(-1).clamp(min=1e-6)
    t = ((-a * d).sum(-1) / len2).clamp(0.0, 1.0)
    q = a + t[..., None] * d  # the segment's point nearest the origin
    dist = q.norm(dim=-1)  # (B, P, S)
    kind = attrs[..., 0]
    ok = mask & ((kind == 0) | (kind == 3)) & (attrs[..., 1] > 0.5)
    dist = torch.where(ok[..., None], dist, torch.full_like(dist, 1e6))
    flat = dist.flatten(1)
    i = flat.argmin(1)
    best = flat.gather(1, i[:, None])[:, 0]
    dq = d.flatten(1, 2).gather(1, i[:, None, None].expand(-1, 1, 2))[:, 0]
    qq = q.flatten(1, 2).gather(1, i[:, None, None].expand(-1, 1, 2))[:, 0]
    u = dq / dq.norm(dim=-1, keepdim=True).clamp(min=1e-6)
    e_y = u[:, 1] * qq[:, 0] - u[:, 0] * qq[:, 1]  # cross(u, origin - q)
    found = (best < LANE_NEAR_M).to(polys.dtype)
    return torch.stack([e_y.clamp(-4.0, 4.0) / 2.0, u[:, 0] - 1.0, u[:, 1], torch.ones_like(e_y)], -1) * found[:, None]


def mlp(i, h, o):
    return nn.Sequential(nn.Linear(i, h), nn.ReLU(), nn.LayerNorm(h), nn.Linear(h, o))


class DecoderLayer(nn.Module):
    def __init__(self, d, heads):
        super().__init__()
        self.sa = nn.MultiheadAttention(d, heads, batch_first=True)
        self.ca = nn.MultiheadAttention(d, heads, batch_first=True)
        self.ff = nn.Sequential(nn.Linear(d, 2 * d), nn.ReLU(), nn.Linear(2 * d, d))
        self.n1, self.n2, self.n3 = nn.LayerNorm(d), nn.LayerNorm(d), nn.LayerNorm(d)

    def forward(self, q, mem, mem_pad):
        h = self.n1(q)
        q = q + self.sa(h, h, h, need_weights=False)[0]
        h = self.n2(q)
        q = q + self.ca(h, mem, mem, key_padding_mask=mem_pad, need_weights=False)[0]
        return q + self.ff(self.n3(q))


class Heads(nn.Module):
    """Planning classification, trajectory regression (displacements, around the anchor) and status."""

    def __init__(self, d, T):
        super().__init__()
        self.T = T
        self.cls = mlp(d, d, 1)
        self.reg = mlp(d, d, T * 2)
        self.status = mlp(d, d, EGO_DIM)
        nn.init.constant_(self.cls[-1].bias, -4.6)  # bias_init_with_prob(0.01)

    def forward(self, q, anchor_disp):
        B, N, _ = q.shape
        return (self.cls(q)[..., 0], anchor_disp + self.reg(q).view(B, N, self.T, 2),
                self.status(q.mean(1)))


class MomADv2Model(nn.Module):
    def __init__(self, cfg: ModelConfig, anchors: torch.Tensor):
        super().__init__()
        self.cfg = cfg
        d = cfg.d
        self.register_buffer("anchors", anchors.float().reshape(N_CMD * cfg.M_c, cfg.T, 2))  # cumulative
        # encoders
        self.agent_kind = nn.Embedding(4, d)
        self.agent_enc = mlp(AGENT_DIM - 1, d, d)
        self.pt_enc1 = mlp(6, d, d)
        self.pt_enc2 = mlp(2 * d, d, d)
        self.poly_kind = nn.Embedding(4, d)
        self.poly_route = nn.Embedding(2, d)
        self.poly_tl = nn.Embedding(4, d)
        self.poly_speed = nn.Linear(1, d)
        self.poly_pos = mlp(4, d, d)
        self.ego_enc = mlp(2 * EGO_DIM, d, d)
        if cfg.lane_feat:  # zero output: a fine-tune from a planner without it starts from that planner
            self.lane_enc = mlp(LANE_FEAT_DIM, d, d)
            nn.init.zeros_(self.lane_enc[-1].weight)
            nn.init.zeros_(self.lane_enc[-1].bias)
        self.cmd_emb = nn.Embedding(N_CMD, d)
        self.type_emb = nn.Embedding(3, d)
        layer = nn.TransformerEncoderLayer(d, cfg.heads, 2 * d, dropout=0.0, batch_first=True, norm_first=True)
        self.encoder = nn.TransformerEncoder(layer, cfg.enc_layers, enable_nested_tensor=False)
        self.enc_norm = nn.LayerNorm(d)
        # planning decoder
        self.anchor_enc = mlp(cfg.T * 2, d, d)
        self.query_emb = nn.Embedding(N_CMD * cfg.M_c, d)
        self.dec = nn.ModuleList([DecoderLayer(d, cfg.heads) for _ in range(cfg.dec_layers)])
        self.heads = Heads(d, cfg.T)
        # stage II modules
        self.ssmq = SSMQ(d, cfg.ssmq, K_max=cfg.ssmq.K)
        self.ref_heads = Heads(d, cfg.T)  # f_ref (eq. 16), initialised from the baseline heads in stage II
        self.traj_res = mlp(d, d, cfg.T * 2)  # trajectory residual head on the enhanced query
        nn.init.zeros_(self.traj_res[-1].weight)
        nn.init.zeros_(self.traj_res[-1].bias)
        self.fmref = FMRef(d, cfg.T, cfg.fmref, d=d, heads=cfg.heads)

    # ---------------------------------------------------------------------------------------------
    def encode(self, b: dict, ego_keep: torch.Tensor | None = None):
        ps = self.cfg.pos_scale
        a = b["agents"]
        af = torch.cat([a[..., :2] / ps, a[..., 2:4], a[..., 4:6] / 10.0, a[..., 6:7] / 5.0, a[..., 7:8] / 2.0,
                        a[..., 8:9] / 3.0], -1)
        at = self.agent_enc(af) + self.agent_kind(a[..., 9].long().clamp(0, 3)) + self.type_emb.weight[1]
        p = b["polys"]  # (B,P,PTS,2)
        ctr = p.mean(2, keepdim=True)
        vec = torch.cat([p[:, :, 1:] - p[:, :, :-1], p[:, :, -1:] - p[:, :, -2:-1]], 2)
        pf = torch.cat([p / ps, (p - ctr) / 5.0, vec], -1)
        h = self.pt_enc1(pf)
        h = torch.cat([h, h.amax(2, keepdim=True).expand_as(h)], -1)  # amax: max without its indices
        h = self.pt_enc2(h).amax(2)
        at_ = b["poly_attrs"]
        head = torch.atan2(p[:, :, -1, 1] - p[:, :, 0, 1], p[:, :, -1, 0] - p[:, :, 0, 0])
        pos = torch.cat([ctr[:, :, 0] / ps, torch.cos(head)[..., None], torch.sin(head)[..., None]], -1)
        pt = (h + self.poly_kind(at_[..., 0].long().clamp(0, 3)) + self.poly_route(at_[..., 1].long().clamp(0, 1))
              + self.poly_tl(at_[..., 2].long().clamp(0, 3)) + self.poly_speed(at_[..., 3:4] / 15.0)
              + self.poly_pos(pos) + self.type_emb.weight[2])
        ego = b["ego"] / EGO_SCALE.to(b["ego"])
        if ego_keep is None:
            ego_keep = torch.ones_like(ego)
        et = self.ego_enc(torch.cat([ego * ego_keep, ego_keep], -1)) + self.cmd_emb(b["command"]) + self.type_emb.weight[0]
        if self.cfg.lane_feat:
            et = et + self.lane_enc(lane_frame(p, at_, b["poly_mask"]))
        tokens = torch.cat([et[:, None], at, pt], 1)
        pad = torch.cat([torch.zeros_like(b["agent_mask"][:, :1]), ~b["agent_mask"], ~b["poly_mask"]], 1)
        if not self.training and not bool(pad.any()):
            pad = None  # (compacted inference input) unmasked attention takes the faster kernel
        mem = self.enc_norm(self.encoder(tokens, src_key_padding_mask=pad))
        return mem, pad

    def decode(self, mem, pad):
        """Baseline planner: raw planning queries and their candidates. Q_raw (B,N,d), Y_base (B,N,T,2) disp."""
        B = mem.shape[0]
        anc = self.anchors
        q0 = getattr(self, "_q0", None)  # set by freeze_queries() for inference with fixed weights
        if q0 is None:
            q0 = self.anchor_enc(anc.flatten(1) / self.cfg.pos_scale) + self.query_emb.weight
        q = q0[None].expand(B, -1, -1) + mem[:, :1]  # plus the ego (instance) token, as SparseDrive
        for layer in self.dec:
            q = layer(q, mem, pad)
        anchor_disp = torch.cat([anc[:, :1], anc[:, 1:] - anc[:, :-1]], 1)[None]
        cls, Y, status = self.heads(q, anchor_disp)
        return q, cls, Y, status

    @torch.no_grad()
    def freeze_queries(self):
        """Cache the anchor/query embedding (constant once the weights are fixed): inference only."""
        self._q0 = None
        self._q0 = self.anchor_enc(self.anchors.flatten(1) / self.cfg.pos_scale) + self.query_emb.weight

    def base(self, b, ego_keep=None):
        mem, pad = self.encode(b, ego_keep)
        return self.decode(mem, pad)

    def cmd_slice(self, x, cmd):
        """Select the command's M_c candidates: x (B, N, ...) -> (B, M_c, ...)."""
        M = self.cfg.M_c
        idx = cmd[:, None] * M + torch.arange(M, device=x.device)[None]
        return torch.gather(x, 1, idx.view(*idx.shape, *([1] * (x.dim() - 2))).expand(-1, -1, *x.shape[2:]))

    def refine_head(self, Qt, cmd):
        """f_ref on the enhanced command-specific queries: (pi_ssm, Y_ssm, s_ssm)."""
        anc = self.cmd_slice(self.anchors[None].expand(Qt.shape[0], -1, -1, -1), cmd)
        anchor_disp = torch.cat([anc[:, :, :1], anc[:, :, 1:] - anc[:, :, :-1]], 2)
        cls, Y, status = self.ref_heads(Qt, anchor_disp)
        Y = Y + self.traj_res(Qt).view(*Y.shape)
        return cls, Y, status

    def stage2(self, Q_cmd, Yb_cmd, cmd, hist: dict | None, use_ssmq=True, K=None):
        """SSM-Q + f_ref on cached/online baseline outputs (current command's block)."""
        if use_ssmq and hist is not None:
            Qt, info = self.ssmq(Q_cmd, cumsum(Yb_cmd), cmd, hist["hist_Q"], hist["hist_Y"], hist["hist_cmd"],
                                 hist["hist_present"], hist["hist_chain"], hist["rel"], K=K)
        else:
            Qt, info = Q_cmd, {}
        cls, Y, status = self.refine_head(Qt, cmd)
        return Qt, cls, Y, status, info


def focal_loss(logits, target, gamma=2.0, alpha=0.25):
    p = torch.sigmoid(logits)
    ce = F.binary_cross_entropy_with_logits(logits, target, reduction="none")
    pt = p * target + (1 - p) * (1 - target)
    w = alpha * target + (1 - alpha) * (1 - target)
    return (w * (1 - pt) ** gamma * ce).sum(-1).mean()


def planning_loss(cls, Y, status, y_gt, ego_gt, w_cls=0.5, w_reg=1.0, w_status=1.0):
    """SparseDrive/MomAD recipe on the GT command's M_c candidates: WTA on mean cumulative L2, focal cls,
    L1 on the winner's displacements, L1 status. cls (B,M), Y (B,M,T,2) disp, y_gt (B,T,2) disp."""
    err = torch.linalg.norm(cumsum(Y) - cumsum(y_gt)[:, None], dim=-1).mean(-1)
    win = err.argmin(1).detach()
    tgt = F.one_hot(win, cls.shape[1]).to(cls.dtype)
    yw = Y[torch.arange(len(win)), win]
    l_cls = focal_loss(cls, tgt)
    l_reg = F.l1_loss(yw, y_gt)
    l_st = F.l1_loss(status, ego_gt / EGO_SCALE.to(ego_gt))
    return w_cls * l_cls + w_reg * l_reg + w_status * l_st, win, dict(cls=l_cls.item(), reg=l_reg.item(), st=l_st.item())
