"""Tiny hand-made scoring scenes shared by the scoring tests.

Road (world frame, x east): an eastbound roadblock ``E`` (y in [-7, 0]) with on-route lanes
``E_0`` (y in [-7, -3.5]) and ``E_1`` (y in [-3.5, 0]), and a westbound roadblock ``W``
(y in [0, 3.5]) with the off-route lane ``W_0``. Route centerline: y = -5.25 (centre of E_0).

Ego footprint (Pacifica): box centre 1.461 m ahead of the rear axle, half length 2.588 m, half
width 1.1485 m, so the front bumper is 4.049 m and the rear bumper 1.127 m from the rear axle.
"""

from __future__ import annotations

import numpy as np

from cosim.control.state import StateIndex as S
from cosim.scoring import ScoringAgents, ScoringMap, ScoringScene

T = 41
DT = 0.1
TIME = DT * np.arange(T)
X0, X1 = -100.0, 300.0
LANE_Y = {"E_0": -5.25, "E_1": -1.75, "W_0": 1.75}
FRONT_M = 4.049  # rear axle -> front bumper
REAR_M = 1.127  # rear axle -> rear bumper
HALF_W = 1.1485


def rect(x0: float, y0: float, x1: float, y1: float) -> np.ndarray:
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=float)


def road_polygons() -> list[tuple[np.ndarray, str, str]]:
    return [
        (rect(X0, -7.0, X1, 0.0), "ROADBLOCK", "E"),
        (rect(X0, -7.0, X1, -3.5), "LANE", "E_0"),
        (rect(X0, -3.5, X1, 0.0), "LANE", "E_1"),
        (rect(X0, 0.0, X1, 3.5), "ROADBLOCK", "W"),
        (rect(X0, 0.0, X1, 3.5), "LANE", "W_0"),
    ]


def build_map(polys=None, route=("E_0", "E_1"), centerline_y: float = -5.25) -> ScoringMap:
    polys = road_polygons() if polys is None else polys
    return ScoringMap.build(
        [p for p, _, _ in polys],
        [t for _, t, _ in polys],
        [i for _, _, i in polys],
        list(route),
        np.array([[X0, centerline_y], [X1, centerline_y]]),
    )


def const_states(x0: float, y0: float, speed: float, accel: float = 0.0, heading: float = 0.0) -> np.ndarray:
    """``(41, 11)`` straight motion from rear axle (x0, y0) with constant acceleration, stopping at 0."""
    v = speed + accel * TIME
    if accel < 0:
        t_stop = speed / -accel
        tt = np.minimum(TIME, t_stop)
        s = speed * tt + 0.5 * accel * tt**2
        a = np.where(TIME < t_stop, accel, 0.0)
        v = np.maximum(v, 0.0)
    else:
        s = speed * TIME + 0.5 * accel * TIME**2
        a = np.full(T, accel)
    out = np.zeros((T, 11))
    out[:, S.X] = x0 + s * np.cos(heading)
    out[:, S.Y] = y0 + s * np.sin(heading)
    out[:, S.HEADING] = heading
    out[:, S.VELOCITY_X] = v
    out[:, S.ACCELERATION_X] = a
    return out


def track(x, y, speed, heading=0.0, length=4.5, width=1.8, agent=True, valid=None) -> dict:
    """One object over 41 frames; scalars broadcast."""
    return dict(x=x, y=y, speed=speed, heading=heading, length=length, width=width, agent=agent, valid=valid)


def build_agents(tracks: list[dict], n_polygons: int, red=None, n_frames: int = T) -> ScoringAgents:
    n = len(tracks)
    boxes = np.zeros((n_frames, n, 5))
    valid = np.ones((n_frames, n), bool)
    speed = np.zeros((n_frames, n))
    for i, tr in enumerate(tracks):
        boxes[:, i, 0] = np.broadcast_to(tr["x"], n_frames)
        boxes[:, i, 1] = np.broadcast_to(tr["y"], n_frames)
        boxes[:, i, 2] = np.broadcast_to(tr["heading"], n_frames)
        boxes[:, i, 3] = tr["length"]
        boxes[:, i, 4] = tr["width"]
        speed[:, i] = np.broadcast_to(tr["speed"], n_frames)
        if tr["valid"] is not None:
            valid[:, i] = tr["valid"]
    red = np.zeros((n_frames, n_polygons), bool) if red is None else red
    return ScoringAgents.build(boxes, valid, speed, np.array([tr["agent"] for tr in tracks], bool), red)


def scene(tracks=(), polys=None, red=None, route=("E_0", "E_1"), n_frames: int = T) -> ScoringScene:
    smap = build_map(polys, route)
    return ScoringScene(smap, build_agents(list(tracks), smap.n_polygons, red, n_frames))
