"""MomADv2's inference path in numpy: the trained network, without importing torch.

Why: at batch 1 the network is a few hundred small operations, so its cost is per operation, and torch's
per-operation cost (even as frozen TorchScript, planner.traced) is several times numpy's; importing torch
also costs seconds, once per process (`cosim sim` start-up, every batch worker). The function is
planner.model's, in float32, to float32 rounding: some products are regrouped where numpy pays per call or per
pass (LayerNorms folded into the Linears they feed, FM-Ref's first Linear split by input, stacked operands as one
BLAS product, LayerNorm's sums as products); tests/planner/test_numpy_net.py compares the two engines on real and
random frames. Training, the diagnostics and the temporal models other than the (vanilla or selective) SSM stay
on torch (`momadv2:engine=torch`).

Weights come from the checkpoint once (that conversion imports torch) and are kept as .npz beside the
traces (cosim.cache), keyed by the checkpoint's bytes: later processes read the .npz alone.
"""

from __future__ import annotations

import json
import math
import os

import numpy as np

from cosim.cache import cache_dir
from planner.features import EGO_SCALE
from planner.numpy_ops import F32, max_points, mm, normalise, relu, sigmoid, silu, softplus

NUMPY_TEMPORAL = ("ssm", "vssm")  # the temporal models this engine runs (the others: engine=torch)


def uses_torch(opts: str) -> bool:
    """Whether a `momadv2:` option string runs the torch engine (asked for, or a temporal model this one lacks)."""
    kv = dict(p.strip().partition("=")[::2] for p in (opts or "").split(",") if "=" in p)
    return kv.get("engine", "").strip() == "torch" or kv.get("temporal", "ssm").strip() not in NUMPY_TEMPORAL


# ---- weights ------------------------------------------------------------------------------------------------
def _convert(ckpt: str) -> dict:
    """The checkpoint's arrays as numpy (imports torch; planner.agent.load_model validates the file)."""
    from planner.agent import load_model

    model, variants, meta = load_model(ckpt)
    arrays = {f"sd/{k}": v.detach().numpy() for k, v in model.state_dict().items()}
    for kind, sd in variants.items():
        arrays.update({f"var/{kind}/{k}": v.detach().numpy() for k, v in sd.items()})
    arrays["config"] = np.array(json.dumps(model.cfg.to_dict()))
    arrays["meta"] = np.array(json.dumps(meta))
    return arrays


CACHE_FORMAT = 1  # part of the cache key: a change to what _convert writes never reads an older entry


def load_weights(ckpt: str, digest: str) -> tuple[dict, dict, dict, dict]:
    """(config dict, state dict, {temporal: state dict of its SSM-Q}, meta) of a checkpoint, numpy float32."""
    path = os.path.join(cache_dir(), "numpy", f"{digest[:24]}-v{CACHE_FORMAT}.npz")
    arrays = None
    if os.path.isfile(path):
        try:
            with np.load(path, allow_pickle=False) as z:
                arrays = {k: z[k] for k in z.files}
            if not {"config", "meta", "sd/anchors"} <= set(arrays):
                arrays = None  # an incomplete entry (a copy cut short): converted again
        except Exception:  # noqa: BLE001 - a damaged cache entry is converted again
            arrays = None
    if arrays is None:
        arrays = _convert(ckpt)
        try:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            tmp = f"{path}.{os.getpid()}.tmp.npz"
            np.savez(tmp, **arrays)
            os.replace(tmp, path)  # atomic: parallel workers never read half a file
        except OSError:
            pass
    cfg, meta = json.loads(str(arrays["config"])), json.loads(str(arrays["meta"]))
    sd = {k[3:]: v for k, v in arrays.items() if k.startswith("sd/")}
    variants: dict = {}
    for k, v in arrays.items():
        if k.startswith("var/"):
            kind, name = k[4:].split("/", 1)
            variants.setdefault(kind, {})[name] = v
    return cfg, sd, variants, meta


class NumpyNetwork:
    """planner.model.MomADv2Model's inference (base, stage2 with SSM-Q, refine head, FM-Ref) on numpy."""

    def __init__(self, cfg: dict, sd: dict, ssmq_sd: dict | None = None, temporal: str = "ssm",
                 strategy: str = "full"):
        self.cfg, self.temporal, self.strategy = cfg, temporal, strategy
        sd = dict(sd)
        if ssmq_sd is not None:  # a trained temporal variant's SSM-Q replaces the checkpoint's
            sd = {k: v for k, v in sd.items() if not k.startswith("ssmq.")}
            sd.update({f"ssmq.{k}": v for k, v in ssmq_sd.items()})
        self.p = {k: np.ascontiguousarray(v, F32) if v.dtype.kind == "f" else v for k, v in sd.items()}
        # Linear weights transposed once: x @ W.T is the hot operation
        self.wt = {k[:-7]: np.ascontiguousarray(v.T) for k, v in self.p.items() if k.endswith(".weight") and v.ndim == 2}
        self._fold: dict = {}  # (LayerNorm, Linear) -> folded (W^T, bias)
        self.d, self.heads, self.M, self.T = cfg["d"], cfg["heads"], cfg["M_c"], cfg["T"]
        self.N = 3 * self.M
        # attention's 1/sqrt(head dim): a power of two (head dim 4, 16, 64, ...) scales the queries' projection exactly,
        # so it is folded into those weights (the same bits as scaling the scores, one pass over them fewer)
        scale = 1.0 / math.sqrt(self.d // self.heads)
        self._q_scale = F32(scale) if math.frexp(scale)[0] == 0.5 else None
        anc = self.p["anchors"]  # (N, T, 2) cumulative
        self.anchor_disp = np.concatenate([anc[:, :1], anc[:, 1:] - anc[:, :-1]], 1)
        self.q0 = self._mlp("anchor_enc", anc.reshape(self.N, -1) / F32(cfg["pos_scale"])) + self.p["query_emb.weight"]
        self.sq, self.fm = cfg["ssmq"], cfg["fmref"]
        self.n_ssm_layers = 0
        while f"ssmq.encoder.layers.{self.n_ssm_layers}.norm.weight" in self.p:
            self.n_ssm_layers += 1
        self._flow_cache: dict = {}

    # -- building blocks (names as in the state dict) --
    # A LayerNorm's scale and shift are folded into the Linear it feeds (W' = diag(g) W, b' = b_ln W + b): two
    # passes over the frame's point features fewer per norm; the same function to float32 rounding.
    def _w(self, lin: str) -> tuple:
        """(W^T (in, out), bias) of a Linear, or of a MultiheadAttention's input projection ('NAME#in')."""
        if lin.endswith("#in"):
            return self._wt_in(lin[:-3]), self.p[f"{lin[:-3]}.in_proj_bias"]
        return self.wt[lin], self.p.get(f"{lin}.bias")

    def _folded(self, ln: str, lin: str) -> tuple:
        key = (ln, lin)
        out = self._fold.get(key)
        if out is None:
            wt, b = self._w(lin)
            g, beta = self.p[f"{ln}.weight"], self.p[f"{ln}.bias"]
            wt, b = np.ascontiguousarray(g[:, None] * wt), beta @ wt + (0 if b is None else b)
            if lin.endswith("#in") and self._q_scale is not None:  # the queries' part, pre-scaled (_attend)
                wt[:, :self.d] *= self._q_scale
                b[:self.d] *= self._q_scale
            out = self._fold[key] = (wt, b)
        return out

    def _lin(self, name: str, x):
        wt, b = self._w(name)
        y = mm(x, wt)
        if b is not None:
            y += b
        return y

    def _ln_lin(self, ln: str, lin: str, x, eps: float = 1e-5):
        """Linear `lin` of LayerNorm `ln` of x."""
        wt, b = self._folded(ln, lin)
        y = mm(normalise(x, eps), wt)
        y += b
        return y

    def _ln(self, name: str, x, eps: float = 1e-5):
        return normalise(x, eps) * self.p[f"{name}.weight"] + self.p[f"{name}.bias"]

    def _mlp(self, name: str, x):  # planner.model.mlp: Linear, ReLU, LayerNorm, Linear
        h = self._lin(f"{name}.0", x)
        return self._ln_lin(f"{name}.2", f"{name}.3", relu(h))

    def _attend(self, name: str, qq, kk, vv):
        """Scaled dot-product attention over heads, then the output projection: (..., L, d) projected inputs (the
        queries from _folded: pre-scaled where the scale is a power of two)."""
        H = self.heads
        hd = self.d // H
        split = lambda x: np.swapaxes(x.reshape(*x.shape[:-1], H, hd), -2, -3)  # (..., H, L, hd)
        qq, kk, vv = split(qq), split(kk), split(vv)
        s = qq @ np.swapaxes(kk, -1, -2)
        if self._q_scale is None:
            s *= F32(1.0 / math.sqrt(hd))
        s -= s.max(-1, keepdims=True)
        np.exp(s, out=s)
        s /= s.sum(-1, keepdims=True)
        o = np.swapaxes(s @ vv, -2, -3)
        return self._lin(f"{name}.out_proj", o.reshape(*o.shape[:-2], self.d))

    def _self_attn(self, ln: str, name: str, x):
        """nn.MultiheadAttention (batch_first, no mask) on LayerNorm `ln` of x, as its own keys and values."""
        d = self.d
        qkv = self._ln_lin(ln, f"{name}#in", x)
        return self._attend(name, qkv[..., :d], qkv[..., d:2 * d], qkv[..., 2 * d:])

    def _wt_in(self, name: str):
        key = f"{name}#in"
        w = self.wt.get(key)
        if w is None:
            w = self.wt[key] = np.ascontiguousarray(self.p[f"{name}.in_proj_weight"].T)
        return w

    def _enc_layer(self, name: str, x):  # nn.TransformerEncoderLayer, norm_first, ReLU
        x = x + self._self_attn(f"{name}.norm1", f"{name}.self_attn", x)
        h = self._ln_lin(f"{name}.norm2", f"{name}.linear1", x)
        return x + self._lin(f"{name}.linear2", relu(h))

    # -- the network --
    def base(self, f: dict) -> tuple:
        """Q (N, d), cls (N,), Y (N, T, 2) displacements of a compacted frame (planner.agent.compact)."""
        p, cfg = self.p, self.cfg
        ps = F32(cfg["pos_scale"])
        a = np.asarray(f["agents"], F32)
        af = np.concatenate([a[:, :2] / ps, a[:, 2:4], a[:, 4:6] / F32(10.0), a[:, 6:7] / F32(5.0),
                             a[:, 7:8] / F32(2.0), a[:, 8:9] / F32(3.0)], -1)
        at = (self._mlp("agent_enc", af) + p["agent_kind.weight"][np.clip(a[:, 9].astype(np.int64), 0, 3)]
              + p["type_emb.weight"][1])
        pl = np.asarray(f["polys"], F32)  # (P, PTS, 2)
        ctr = pl.mean(1, keepdims=True)
        vec = np.concatenate([pl[:, 1:] - pl[:, :-1], pl[:, -1:] - pl[:, -2:-1]], 1)
        h = self._mlp("pt_enc1", np.concatenate([pl / ps, (pl - ctr) / F32(5.0), vec], -1))
        if len(h):  # pt_enc2 on [h, max h]: its first Linear as two (the max's part once per polyline)
            w0, b0 = self._w("pt_enc2.0")
            h2 = mm(h, w0[:self.d])
            h2 += mm(max_points(h, keepdims=True), w0[self.d:]) + b0
            h = max_points(self._ln_lin("pt_enc2.2", "pt_enc2.3", relu(h2)))
        else:
            h = np.zeros((0, self.d), F32)
        att = np.asarray(f["poly_attrs"], F32)
        head = np.arctan2(pl[:, -1, 1] - pl[:, 0, 1], pl[:, -1, 0] - pl[:, 0, 0])
        pos = np.concatenate([ctr[:, 0] / ps, np.cos(head)[:, None], np.sin(head)[:, None]], -1)
        pt = (h + p["poly_kind.weight"][np.clip(att[:, 0].astype(np.int64), 0, 3)]
              + p["poly_route.weight"][np.clip(att[:, 1].astype(np.int64), 0, 1)]
              + p["poly_tl.weight"][np.clip(att[:, 2].astype(np.int64), 0, 3)]
              + self._lin("poly_speed", att[:, 3:4] / F32(15.0)) + self._mlp("poly_pos", pos) + p["type_emb.weight"][2])
        ego = np.asarray(f["ego"], F32) / EGO_SCALE
        et = (self._mlp("ego_enc", np.concatenate([ego, np.ones_like(ego)])) + p["cmd_emb.weight"][int(f["command"])]
              + p["type_emb.weight"][0])
        x = np.concatenate([et[None], at, pt], 0)
        for i in range(cfg["enc_layers"]):
            x = self._enc_layer(f"encoder.layers.{i}", x)
        mem = self._ln("enc_norm", x)
        q = self.q0 + mem[:1]
        d = self.d
        for i in range(cfg["dec_layers"]):
            n = f"dec.{i}"
            q = q + self._self_attn(f"{n}.n1", f"{n}.sa", q)
            wt, b = self._folded(f"{n}.n2", f"{n}.ca#in")
            qq = normalise(q, 1e-5) @ wt[:, :d] + b[:d]
            kv = mem @ self._wt_in(f"{n}.ca")[:, d:] + self.p[f"{n}.ca.in_proj_bias"][d:]
            q = q + self._attend(f"{n}.ca", qq, kv[:, :d], kv[:, d:])
            h = self._ln_lin(f"{n}.n3", f"{n}.ff.0", q)
            q = q + self._lin(f"{n}.ff.2", relu(h))
        cls = self._mlp("heads.cls", q)[:, 0]
        Y = self.anchor_disp + self._mlp("heads.reg", q).reshape(self.N, self.T, 2)
        return q, cls, Y

    def cmd_index(self, cmd: int) -> np.ndarray:
        return cmd * self.M + np.arange(self.M)

    def stage2(self, Qc, Ybc, cmd: int, hist: dict | None, K: int) -> tuple:
        """SSM-Q (when hist is given) + f_ref: (Q~ (M, d), cls (M,), Y (M, T, 2) disp, n_valid)."""
        Qt, n_valid = Qc, 0.0
        if hist is not None and self.strategy != "none" and K > 0:
            Qt, n_valid = self._ssmq(Qc, np.cumsum(Ybc, -2), cmd, {k: v[0, :K] for k, v in hist.items()}, K)
        anc_disp = self.anchor_disp[self.cmd_index(cmd)]
        cls = self._mlp("ref_heads.cls", Qt)[:, 0]
        Y = anc_disp + self._mlp("ref_heads.reg", Qt).reshape(self.M, self.T, 2)
        return Qt, cls, Y + self._mlp("traj_res", Qt).reshape(self.M, self.T, 2), n_valid

    def _ssmq(self, Q, Y_cur, cmd: int, h: dict, K: int) -> tuple:
        """planner.ssmq.SSMQ.forward at batch 1: retrieval (eqs. 2-10), the temporal encoder, the gate, the clip."""
        c, st, M, T = self.sq, self.strategy, self.M, self.T
        k = np.arange(1, K + 1)
        m = h["hist_present"] & (np.abs(h["hist_Q"]).reshape(K, -1).sum(-1) > 0)
        if st in ("command", "continuity", "alignment", "full"):
            m = m & (h["hist_cmd"] == cmd)
        if st in ("continuity", "alignment", "full"):
            m = m & h["hist_chain"]
        g = self.cmd_index(cmd)
        hQ, hY, rel = h["hist_Q"][:, g], h["hist_Y"][:, g], h["rel"]
        # D_shift (eqs. 45-48): historical candidates in the current frame, shifted by the frames between
        cs, sn = np.cos(rel[:, 2])[:, None, None], np.sin(rel[:, 2])[:, None, None]
        x, y = hY[..., 0], hY[..., 1]
        yh = np.stack([cs * x - sn * y + rel[:, 0, None, None], sn * x + cs * y + rel[:, 1, None, None]], -1)
        shift = k.astype(F32) * F32(c["dt_frame"]) / F32(c["dt_traj"])
        D = np.full((K, M, M), np.inf, F32)
        for kk in range(K):
            s_k = int(np.round(shift[kk]))
            if s_k >= T:
                continue
            if abs(shift[kk] - np.floor(shift[kk])) < 1e-6:
                ali = yh[kk, :, s_k:]
            else:  # linear interpolation at the current waypoints' times
                yh0 = np.concatenate([np.broadcast_to(rel[kk, None, None, :2], (M, 1, 2)), yh[kk]], 1)
                tq = np.arange(1, T + 1, dtype=F32) + shift[kk]
                tq = tq[tq <= T]
                lo = np.floor(tq).astype(np.int64)
                hi = np.minimum(lo + 1, T)
                fr = (tq - lo.astype(F32))[None, :, None]
                ali = yh0[:, lo] * (1 - fr) + yh0[:, hi] * fr
            n = ali.shape[1]
            diff = Y_cur[:, None, :n] - ali[None]
            D[kk] = np.sqrt((diff * diff).sum(-1)).mean(-1)
        m = m & (np.round(shift).astype(np.int64) < T)
        if st in ("alignment", "full"):
            hstar = D.argmin(-1)  # (K, Mc)
            dmin = np.take_along_axis(D, hstar[..., None], -1)[..., 0]
        else:  # the same candidate index across time
            hstar = np.broadcast_to(np.arange(M), (K, M))
            dmin = D[:, np.arange(M), np.arange(M)]
        Qh = hQ[np.arange(K)[:, None], hstar]  # (K, Mc, d)
        mk = m[:, None].astype(F32)
        dsafe = np.where(np.isfinite(dmin), dmin, F32(1e4))
        decay = np.exp(-k.astype(F32) / F32(c["beta"]))[:, None]
        phi = mk * np.exp(-dsafe / F32(c["alpha"])) * decay if st == "full" else mk * decay
        w = phi / (phi.sum(0, keepdims=True) + F32(c["eps"]))
        n_valid = float(m.sum())
        r = min(n_valid / c["K0"], 1.0)
        if st == "full":
            dm = np.where(m[:, None], dsafe, F32(1e4)).min(0)
            r = F32(r) * sigmoid((F32(c["d0"]) - dm) / F32(c["gamma_d"]))
        else:
            r = np.full(M, r, F32)
        if n_valid == 0:  # eq. 15: exactly Q when no entry is valid
            return Q, n_valid
        hist_tok = ((w * F32(n_valid))[..., None] * Qh)[::-1]  # oldest first (eq. 11)
        Z = np.concatenate([hist_tok, Q[None]], 0).transpose(1, 0, 2)  # (M, K + 1, d)
        H = self._temporal(Z)
        dQ = np.tanh(H - Q)
        gate = (sigmoid(self.p["ssmq.g_global"]) * r[:, None]
                * sigmoid(self._lin("ssmq.cand_gate", np.concatenate([Q, H], -1))) * F32(c["res_scale"]))
        U = gate * dQ
        lim = F32(c["rho"]) * np.linalg.norm(Q, axis=-1, keepdims=True)
        U = U * np.minimum(lim / (np.linalg.norm(U, axis=-1, keepdims=True) + F32(1e-12)), F32(1.0))
        return Q + U, n_valid

    def _temporal(self, x):
        """SelectiveSSMEncoder (selective or vanilla) on (B, L, d) tokens: its last token (B, d)."""
        n = self.n_ssm_layers
        for i in range(n):
            x = self._ssm_block(f"ssmq.encoder.layers.{i}", x, last_only=i == n - 1)
        return self._ln("ssmq.encoder.norm", x[:, -1])

    def _ssm_block(self, name: str, x, last_only: bool):
        p = self.p
        L = x.shape[1]
        xz = self._ln_lin(f"{name}.norm", f"{name}.in_proj", x)
        d_in = xz.shape[-1] // 2
        u, z = xz[..., :d_in], xz[..., d_in:]
        w, kc = p[f"{name}.conv.weight"][:, 0, :], p[f"{name}.conv.weight"].shape[-1]  # causal depthwise conv
        up = np.concatenate([np.zeros((u.shape[0], kc - 1, d_in), F32), u], 1)
        out = p[f"{name}.conv.bias"] + up[:, 0:L] * w[:, 0]
        for j in range(1, kc):
            out = out + up[:, j:j + L] * w[:, j]
        u = silu(out)
        A = -np.exp(p[f"{name}.A_log"])  # (d_in, N)
        selective = f"{name}.x_proj.weight" in p
        if selective:
            dbc = self._lin(f"{name}.x_proj", u)
            ns = A.shape[1]
            r = dbc.shape[-1] - 2 * ns
            dt = softplus(self._lin(f"{name}.dt_proj", dbc[..., :r]))
            Bm, Cm = dbc[..., r:r + ns], dbc[..., r + ns:]
        else:
            dt = np.broadcast_to(np.exp(p[f"{name}.dt_log"]), u.shape)
        hs = np.zeros((u.shape[0], d_in, A.shape[1]), F32)
        ys = []
        for t in range(L):  # the selective scan, sequential (L = K + 1 tokens)
            dA = np.exp(dt[:, t, :, None] * A)
            if selective:
                hs = dA * hs + dt[:, t, :, None] * Bm[:, t, None, :] * u[:, t, :, None]
                if not last_only or t == L - 1:
                    ys.append((hs * Cm[:, t, None, :]).sum(-1))
            else:
                hs = dA * hs + dt[:, t, :, None] * p[f"{name}.B"] * u[:, t, :, None]
                if not last_only or t == L - 1:
                    ys.append((hs * p[f"{name}.C"]).sum(-1))
        if last_only:
            x, u, z = x[:, -1:], u[:, -1:], z[:, -1:]
        yy = (np.stack(ys, 1) + u * p[f"{name}.D"]) * silu(z)
        return x + self._lin(f"{name}.out_proj", yy)

    # -- FM-Ref --
    def refine(self, q, y_ref, S: int, solver: str):
        """planner.fmref.FMRef.refine: (M, T, 2) displacements -> refined cumulative modes (M, T, 2)."""
        s = F32(self.fm["scale"])
        x0 = np.cumsum(y_ref, -2) / s
        # the velocity MLP's first Linear on [phi_q(q), phi_x(x) + step_emb, phi_tau(tau)] is a sum of one Linear per
        # part: q's and the step embedding's are the same at every flow step (once a plan), tau's once per flow time,
        # and phi_x folds into x's (a (2, d) map), instead of a (M, T, 3d) concatenation a step (float32 rounding)
        const, x_map = self._fm_const()
        fixed = (self._lin("fmref.phi_q", q) @ self._w("fmref.mlp.0")[0][:self.d])[:, None] + const
        x = x0
        for tk in [(k + 0.5) / S for k in range(S)]:
            v = self._velocity(fixed, x_map, x, tk)
            if solver == "heun":  # trapezoidal predictor-corrector over the same step
                v2 = self._velocity(fixed, x_map, x + v / F32(S), min(tk + 1.0 / S, 1.0))
                x = x + F32(0.5) * (v + v2) / F32(S)
            else:
                x = x + v / F32(S)
        eta = F32(self.fm["eta_min"]) + F32(self.fm["eta_max"]) * sigmoid(self.p["fmref.g_flow"])
        return s * (x0 + eta * (x - x0))

    def _fm_const(self) -> tuple:
        """The velocity MLP's first Linear, its weight-only parts: (T, d) of phi_x's bias + the step embedding plus its
        own bias, and the (2, d) map of x through phi_x's weight."""
        out = self._flow_cache.get("const")
        if out is None:
            w0, b0 = self._w("fmref.mlp.0")
            wx = w0[self.d:2 * self.d]
            out = self._flow_cache["const"] = ((self.p["fmref.phi_x.bias"] + self.p["fmref.step_emb"][0]) @ wx + b0,
                                               self.wt["fmref.phi_x"] @ wx)
        return out

    def _velocity(self, fixed, x_map, x, tau: float):
        """The flow's velocity (M, T, 2) at x (M, T, 2) and flow time tau; fixed (M, T, d) and x_map (2, d): refine's."""
        zt = self._flow_cache.get(tau)
        if zt is None:  # phi_tau of the time embedding through the MLP's first Linear: a constant per flow time
            half, d = self.d // 2, self.d
            f = np.exp(F32(-math.log(1000.0)) * np.arange(half, dtype=F32) / F32(half))
            a = F32(tau) * F32(1000.0) * f
            e = np.concatenate([np.sin(a), np.cos(a)])
            zt = self._lin("fmref.phi_tau.2", silu(self._lin("fmref.phi_tau.0", e)))
            zt = self._flow_cache[tau] = zt @ self._w("fmref.mlp.0")[0][2 * d:]
        pre = mm(x, x_map)
        pre += fixed
        pre += zt
        h = self._lin("fmref.mlp.2", silu(pre))
        h = self._enc_layer("fmref.trans", self._ln("fmref.ln", h))
        return self._lin("fmref.vel.2", silu(self._lin("fmref.vel.0", h)))
