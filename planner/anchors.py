"""Command-specific planning anchors: k-means on cumulative expert futures, per command (SparseDrive/MomAD)."""

from __future__ import annotations

import numpy as np

N_CMD = 3


def kmeans(x: np.ndarray, k: int, iters: int = 50, seed: int = 0) -> np.ndarray:
    """Plain k-means with k-means++ init. x (n, f) -> (k, f) centres."""
    rng = np.random.default_rng(seed)
    n = len(x)
    if n == 0:
        return np.zeros((k, x.shape[1]))
    c = [x[rng.integers(n)]]
    for _ in range(1, k):
        d = np.min(((x[:, None] - np.array(c)[None]) ** 2).sum(-1), 1)
        p = d / d.sum() if d.sum() > 0 else None
        c.append(x[rng.choice(n, p=p)])
    c = np.array(c, float)
    for _ in range(iters):
        lab = np.argmin(((x[:, None] - c[None]) ** 2).sum(-1), 1)
        for j in range(k):
            if (lab == j).any():
                c[j] = x[lab == j].mean(0)
    return c


def fit_anchors(futures: np.ndarray, commands: np.ndarray, m_c: int = 6, max_samples: int = 20000,
                seed: int = 0) -> np.ndarray:
    """futures (n, T, >=2) cumulative ego-frame positions, commands (n,) -> anchors (3, m_c, T, 2).

    Commands with too few samples borrow the straight command's clusters, bent by the command's sign
    (so every command has M_c distinct, plausible anchors).
    """
    rng = np.random.default_rng(seed)
    T = futures.shape[1]
    out = np.zeros((N_CMD, m_c, T, 2))
    for c in range(N_CMD):
        x = futures[commands == c, :, :2].reshape(-1, T * 2)
        if len(x) > max_samples:
            x = x[rng.choice(len(x), max_samples, replace=False)]
        if len(x) >= 4 * m_c:
            out[c] = kmeans(x, m_c, seed=seed + c).reshape(m_c, T, 2)
        else:
            out[c] = np.nan
    for c in range(N_CMD):
        if np.isnan(out[c]).any():
            base = out[1] if not np.isnan(out[1]).any() else np.cumsum(np.ones((m_c, T, 2)) * [5.0, 0.0], 1)
            sign = {0: 1.0, 1: 0.0, 2: -1.0}[c]
            bent = base.copy()
            bent[..., 1] += sign * np.linspace(0, 1, T) ** 2 * 20.0
            out[c] = bent
    return out.astype(np.float32)
