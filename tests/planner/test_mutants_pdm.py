"""PDM-Closed scores what it outputs: its plan's poses at 0.5 s .. 4.0 s, not one 0.5 s sample off."""

import numpy as np
import pytest


def _free_road_plan(nets, v0):
    from cosim.control.state import make_state
    from cosim.map import load_map
    from cosim.map.route import build_route
    from cosim.observation import ObservationBuilder
    from cosim.planners.pdm import PDMClosedPlanner
    from cosim.types import AgentStates

    m = load_map(nets["straight"])  # one straight 1000 m lane along x, 20 m/s limit, nobody else
    route = build_route(m, ["ab"])
    y = float(route.centerline.points[0, 1])
    ego = make_state(100.0, y, 0.0, v0)
    s0, _ = route.centerline.project(ego[:2])
    none = AgentStates(np.zeros(0, int), np.zeros((0, 2)), *(np.zeros(0) for _ in range(5)), np.zeros(0, np.int8))
    obs = ObservationBuilder(m, route).build(0, -1, 0.0, ego, ego[None], none, (), float(s0))
    pdm = PDMClosedPlanner()
    pdm.reset(m, route, 0)
    return ego, pdm, pdm.plan(obs)


@pytest.mark.parametrize("v0", [20.0, 6.0])
def test_pdm_reports_the_progress_of_the_plan_it_outputs(nets, v0):
    from cosim.control import plan_to_reference, simulate

    ego, pdm, plan = _free_road_plan(nets, v0)
    assert plan.dt_s == 0.5
    if v0 == 20.0:  # at the limit IDM keeps 20 m/s: the centre line, 10 m per 0.5 s pose (hand)
        np.testing.assert_allclose(plan.poses[:8, 0], 100.0 + 10.0 * np.arange(1, 9), atol=0.05)
    else:  # below the limit the chosen plan accelerates along the centre line
        assert np.all(np.diff(plan.poses[:8, 0], prepend=100.0) > 3.0) and np.all(np.diff(plan.poses[:8, 0], 2) > 0)
    # NAVSIM scores the 4 s (41 samples) of the output plan as tracked from the ego: on a straight road
    # along x with heading 0 the box centre's progress is the rear axle's x(4 s) - x(0).
    states = simulate(plan_to_reference(ego, plan.poses[:8], 0.5, 4.0, 0.1)[None], ego, 0.1)[0]
    progress = states[-1, 0] - states[0, 0]
    assert np.abs(states[:, 1] - ego[1]).max() < 1e-6
    assert pdm.last_scores["progress_m"] == pytest.approx(progress, abs=0.05)
    assert pdm.last_scores["ep"] == 1.0 and plan.info["pdm_score"] == pytest.approx(1.0)
