"""EP: raw progress along the route centerline and its normalisation over proposals (§4.3).

The proposals scored together (in evaluation: index 0 = PDM-Closed-like reference, index 1 =
agent) share one normaliser: the largest multiplier-masked progress.
"""

from __future__ import annotations

import numpy as np

from cosim.scoring.config import ScorerConfig

__all__ = ["ego_progress_v1", "ego_progress_v2", "raw_progress_m"]


def raw_progress_m(s_m: np.ndarray) -> np.ndarray:
    """``(B, T)`` centerline arc length of the box centre -> ``(B,)`` max(0, s(T-1) - s(0))."""
    return np.maximum(s_m[:, -1] - s_m[:, 0], 0.0)


def ego_progress_v1(raw_m: np.ndarray, multiplier: np.ndarray, cfg: ScorerConfig) -> np.ndarray:
    """v1.1: masked = raw·M; EP = masked / max if max > 5 m, else 1 (0 where M = 0).

    ``multiplier`` ``(..., B)`` is NC·DAC (the v1.1 multiplicative metrics); the last axis is the set
    of proposals normalised together.
    """
    masked = np.asarray(raw_m, dtype=np.float64) * multiplier
    if not masked.shape[-1]:
        return masked
    norm = masked.max(axis=-1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(norm > cfg.ep_min_progress_m, masked / norm, np.where(multiplier == 0.0, 0.0, 1.0))


def ego_progress_v2(raw_m: np.ndarray, multiplier: np.ndarray, cfg: ScorerConfig) -> np.ndarray:
    """v2.1+: EP = clip(raw / max(raw·M), 0, 1) if that max > 5 m, else 1 (numerator unmasked).

    ``multiplier`` ``(..., B)`` is NC·DAC·DDC·TLC; the last axis is normalised together.
    """
    raw_m = np.asarray(raw_m, dtype=np.float64)
    if not raw_m.shape[-1]:
        return np.ones_like(raw_m)
    norm = (raw_m * multiplier).max(axis=-1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(norm > cfg.ep_min_progress_m, np.minimum(np.maximum(raw_m / norm, 0.0), 1.0), 1.0)
