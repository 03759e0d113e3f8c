"""Scripted planners the tests load through `--planner tests/planners_for_tests.py:Class`."""

import numpy as np

from cosim.types import Plan


class CruiseThenStop:
    """Drives straight ahead at 12 m/s, then from t_stop on asks to stop where it is (a hard brake)."""

    name = "cruise_then_stop"
    controls_ego = True
    speed_mps = 12.0
    t_stop_s = 15.0

    def reset(self, m, route, seed):
        self.t0 = None

    def plan(self, obs):
        self.t0 = obs.time_s if self.t0 is None else self.t0
        x, y, h = obs.ego_state[:3]
        t = 0.5 * np.arange(1, 9)
        v = 0.0 if obs.time_s - self.t0 >= self.t_stop_s else self.speed_mps
        return Plan(np.column_stack([x + v * t * np.cos(h), y + v * t * np.sin(h), np.full(8, h)]), 0.5)


class NaNAfterTwoFrames(CruiseThenStop):
    name = "nan_after_two_frames"

    def plan(self, obs):
        p = super().plan(obs)
        if obs.frame_id >= 2:
            p.poses[3, 0] = np.nan
        return p


class RaisesAtFrameThree(CruiseThenStop):
    """A planner with a bug: raises at frame 3."""

    name = "raises_at_frame_three"

    def plan(self, obs):
        if obs.frame_id >= 3:
            raise ZeroDivisionError("division by zero")
        return super().plan(obs)


class VeerOffRoad(CruiseThenStop):
    """Turns 60° left at once and keeps going: leaves the road."""

    name = "veer_off_road"

    def plan(self, obs):
        x, y, h = obs.ego_state[:3]
        h = h + 1.0
        t = 0.5 * np.arange(1, 9)
        v = 10.0
        return Plan(np.column_stack([x + v * t * np.cos(h), y + v * t * np.sin(h), np.full(8, h)]), 0.5)
