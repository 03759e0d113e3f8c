"""Observation -> fixed-size ego-centric arrays (numpy), and their batched SE(2) re-framing (torch).

Frame: the ego rear axle at the current instant, x forward, y left (PlanTF/NAVSIM convention).

Per frame:
  ego    (EGO_DIM,)              [v_lon, v_lat (0), a_lon, steer (0), yaw_rate]
  agents (A, AGENT_DIM), mask (A,) [x, y, cos, sin, vx, vy, length, width, accel, kind]   (A = 32 nearest)
  polys  (P, PTS, 2) local points, attrs (P, 4) [kind, on_route, tl_state, speed_limit], mask (P,)  (P = 64)
  command int in {0 left, 1 straight, 2 right}
"""

from __future__ import annotations

import numpy as np

from cosim.types import Observation

N_AGENTS = 32
N_POLYS = 64
N_PTS = 20
EGO_DIM = 5
AGENT_DIM = 10
POLY_ATTR = 4
T_FUT = 12  # 6 s at 2 Hz
EGO_SCALE = np.array([10.0, 1.0, 2.0, 0.3, 0.3], np.float32)  # ego feature / status normalisation
DT = 0.5


def se2_inv_apply(xy: np.ndarray, x: float, y: float, h: float) -> np.ndarray:
    c, s = np.cos(h), np.sin(h)
    d = np.asarray(xy, float) - [x, y]
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], axis=-1)


def build_features(obs: Observation) -> dict:
    st = obs.ego_state
    x0, y0, h0 = float(st[0]), float(st[1]), float(st[2])
    # v_lat and steer are always 0 in SUMO expert states: zeroed so closed-loop values stay in distribution
    ego = np.array([st[3], 0.0, st[5], 0.0, st[9]], np.float32)

    # agents: nearest N_AGENTS
    ag = obs.agents
    agents = np.zeros((N_AGENTS, AGENT_DIM), np.float32)
    amask = np.zeros(N_AGENTS, bool)
    if len(ag):
        loc = se2_inv_apply(ag.xy_m, x0, y0, h0)
        d = np.hypot(loc[:, 0], loc[:, 1])
        idx = np.argsort(d)[:N_AGENTS]
        n = len(idx)
        yaw = ag.yaw_rad[idx] - h0
        c, s = np.cos(yaw), np.sin(yaw)
        v = ag.speed_mps[idx]
        agents[:n] = np.column_stack([loc[idx, 0], loc[idx, 1], c, s, v * c, v * s, ag.length_m[idx],
                                      ag.width_m[idx], ag.accel_mps2[idx], ag.kind[idx]])
        amask[:n] = True

    mp = obs.map
    polys = np.zeros((N_POLYS, N_PTS, 2), np.float32)
    attrs = np.zeros((N_POLYS, POLY_ATTR), np.float32)
    pmask = np.zeros(N_POLYS, bool)
    P = len(mp.kind)
    if P:
        pts = mp.points_m
        if pts.shape[1] != N_PTS:  # resample by index interpolation
            t = np.linspace(0, pts.shape[1] - 1, N_PTS)
            i0 = np.floor(t).astype(int)
            i1 = np.minimum(i0 + 1, pts.shape[1] - 1)
            f = (t - i0)[None, :, None]
            pts = pts[:, i0] * (1 - f) + pts[:, i1] * f
        loc = se2_inv_apply(pts, x0, y0, h0)
        dmin = np.hypot(loc[..., 0], loc[..., 1]).min(1)
        score = dmin - 15.0 * mp.on_route.astype(float)  # keep the route ahead in view
        idx = np.argsort(score)[:N_POLYS]
        n = len(idx)
        polys[:n] = loc[idx]
        attrs[:n] = np.column_stack([mp.kind[idx], mp.on_route[idx], mp.tl_state[idx], mp.speed_limit_mps[idx]])
        pmask[:n] = True
    return dict(ego=ego, agents=agents, agent_mask=amask, polys=polys, poly_attrs=attrs, poly_mask=pmask,
                command=np.int64(obs.command), pose=np.array([x0, y0, h0], np.float64))


def collate(feats: list[dict]) -> dict:
    import torch

    out = {}
    for k in ("ego", "agents", "agent_mask", "polys", "poly_attrs", "poly_mask", "command"):
        out[k] = torch.from_numpy(np.stack([f[k] for f in feats]))
    return out


def reframe(batch: dict, dx, dy, dyaw) -> dict:
    """Re-express a batch's local features in a frame displaced by (dx, dy, dyaw) (torch, (B,) each).

    Used by the ego-state perturbation augmentation: the new ego sits at (dx, dy, dyaw) in the old frame.
    """
    import torch

    c, s = torch.cos(dyaw), torch.sin(dyaw)

    def tf(p):  # (B, ..., 2)
        shp = [-1] + [1] * (p.dim() - 2)
        px = p[..., 0] - dx.view(shp)
        py = p[..., 1] - dy.view(shp)
        cc, ss = c.view(shp), s.view(shp)
        return torch.stack([cc * px + ss * py, -ss * px + cc * py], -1)

    def rot(v):
        shp = [-1] + [1] * (v.dim() - 2)
        cc, ss = c.view(shp), s.view(shp)
        return torch.stack([cc * v[..., 0] + ss * v[..., 1], -ss * v[..., 0] + cc * v[..., 1]], -1)

    b = dict(batch)
    a = batch["agents"].clone()
    a[..., 0:2] = tf(a[..., 0:2])
    a[..., 2:4] = rot(a[..., 2:4])
    a[..., 4:6] = rot(a[..., 4:6])
    b["agents"] = a * batch["agent_mask"][..., None]
    b["polys"] = tf(batch["polys"]) * batch["poly_mask"][..., None, None]
    return b


def reframe_poses(poses, dx, dy, dyaw):
    """(B, T, 3) local poses -> the displaced frame."""
    import torch

    c, s = torch.cos(dyaw)[:, None], torch.sin(dyaw)[:, None]
    px = poses[..., 0] - dx[:, None]
    py = poses[..., 1] - dy[:, None]
    return torch.stack([c * px + s * py, -s * px + c * py, poses[..., 2] - dyaw[:, None]], -1)
