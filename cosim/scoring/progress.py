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

    ``multiplier`` ``(B,)`` is NC·DAC (the v1.1 multiplicative metrics).
    """
    masked = raw_m * multiplier
    norm = masked.max() if masked.size else 0.0
    if norm > cfg.ep_min_progress_m:
        return masked / norm
    return np.where(multiplier == 0.0, 0.0, 1.0)


def ego_progress_v2(raw_m: np.ndarray, multiplier: np.ndarray, cfg: ScorerConfig) -> np.ndarray:
    """v2.1+: EP = clip(raw / max(raw·M), 0, 1) if that max > 5 m, else 1 (numerator unmasked).

    ``multiplier`` ``(B,)`` is NC·DAC·DDC·TLC.
    """
    norm = (raw_m * multiplier).max() if raw_m.size else 0.0
    if norm > cfg.ep_min_progress_m:
        return np.minimum(np.maximum(raw_m / norm, 0.0), 1.0)
    return np.ones_like(raw_m)
