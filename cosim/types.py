"""Plain immutable data exchanged between the world, planners, controller, recorder and scorer."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import IntEnum

import numpy as np


class AgentType(IntEnum):
    CAR = 0
    TRUCK = 1
    BICYCLE = 2
    PEDESTRIAN = 3
    STATIC = 4  # a traffic cone or barrier: NAVSIM's static object (an at-fault NC of 0.5, never "moving")


_VCLASS_TO_TYPE = {
    "truck": AgentType.TRUCK, "trailer": AgentType.TRUCK, "bus": AgentType.TRUCK, "coach": AgentType.TRUCK,
    "delivery": AgentType.TRUCK, "tram": AgentType.TRUCK, "rail_urban": AgentType.TRUCK,
    "bicycle": AgentType.BICYCLE, "pedestrian": AgentType.PEDESTRIAN,
}


def agent_type_of_vclass(vclass: str) -> AgentType:
    return _VCLASS_TO_TYPE.get(vclass, AgentType.CAR)


@dataclass(frozen=True)
class AgentStates:
    """N surrounding agents at one instant. Positions are box centres in world coordinates.

    uid: (N,) int stable per-rollout agent ids; xy_m: (N, 2); yaw_rad, speed_mps, accel_mps2,
    length_m, width_m: (N,); kind: (N,) AgentType values.
    """

    uid: np.ndarray
    xy_m: np.ndarray
    yaw_rad: np.ndarray
    speed_mps: np.ndarray
    accel_mps2: np.ndarray
    length_m: np.ndarray
    width_m: np.ndarray
    kind: np.ndarray

    def __len__(self) -> int:
        return len(self.uid)

    def select(self, mask_or_idx: np.ndarray) -> "AgentStates":
        return AgentStates(*(getattr(self, f)[mask_or_idx] for f in _AGENT_FIELDS))

    def boxes(self) -> np.ndarray:
        """(N, 5) rows (cx, cy, yaw, length, width), the scorer's box layout."""
        return np.column_stack([self.xy_m, self.yaw_rad, self.length_m, self.width_m])

    @staticmethod
    def concat(a: "AgentStates", b: "AgentStates") -> "AgentStates":
        return AgentStates(*(np.concatenate([getattr(a, f), getattr(b, f)]) for f in _AGENT_FIELDS))

    @staticmethod
    def empty() -> "AgentStates":
        z = np.zeros(0)
        return AgentStates(np.zeros(0, int), np.zeros((0, 2)), z, z, z, z, z, np.zeros(0, np.int8))


_AGENT_FIELDS = ("uid", "xy_m", "yaw_rad", "speed_mps", "accel_mps2", "length_m", "width_m", "kind")


@dataclass(frozen=True)
class MapPolylines:
    """P map polylines near the ego (world frame), each resampled to K points.

    points_m: (P, K, 2); kind: (P,) PolylineKind; lane: (P,) lane index in MapData; speed_limit_mps,
    on_route, tl_state: (P,) (TLState values; only connectors carry a light).
    junction_polygons: tuple of (Mi, 2) junction shapes near the ego.
    """

    points_m: np.ndarray
    kind: np.ndarray
    lane: np.ndarray
    speed_limit_mps: np.ndarray
    on_route: np.ndarray
    tl_state: np.ndarray
    junction_polygons: tuple = ()


class PolylineKind(IntEnum):
    LANE_CENTER = 0
    LANE_LEFT_BORDER = 1
    LANE_RIGHT_BORDER = 2
    CONNECTOR_CENTER = 3


class TLState(IntEnum):
    NONE = 0
    GREEN = 1
    YELLOW = 2
    RED = 3


@dataclass(frozen=True)
class Observation:
    """What a planner sees at one planning frame.

    ego_state: (11,) rear-axle state in cosim.control.StateIndex layout (world frame);
    ego_history: (H, 11) the last states, oldest first, including the current one.
    """

    frame_id: int
    prev_frame_id: int  # -1 at the first frame (and after a reset)
    time_s: float
    ego_state: np.ndarray
    ego_history: np.ndarray
    agents: AgentStates
    map: MapPolylines
    route_edge_ids: tuple[str, ...]
    route_progress_m: float
    command: int  # cosim.map.route.Command

    def to_local(self, xy: np.ndarray) -> np.ndarray:
        """(..., 2) world points -> ego rear-axle frame."""
        x, y, h = self.ego_state[0], self.ego_state[1], self.ego_state[2]
        c, s = np.cos(h), np.sin(h)
        d = np.asarray(xy) - [x, y]
        return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], axis=-1)

    def to_world(self, poses_local: np.ndarray) -> np.ndarray:
        """(..., 3) poses in the ego frame -> world frame."""
        x, y, h = self.ego_state[0], self.ego_state[1], self.ego_state[2]
        c, s = np.cos(h), np.sin(h)
        p = np.asarray(poses_local, float)
        wx = x + c * p[..., 0] - s * p[..., 1]
        wy = y + s * p[..., 0] + c * p[..., 1]
        return np.stack([wx, wy, p[..., 2] + h], axis=-1)


@dataclass(frozen=True)
class Plan:
    """A planner's output: world-frame poses (N, 3) (x, y, yaw) at dt_s, 2 dt_s, ..., N dt_s ahead.

    candidates: optional (M, N, 3) alternatives it considered (for recording/diversity metrics).
    """

    poses: np.ndarray
    dt_s: float = 0.5
    candidates: np.ndarray | None = None
    info: dict = field(default_factory=dict)

    @property
    def horizon_s(self) -> float:
        return self.dt_s * len(self.poses)
