"""PDM-Closed's IDM proposals leave out agents that cannot reach any proposal's corridor — and only those:
an agent whose box just reaches the +1 m proposal's corridor is kept, and the proposals are the same with
and without the filter."""

import numpy as np

from cosim.map import load_map
from cosim.map.route import build_route
from cosim.planners import forecast, idm_policy
from cosim.planners.forecast import AgentColumns
from cosim.types import AgentStates, AgentType


def _may_reach(route, agents, window, horizon_s, reach_m):
    lo, hi = np.array([window[0]]), np.array([window[1]])
    return forecast.may_reach(route.centerline, *route.centerline.windows(lo, hi), AgentColumns.of([agents]), horizon_s,
                              reach_m)


def _agents(xy, yaw=0.0, speed=0.0):
    xy = np.asarray(xy, float).reshape(-1, 2)
    n = len(xy)
    return AgentStates(np.arange(n), xy, np.full(n, yaw), np.full(n, speed), np.zeros(n), np.full(n, 4.5),
                       np.full(n, 1.8), np.full(n, int(AgentType.CAR), np.int8))


def test_an_agent_just_inside_the_widest_corridor_is_kept(nets):
    m = load_map(nets["straight"])
    route = build_route(m, ["ab"])
    y_lane = float(route.centerline.points[0, 1])
    half_w = idm_policy.PACIFICA.width_m / 2
    # beside the lane: its box (half width 0.9 m) reaches 5 cm into the +1 m proposal's corridor
    edge = 1.0 + half_w + 0.9 - 0.05
    agents = _agents([[300.0, y_lane + edge], [300.0, y_lane + 40.0], [300.0, y_lane - 40.0]])
    keep = _may_reach(route, agents, (180.0, 400.0), 6.0, 1.0 + half_w)
    assert keep.tolist() == [True, False, False]
    # an agent driving towards the route from afar within the horizon is kept too
    towards = _agents([[300.0, y_lane + 60.0]], yaw=-np.pi / 2, speed=10.0)
    assert _may_reach(route, towards, (180.0, 400.0), 6.0, 1.0 + half_w).tolist() == [True]


def test_proposals_equal_with_and_without_the_filter(nets, monkeypatch):
    from cosim.types import MapPolylines, Observation

    m = load_map(nets["straight"])
    route = build_route(m, ["ab"])
    y = float(route.centerline.points[0, 1])
    rng = np.random.default_rng(0)
    xy = np.c_[rng.uniform(150, 450, 40), y + rng.uniform(-30, 30, 40)]
    agents = AgentStates(np.arange(40), xy, rng.uniform(-np.pi, np.pi, 40), rng.uniform(0, 12, 40), np.zeros(40),
                         np.full(40, 4.5), np.full(40, 1.8), np.full(40, int(AgentType.CAR), np.int8))
    ego = np.zeros(11)
    ego[0], ego[1], ego[3] = 200.0, y, 12.0
    empty = MapPolylines(np.zeros((0, 2, 2)), np.zeros(0, np.int8), np.zeros(0, int), np.zeros(0), np.zeros(0, bool),
                         np.zeros(0, np.int8), ())
    obs = Observation(0, -1, 0.0, ego, ego[None], agents, empty, ("ab",), 200.0, 0)
    offs, fr = np.array([-1.0, 0.0, 1.0]), np.array([0.2, 0.6, 1.0])
    kept = _may_reach(route, agents, (180.0, 400.0), 6.0, 2.1)
    assert 0 < kept.sum() < 40  # the filter really leaves some out here
    with_filter = idm_policy.idm_proposals(route, obs, 200.0, offs, fr, steps=60)
    monkeypatch.setattr(forecast, "may_reach", lambda line, i0, i1, agents, *a: np.ones(len(agents.frame), bool))
    np.testing.assert_array_equal(with_filter, idm_policy.idm_proposals(route, obs, 200.0, offs, fr, steps=60))
