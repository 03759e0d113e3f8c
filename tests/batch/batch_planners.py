"""Planners that misbehave, for the batch tests (loaded as `batch_planners.py:Class` from a suite)."""

import os
import signal
import time

import numpy as np

from cosim.types import Plan


class _Straight:
    name = "straight"
    controls_ego = True

    def reset(self, m, route, seed):
        pass

    def plan(self, obs):
        x, y, h = obs.ego_state[:3]
        t = 0.5 * np.arange(1, 9)
        return Plan(np.column_stack([x + 10 * t * np.cos(h), y + 10 * t * np.sin(h), np.full(8, h)]), 0.5)


class Boom(_Straight):
    """Raises inside the rollout (a planner bug)."""

    def plan(self, obs):
        raise RuntimeError("planner exploded")


class Hang(_Straight):
    """Never returns (the run must be killed at its time limit)."""

    def plan(self, obs):
        while True:
            time.sleep(1)


class Segfault(_Straight):
    """Kills its own process (a crash in native code)."""

    def plan(self, obs):
        os.kill(os.getpid(), signal.SIGSEGV)


class NaNPlan(_Straight):
    """Bad planner output: the rollout stops with an error."""

    def plan(self, obs):
        p = super().plan(obs)
        p.poses[2, 0] = np.nan
        return p
