"""score_plan's human penalty filter (§5.8): only a human value of exactly 0 forgives the agent."""

import numpy as np
import pytest
from scoring_helpers import scene, track

from cosim.control import make_state
from cosim.scoring import Plan, score_plan

Y = -5.25
EGO = make_state(0.0, Y, 0.0, 10.0)


def _straight(speed: float, n: int = 8, dt: float = 0.5) -> Plan:
    k = np.arange(1, n + 1)
    return Plan(np.stack([speed * dt * k, np.full(n, Y), np.zeros(n)], 1), dt)


def test_human_half_score_does_not_forgive_the_agent():
    # A 1 m x 1 m static object (not a vehicle/pedestrian/bicycle) stands in the lane 20 m ahead. Agent
    # and human both drive straight into it at 10 m/s: an at-fault collision with a static object is
    # NC = 0.5 (§4.1) for both. NAVSIM forgives only where the human scores exactly 0: NC stays 0.5,
    # while TTC (0 for the human too: the object is dead ahead) is forgiven.
    sc = scene([track(20.5, Y, 0.0, length=1.0, width=1.0, agent=False)])
    out = score_plan(sc, EGO, _straight(10.0), _straight(10.0), human=_straight(10.0))
    assert out["human"]["nc"] == 0.5 and out["subscores_raw"]["nc"] == 0.5
    assert out["subscores"]["nc"] == 0.5
    assert "nc" not in out["human_filter"]["forgiven"]
    assert out["human"]["ttc"] == 0.0 and out["subscores"]["ttc"] == 1.0 and "ttc" in out["human_filter"]["forgiven"]
    assert out["subscores"]["multiplicative"] == pytest.approx(0.5)
    assert out["epdms"] <= 0.5 + 1e-12
