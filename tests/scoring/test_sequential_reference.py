"""The vectorised NC / TTC event logic equals NAVSIM's sequential loops (time, then offset, with a
sticky per-proposal ignore list), on random crowded scenes."""

import numpy as np
import pytest
from scoring_helpers import TIME, build_agents, build_map

from cosim.control.state import StateIndex as S
from cosim.geometry.collision import pairwise_overlap
from cosim.scoring import ScorerConfig, ScoringScene, score_proposals
from cosim.scoring.ego_area import compute_ego_area, ego_geometry
from cosim.scoring.shapes import segment_hits_box

CFG = ScorerConfig()


def _angle(ego_xy, yaw, obj_xy):
    v = obj_xy - ego_xy
    nrm = np.hypot(*v)
    if nrm == 0:
        return np.nan
    return np.arccos(np.clip((np.cos(yaw) * v[0] + np.sin(yaw) * v[1]) / nrm, -1, 1))


def _sequential(states, sc, last_step):
    geo = ego_geometry(states, CFG)
    area = compute_ego_area(geo, sc.map)
    ag = sc.agents
    n_b = states.shape[0]
    nc, ttc = np.ones(n_b), np.ones(n_b)
    for b in range(n_b):
        ignored = set()
        for t in range(41):
            for n in range(ag.n_objects):
                if n in ignored or not ag.valid[t, n]:
                    continue
                if not pairwise_overlap(geo.boxes[b, t], ag.boxes[t, n], "sat"):
                    continue
                speed = geo.speed_mps[b, t]
                if speed <= 0.05:
                    fault = False
                elif not ag.is_agent[n] or ag.first_speed_mps[n] <= 0.05:
                    fault = True
                elif _angle(geo.rear_axle[b, t], geo.boxes[b, t, 2], ag.boxes[t, n, :2]) > np.deg2rad(150):
                    fault = False
                elif segment_hits_box(geo.corners[b, t, 0:1], geo.corners[b, t, 3:4], ag.boxes[t, n][None])[0]:
                    fault = True
                else:
                    fault = bool(area.multiple_lanes[b, t] or area.non_drivable[b, t])
                if fault:
                    nc[b] = min(nc[b], 0.0 if ag.is_agent[n] else 0.5)
                else:
                    ignored.add(n)
        ignored = set()
        for t in range(last_step + 1):
            for d in (0, 3, 6, 9):
                if t + d >= ag.n_frames:
                    continue
                box = geo.boxes[b, t].copy()
                box[:2] += geo.speed_mps[b, t] * d * 0.1 * np.array([np.cos(box[2]), np.sin(box[2])])
                for n in range(ag.n_objects):
                    if n in ignored or not ag.valid[t + d, n] or geo.speed_mps[b, t] < 0.005:
                        continue
                    if not pairwise_overlap(box, ag.boxes[t + d, n], "sat"):
                        continue
                    a = _angle(geo.rear_axle[b, t], geo.boxes[b, t, 2], ag.boxes[t + d, n, :2])
                    inter = sc.map.index.contains_any(geo.rear_axle[b, t][None], sc.map.intersection_mask)[0]
                    risky = area.multiple_lanes[b, t] or area.non_drivable[b, t] or inter
                    if a < np.deg2rad(30) or (risky and not a > np.deg2rad(150)):
                        ttc[b] = 0.0
                    else:
                        ignored.add(n)
    return nc, ttc


@pytest.mark.parametrize("seed", range(24))
def test_vectorised_matches_sequential(seed):
    rng = np.random.default_rng(seed)
    polys = [
        (np.array([[-100, -7], [300, -7], [300, 3.5], [-100, 3.5]], float), "ROADBLOCK", "R"),
        (np.array([[-100, -7], [300, -7], [300, -3.5], [-100, -3.5]], float), "LANE", "E_0"),
        (np.array([[-100, -3.5], [300, -3.5], [300, 0], [-100, 0]], float), "LANE", "E_1"),
        (np.array([[-100, 0], [300, 0], [300, 3.5], [-100, 3.5]], float), "LANE", "W_0"),
        (np.array([[20, -7], [30, -7], [30, 3.5], [20, 3.5]], float), "INTERSECTION", "J"),
    ]
    smap = build_map(polys)
    n_b, n_obj = 3, 4
    states = np.zeros((n_b, 41, 11))
    for b in range(n_b):
        v = rng.uniform(0, 12) + rng.uniform(-2, 2) * TIME
        v[rng.uniform() < 0.3] = 0.0
        v = np.maximum(v, 0.0)
        states[b, :, S.X] = np.concatenate([[0], np.cumsum(v[:-1] * 0.1)])
        states[b, :, S.Y] = -4.0 + rng.uniform(-1.5, 1.5) * np.sin(TIME * rng.uniform(0.5, 2))
        states[b, :, S.HEADING] = rng.uniform(-0.2, 0.2)
        states[b, :, S.VELOCITY_X] = v
    tracks = []
    for _ in range(n_obj):
        x0, y0 = rng.uniform(-10, 40), rng.uniform(-7, 2)
        vx, vy = rng.uniform(-8, 12), rng.uniform(-1, 1)
        speed = np.full(41, np.hypot(vx, vy))
        if rng.uniform() < 0.3:
            speed[0] = 0.0
        valid = rng.uniform(size=41) > 0.15
        tracks.append(dict(x=x0 + vx * TIME, y=y0 + vy * TIME, speed=speed, heading=rng.uniform(-np.pi, np.pi),
                           length=rng.uniform(0.5, 5), width=rng.uniform(0.5, 2.2), agent=rng.uniform() < 0.8,
                           valid=valid))
    sc = ScoringScene(smap, build_agents(tracks, smap.n_polygons))
    out = score_proposals(states, sc, CFG)
    nc, ttc = _sequential(states, sc, CFG.ttc_v2_last_step)
    np.testing.assert_array_equal(out["nc"], nc)
    np.testing.assert_array_equal(out["ttc"], ttc)
    _, ttc1 = _sequential(states, sc, 40)
    np.testing.assert_array_equal(out["ttc_v1"], ttc1)
