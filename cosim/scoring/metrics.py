"""One function per metric on (simulated states, scene) -> ``(B,)`` (convenience API).

Each call recomputes the shared ego footprint / map flags; :func:`cosim.scoring.score_proposals`
computes them once for all metrics and is what the evaluator uses. ``states`` is always the
``(B, 41, 11)`` simulated rear-axle states (StateIndex layout).
"""

from __future__ import annotations

import numpy as np

from cosim.scoring import collisions, comfort, compliance
from cosim.scoring.config import ScorerConfig
from cosim.scoring.ego_area import EgoArea, compute_ego_area, ego_geometry
from cosim.scoring.progress import raw_progress_m
from cosim.scoring.scene import SceneBatch, ScoringScene

__all__ = [
    "comfort_v1",
    "drivable_area_compliance",
    "driving_direction_compliance",
    "ego_area_flags",
    "ego_progress_raw_m",
    "extended_comfort",
    "history_comfort",
    "lane_keeping",
    "no_at_fault_collisions",
    "time_to_collision_within_bound",
    "traffic_light_compliance",
]

_CFG = ScorerConfig()


def _prep(states: np.ndarray, scene: ScoringScene, cfg: ScorerConfig):
    geo = ego_geometry(states, cfg)
    return geo, compute_ego_area(geo, scene.map)


def ego_area_flags(states: np.ndarray, scene: ScoringScene, cfg: ScorerConfig = _CFG) -> EgoArea:
    """§3 flags, each ``(B, 41)`` bool."""
    return _prep(states, scene, cfg)[1]


def no_at_fault_collisions(states: np.ndarray, scene: ScoringScene, cfg: ScorerConfig = _CFG) -> np.ndarray:
    """NC (§4.1) in {0, 0.5, 1}."""
    geo, area = _prep(states, scene, cfg)
    batch = SceneBatch.stack([scene])
    ev = collisions.collision_events(geo, batch, cfg)
    return collisions.no_at_fault_collision(ev, geo, area, batch, cfg)


def time_to_collision_within_bound(
    states: np.ndarray, scene: ScoringScene, cfg: ScorerConfig = _CFG, version: str = "v2"
) -> np.ndarray:
    """TTC (§4.4) in {0, 1}; ``version`` "v2" evaluates t = 0..31, "v1" t = 0..40."""
    if version not in ("v1", "v2"):
        raise ValueError(f"version must be 'v1' or 'v2', got {version!r}")
    geo, area = _prep(states, scene, cfg)
    batch = SceneBatch.stack([scene])
    ev = collisions.collision_events(geo, batch, cfg)
    last = cfg.ttc_v2_last_step if version == "v2" else cfg.horizon_steps
    return collisions.time_to_collision(ev, geo, area, batch, cfg, last)


def drivable_area_compliance(states: np.ndarray, scene: ScoringScene, cfg: ScorerConfig = _CFG) -> np.ndarray:
    """DAC (§4.2) in {0, 1}."""
    return compliance.drivable_area_compliance(_prep(states, scene, cfg)[1])


def driving_direction_compliance(
    states: np.ndarray, scene: ScoringScene, cfg: ScorerConfig = _CFG, exclude_intersections: bool = True
) -> np.ndarray:
    """DDC (§5.1; ``exclude_intersections=False``: v1 / v2.0, §4.6) in {0, 0.5, 1}."""
    geo, area = _prep(states, scene, cfg)
    return compliance.driving_direction_compliance(geo, area, cfg, exclude_intersections)


def traffic_light_compliance(states: np.ndarray, scene: ScoringScene, cfg: ScorerConfig = _CFG) -> np.ndarray:
    """TLC (§5.2) in {0, 1}."""
    geo, area = _prep(states, scene, cfg)
    return compliance.traffic_light_compliance(geo, area, SceneBatch.stack([scene]))


def lane_keeping(states: np.ndarray, scene: ScoringScene, cfg: ScorerConfig = _CFG) -> np.ndarray:
    """LK (§5.3) in {0, 1}."""
    geo, area = _prep(states, scene, cfg)
    _, dev = compliance.centerline_distance_m(geo.center, scene.map)
    return compliance.lane_keeping(geo, area, dev, cfg)


def ego_progress_raw_m(states: np.ndarray, scene: ScoringScene, cfg: ScorerConfig = _CFG) -> np.ndarray:
    """Raw progress (§4.3): max(0, s(4 s) - s(0)) of the box centre along the route centerline.
    Normalise with :func:`cosim.scoring.progress.ego_progress_v2` / ``ego_progress_v1``."""
    geo = ego_geometry(states, cfg)
    s, _ = compliance.centerline_distance_m(geo.center[:, [0, -1]], scene.map)
    return raw_progress_m(s)


def comfort_v1(states: np.ndarray, cfg: ScorerConfig = _CFG) -> np.ndarray:
    """C (v1.1, §4.5) in {0, 1}."""
    return comfort.comfort_v1(np.asarray(states, dtype=np.float64), cfg)


def history_comfort(states: np.ndarray, history: np.ndarray | None, cfg: ScorerConfig = _CFG) -> np.ndarray:
    """HC (v2, §5.4) in {0, 1}; ``history`` ``(H, 11)`` or None (HC = 1)."""
    return comfort.history_comfort(np.asarray(states, dtype=np.float64), history, cfg)


def extended_comfort(
    states_now: np.ndarray, states_prev: np.ndarray, offset_s: float = 0.5, cfg: ScorerConfig = _CFG
) -> np.ndarray:
    """EC (§5.5) in {0, 1} between this frame's and the previous frame's simulated states."""
    return comfort.extended_comfort(states_now, states_prev, int(round(offset_s / cfg.dt_s)), cfg)
