"""What a finished rollout produced, as plain data: the log the scorer, the recorder and replay read.

It imports nothing of the world, so that scoring, recording and re-scoring never load libsumo.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from cosim.map.route import Route


@dataclass(frozen=True)
class FrameRecord:
    """One planning frame: the observation's ids and command, and the plan (world frame)."""

    frame_id: int
    prev_frame_id: int
    step: int
    time_s: float
    command: int
    progress_m: float
    plan_poses: np.ndarray | None  # (N, 3), None for the expert
    plan_dt_s: float
    candidates: np.ndarray | None  # (M, N, 3)


@dataclass
class RolloutLog:
    """Everything a finished rollout produced. S+1 instants (index 0 = when the ego took over)."""

    planner: str
    seed: int
    network: str
    route_edges: tuple[str, ...]
    times_s: list = field(default_factory=list)
    ego: list = field(default_factory=list)  # (11,) rear-axle states
    agents: list = field(default_factory=list)  # AgentStates per instant
    tls: list = field(default_factory=list)  # per-TLS state strings per instant
    progress_m: list = field(default_factory=list)
    sumo_pose_error_m: list = field(default_factory=list)  # |SUMO ego - controller ego| per step
    frames: list = field(default_factory=list)
    teleports: int = 0
    sumo_collisions: int = 0
    end_reason: str = ""
    error: str | None = None  # set when bad planner output stopped the run (exit code 2)
    error_traceback: str | None = None  # the planner's own traceback when it raised (written as error.txt)
    nominal_s: float | None = None  # the duration the run was asked for; scoring judges every frame of it
    scenario: dict | None = None  # a scripted scenario's type, parameters, place and events (cosim/scenarios)
    route: Route | None = None  # the route as driven (its centre line starts in the ego's lane)
    wall_s: float = 0.0
    stage_s: dict = field(default_factory=dict)  # wall time per loop stage (observation, planner, ...)


def scatter_boxes(boxes: np.ndarray, rows: np.ndarray, frames: list) -> None:
    """Write the frames' agents, concatenated in order, as box rows (cx, cy, yaw, length, width) into the (..., 5) table
    boxes at its flat row indices rows (one per agent): 1-D scatters per column, a third of 2-index ones' time."""
    cat, flat = np.concatenate, boxes.reshape(-1)
    xy = cat([a.xy_m for a in frames])
    flat[5 * rows], flat[5 * rows + 1] = xy[:, 0], xy[:, 1]
    for c, name in ((2, "yaw_rad"), (3, "length_m"), (4, "width_m")):
        flat[5 * rows + c] = cat([getattr(a, name) for a in frames])


def agent_table(log: RolloutLog) -> tuple[np.ndarray, np.ndarray]:
    """Pad the per-instant agents to (S+1, N, 5) boxes with a (S+1, N) validity mask and (S+1, N) uids."""
    counts = np.array([len(a.uid) for a in log.agents], dtype=np.int64)  # len(a.uid): a third of AgentStates.__len__'s time
    n = int(counts.max()) if len(counts) else 0
    T = len(log.agents)
    boxes = np.zeros((T, max(n, 1), 5))
    uid = np.full((T, max(n, 1)), -1, int)
    if n:  # one scatter of every instant's rows: instant t's agents fill its first counts[t] slots
        rows = [a for a in log.agents if len(a.uid)]
        t = np.repeat(np.arange(T), counts)
        j = np.arange(len(t)) - np.repeat(np.cumsum(counts) - counts, counts)
        r = t * boxes.shape[1] + j  # flat (instant, slot) rows
        scatter_boxes(boxes, r, rows)
        uid.reshape(-1)[r] = np.concatenate([a.uid for a in rows])
    return boxes, uid
