"""score_proposal_batch: G frames' proposals in one call give exactly what G score_proposals calls give, and no
group sees another group's objects, red lights, history or progress normaliser."""

import numpy as np
import pytest
from scoring_helpers import T, build_agents, build_map, const_states, track

from cosim.scoring import ScoringScene
from cosim.scoring.config import ScorerConfig
from cosim.scoring.scene import SceneBatch
from cosim.scoring.scorer import score_proposal_batch, score_proposals

Y = -5.25
CFG = ScorerConfig()


def _proposals(x0: float) -> np.ndarray:
    """(3, 41, 11): on at 10 m/s, brake to a stop, drift left into E_1 at 8 m/s."""
    return np.stack([const_states(x0, Y, 10.0), const_states(x0, Y, 10.0, accel=-4.0),
                     const_states(x0, Y, 8.0, heading=0.08)])


def _scenes():
    smap = build_map()
    red = np.zeros((T, smap.n_polygons), bool)
    red[:, 2] = True  # lane E_1 red (a hand-made light: TLC counts any red polygon)
    return smap, [
        ScoringScene(smap, build_agents([track(22.0, Y, 0.0)], smap.n_polygons)),  # a standing car ahead
        ScoringScene(smap, build_agents([track(60.0 - 10.0 * np.arange(T) * 0.1, 1.75, 10.0, heading=np.pi),
                                         track(5.0, -1.75, 0.0, agent=False)], smap.n_polygons)),  # oncoming + cone
        ScoringScene(smap, build_agents([], smap.n_polygons, red)),  # only the light
        ScoringScene(smap, build_agents([], smap.n_polygons)),  # nothing
    ]


def _history(speed: float, n: int) -> np.ndarray:
    h = const_states(-speed * 0.1 * (n + 1), Y, speed)[:n]
    h[:, 9] = 0.0
    return h


def test_batch_equals_scene_by_scene():
    smap, scenes = _scenes()
    starts = [0.0, 3.0, -2.0, 10.0]
    states = np.stack([_proposals(x) for x in starts])
    hist = [None, _history(10.0, 14), _history(3.0, 14), _history(10.0, 9)]
    hist[2][5:, 6] = 6.0  # a harsh past: HC 0 in that group only
    out = score_proposal_batch(states, SceneBatch.stack(scenes), CFG, hist)
    one = [score_proposals(states[g], scenes[g], CFG, hist[g]) for g in range(4)]
    assert set(out) == set(one[0])
    for k in out:
        assert out[k].shape == (4, 3), k
        np.testing.assert_allclose(out[k], np.stack([o[k] for o in one]), rtol=0, atol=1e-9, err_msg=k)
    # the groups really differ: each scene's own object, light, history and normaliser
    assert out["nc"][0, 0] == 0.0 and (out["nc"][1:, 0] == 1.0).all()  # only scene 0 has the standing car
    assert out["tlc"][2, 2] == 0.0 and out["tlc"][[0, 1, 3], 2].tolist() == [1.0, 1.0, 1.0]
    assert out["hc"][2].tolist() == [0.0, 0.0, 0.0] and out["hc"][0].tolist() == [1.0, 1.0, 1.0]
    # braking's progress over the best clean proposal of its own group: the drift in 0 (the car blocks going on)
    assert out["ep"][0, 1] > out["ep"][3, 1] + 0.05


def test_a_batch_of_one_is_the_scene():
    smap, scenes = _scenes()
    states = _proposals(0.0)
    b = SceneBatch.stack(scenes[:1])
    assert b.agents is scenes[0].agents and b.n_groups == 1
    out = score_proposal_batch(states[None], b, CFG)
    ref = score_proposals(states, scenes[0], CFG)
    for k in ref:
        np.testing.assert_array_equal(out[k][0], ref[k], err_msg=k)


def test_batch_rejects_scenes_of_different_maps_and_mismatched_groups():
    smap, scenes = _scenes()
    other = ScoringScene(build_map(), build_agents([], smap.n_polygons))
    with pytest.raises(ValueError, match="share one ScoringMap"):
        SceneBatch.stack([scenes[0], other])
    with pytest.raises(ValueError, match="3 groups of states for 4 scenes"):
        score_proposal_batch(np.stack([_proposals(0.0)] * 3), SceneBatch.stack(scenes), CFG)


def test_centerline_distance_per_group_equals_each_group_alone():
    from cosim.scoring.compliance import centerline_distance_m
    from cosim.scoring.scene import ScoringMap

    x = np.linspace(-100.0, 300.0, 41)
    line = np.stack([x, -5.25 + 2.0 * np.sin(x / 30.0)], 1)  # a winding route of 40 segments
    polys = [np.array([[-100.0, -9.0], [300.0, -9.0], [300.0, 0.0], [-100.0, 0.0]])]
    smap = ScoringMap.build(polys, ["ROADBLOCK"], ["E"], [], line)
    rng = np.random.default_rng(3)
    pts = np.stack([np.stack([rng.uniform(x0, x0 + 30.0, (2, 41)), rng.uniform(-8.0, -2.0, (2, 41))], -1)
                    for x0 in (-90.0, 40.0, 230.0)])  # (3 groups, 2 proposals, 41, 2), far apart on the route
    s, d = centerline_distance_m(pts.reshape(6, 41, 2), smap, 3)
    for g in range(3):
        sg, dg = centerline_distance_m(pts[g], smap)
        np.testing.assert_array_equal(s.reshape(3, 2, 41)[g], sg)
        np.testing.assert_array_equal(d.reshape(3, 2, 41)[g], dg)
    proj = [smap.centerline.project(p) for p in pts.reshape(-1, 2)]
    np.testing.assert_allclose(s.ravel(), [p[0] for p in proj], rtol=0, atol=1e-9)


def test_ego_area_in_chunks_equals_one_query():
    from cosim.scoring.ego_area import compute_ego_area, ego_geometry

    smap, _ = _scenes()
    states = np.concatenate([_proposals(x) for x in (0.0, 3.0, -2.0, 10.0, 40.0)])  # 15 proposals
    states[4:7, :, 1] += np.linspace(0.0, 6.0, 41)  # some drift across the lanes and off the road
    geo = ego_geometry(states, CFG)
    one = compute_ego_area(geo, smap)
    assert one.non_drivable.any() and one.multiple_lanes.any() and not one.non_drivable.all()
    for chunk in (41, 100, 4 * 41, 10_000):
        part = compute_ego_area(geo, smap, chunk)
        for f in ("non_drivable", "multiple_lanes", "oncoming", "center_in_intersection", "corner_state", "corner_poly"):
            np.testing.assert_array_equal(getattr(part, f), getattr(one, f), err_msg=f"{f} chunk {chunk}")


def _tracks_of(tracks, n_polygons, red=None, ids=None):
    from cosim.scoring.scene import AgentTracks

    a = build_agents(tracks, n_polygons, red)  # its inputs, taken back out of the built scene
    return AgentTracks(a.boxes.copy(), a.valid.copy(), a.speed_mps.copy(), a.is_agent.copy(), a.red_light.copy(), ids)


def test_scenes_built_in_one_batch_are_the_stack_of_the_scenes_built_alone():
    """SceneBatch.from_tracks (the rollout's frames, PDM-Closed's and the rules' planning views) builds every
    scene's objects in one ScoringAgents.build: every array of the batch, to the byte, and the ids and largest
    radius are those of stacking the scenes built one by one, whether a scene has every object at every instant
    (the plain reductions) or not (objects appearing late, leaving early, a NaN box), or none at all."""
    smap = build_map()
    P = smap.n_polygons
    late = np.arange(T) >= 12
    gone = np.arange(T) < 30
    red = np.zeros((T, P), bool)
    red[:, 2] = True
    nan_box = track(30.0, Y, 5.0, valid=np.arange(T) != 7)
    tracks = [
        _tracks_of([track(22.0, Y, 0.0), track(40.0, 1.75, 8.0, heading=np.pi, length=12.0)], P, ids=["7", "9"]),
        _tracks_of([track(5.0, -1.75, 0.0, agent=False, valid=late), track(60.0, Y, 9.0, valid=gone)], P, red),
        _tracks_of([], P),
        _tracks_of([nan_box, track(-20.0, Y, 12.0, width=2.5)], P),
    ]
    tracks[3].boxes[7, 0, 0] = np.nan  # an invalid instant's box need not be finite
    for sel in ([0, 1, 2, 3], [0, 3], [2, 2], [1], [3, 0, 1]):
        got = SceneBatch.from_tracks(smap, [tracks[i] for i in sel])
        want = SceneBatch.stack([ScoringScene(smap, tracks[i].build()) for i in sel])
        for f in ("red_light", "obj_start", "obj_group"):
            assert getattr(got, f).tobytes() == getattr(want, f).tobytes(), (sel, f)
        for f in ("boxes", "valid", "speed_mps", "is_agent", "first_speed_mps", "radius_m", "track_bbox", "red_light"):
            g, w = getattr(got.agents, f), getattr(want.agents, f)
            assert g.shape == w.shape and g.dtype == w.dtype and g.tobytes() == w.tobytes(), (sel, f)
        assert got.agents.ids == want.agents.ids and got.agents.max_radius_m == want.agents.max_radius_m, sel
    assert SceneBatch.from_tracks(smap, tracks).agents.ids[:2] == ("7", "9")
    with pytest.raises(ValueError, match="same frames"):
        SceneBatch.from_tracks(smap, [tracks[0], _tracks_of([], P, np.zeros((T + 8, P), bool))])
