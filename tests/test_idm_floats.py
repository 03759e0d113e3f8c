"""The IDM proposal's time loop on floats (one proposal: the IDM planner's) gives the numpy loop's bits: random
traffic around a straight road (leaders, agents overlapping the ego, beside the corridor, none at all) and the
frames of a real rollout through a junction with traffic lights."""

import numpy as np
import pytest

from cosim.map import load_map
from cosim.map.route import build_route
from cosim.planners import idm_policy
from cosim.types import AgentStates, AgentType, MapPolylines, Observation


def _both(monkeypatch, *args, **kw):
    monkeypatch.setattr(idm_policy, "FLOAT_LOOP_MAX_PROPOSALS", 1)
    floats = idm_policy.idm_proposals(*args, **kw)
    monkeypatch.setattr(idm_policy, "FLOAT_LOOP_MAX_PROPOSALS", 0)
    return floats, idm_policy.idm_proposals(*args, **kw)


@pytest.mark.parametrize("n_agents, v_ego, off, frac", [(0, 12.0, 0.0, 1.0), (40, 12.0, 0.0, 1.0), (40, 0.0, 1.0, 0.6),
                                                          (15, 4.0, -1.0, 0.2), (60, 14.0, 0.0, 1.0)])
def test_floats_equal_numpy_on_random_traffic(nets, monkeypatch, n_agents, v_ego, off, frac):
    m = load_map(nets["straight"])
    route = build_route(m, ["ab"])
    y = float(route.centerline.points[0, 1])
    rng = np.random.default_rng(n_agents + int(v_ego))
    xy = np.c_[rng.uniform(195, 320, n_agents), y + rng.uniform(-4, 4, n_agents)]
    xy[:2] = [[201.0, y], [215.0, y + 0.5]][:n_agents] if n_agents else xy[:2]  # one on the ego, one just ahead
    agents = AgentStates(np.arange(n_agents), xy, rng.uniform(-0.3, 0.3, n_agents), rng.uniform(0, 12, n_agents),
                         np.zeros(n_agents), np.full(n_agents, 4.5), np.full(n_agents, 1.8),
                         np.full(n_agents, int(AgentType.CAR), np.int8))
    ego = np.zeros(11)
    ego[0], ego[1], ego[3] = 200.0, y, v_ego
    empty = MapPolylines(np.zeros((0, 2, 2)), np.zeros(0, np.int8), np.zeros(0, int), np.zeros(0), np.zeros(0, bool),
                         np.zeros(0, np.int8), ())
    obs = Observation(0, -1, 0.0, ego, ego[None], agents, empty, ("ab",), 200.0, 0)
    floats, arrays = _both(monkeypatch, route, obs, 200.0, np.array([off]), np.array([frac]), steps=80)
    np.testing.assert_array_equal(floats, arrays)
    assert np.ptp(floats[0, :, 0]) > 1.0 or v_ego == 0.0  # it really drove


def test_floats_equal_numpy_on_a_rollouts_frames(nets, tmp_path, monkeypatch):
    from cosim.observation import ObservationBuilder
    from cosim.session import ScenarioSpec, run_scenario

    m = load_map(nets["cross"])
    _, _, log = run_scenario(ScenarioSpec(nets["cross"], None, 20.0, 4, 30.0), "pdm", str(tmp_path), m)
    b, ego = ObservationBuilder(m, log.route), np.asarray(log.ego)
    n_agents = 0
    for f in log.frames[::2]:
        k = f.step
        obs = b.build(f.frame_id, f.prev_frame_id, log.times_s[k], ego[k], ego[max(0, k - 19):k + 1], log.agents[k],
                      log.tls[k], log.progress_m[k])
        n_agents += len(obs.agents)
        floats, arrays = _both(monkeypatch, log.route, obs, obs.route_progress_m, np.array([0.0]), np.array([1.0]),
                               steps=80)
        np.testing.assert_array_equal(floats, arrays)
    assert n_agents > 0
