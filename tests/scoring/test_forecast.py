"""The planning view's agent forecasts (cosim.scoring.layers.constant_velocity_agents): constant velocity, as
PDM-Closed plans; with braking_mps2, an agent braking harder than that keeps braking until it stands."""

import numpy as np

from cosim.scoring.layers import constant_velocity_agents
from cosim.types import AgentStates, AgentType


def _agents(speed, accel):
    n = len(speed)
    return AgentStates(np.arange(1, n + 1), np.column_stack([np.zeros(n), 10.0 * np.arange(n)]), np.zeros(n),
                       np.array(speed, float), np.array(accel, float), np.full(n, 4.0), np.full(n, 2.0),
                       np.full(n, int(AgentType.CAR), np.int8))


def test_a_braking_agent_keeps_braking_to_a_stop_and_the_others_keep_their_speed():
    a = _agents([10.0, 10.0, 0.0], [-5.0, -0.3, -5.0])  # braking hard; easing off; standing
    t = 0.1 * np.arange(41)
    cv = constant_velocity_agents(a, np.zeros(0, bool))
    np.testing.assert_allclose(cv.boxes[:, 0, 0], 10.0 * t)  # CV: the braking lead 40 m on at 4 s
    got = constant_velocity_agents(a, np.zeros(0, bool), braking_mps2=0.5)
    # 10 m/s at -5 m/s^2: 7.5 m at 1 s, standing after 2 s at 10 m (hand kinematics, not the formula's code)
    np.testing.assert_allclose(got.boxes[[10, 20, 30, 40], 0, 0], [7.5, 10.0, 10.0, 10.0], atol=1e-12)
    np.testing.assert_allclose(got.speed_mps[[0, 10, 20, 40], 0], [10.0, 5.0, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(got.boxes[:, 1], cv.boxes[:, 1])  # -0.3 m/s^2: under the threshold, CV
    np.testing.assert_allclose(got.boxes[:, 2], cv.boxes[:, 2])  # standing: stays
    np.testing.assert_allclose(got.boxes[:, :, 1:], cv.boxes[:, :, 1:])  # only along its heading, only x here
