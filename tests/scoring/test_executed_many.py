"""PDM-Closed over a whole rollout at once (the EP reference of every frame) equals planning frame by frame."""

import os

import numpy as np

from cosim.map import load_map
from cosim.planners.pdm import PDMClosedPlanner
from cosim.session import ScenarioSpec, run_scenario


ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_plan_many_equals_plan_frame_by_frame(tmp_path):
    net = os.path.join(ROOT, "networks", "junction.net.xml")
    m = load_map(net)
    seen = []
    spec = ScenarioSpec(net, os.path.join(ROOT, "routes", "junction.rou.xml"), 25.0, 2, 20.0)
    log = run_scenario(spec, "idm", str(tmp_path), m, frame_hooks=(lambda obs, plan: seen.append(obs),))[2]
    assert len(seen) >= 20 and any(len(o.agents) for o in seen)
    pdm = PDMClosedPlanner(plan_steps=40)
    pdm.reset(m, log.route, 2)
    one = [pdm.plan(o) for o in seen]
    many = pdm.plan_many(seen)
    for a, b in zip(one, many):
        np.testing.assert_allclose(b.poses, a.poses, rtol=0, atol=1e-9)
        np.testing.assert_allclose(b.candidates, a.candidates, rtol=0, atol=1e-9)
    assert len({p.poses.round(3).tobytes() for p in one}) > 10  # the frames really differ
