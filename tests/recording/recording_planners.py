"""A planner with candidates (IDM's plan plus laterally shifted copies), for the recording tests."""

import numpy as np

from cosim.planners.simple import IDMPlanner
from cosim.types import Plan


class IdmWithCandidates(IDMPlanner):
    name = "idm_with_candidates"

    def plan(self, obs):
        p = super().plan(obs)
        poses = np.asarray(p.poses, float)
        h = poses[:, 2]
        shifts = np.array([-1.5, -0.5, 0.5, 1.5])
        cands = np.stack([np.column_stack([poses[:, 0] - d * np.sin(h), poses[:, 1] + d * np.cos(h), h]) for d in shifts])
        return Plan(poses, p.dt_s, np.concatenate([poses[None], cands]))
