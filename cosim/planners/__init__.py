"""Planner registry: `--planner NAME[:options]`."""

from __future__ import annotations

from cosim.errors import InputError
from cosim.planners.base import Planner


def available() -> list[str]:
    return ["momadv2", "pdm", "idm", "cv", "expert"]


def make_planner(spec: str) -> Planner:
    """Build a planner from its name, optionally with ':'-separated options (MomADv2 ablations)."""
    name, _, opts = spec.partition(":")
    if name == "cv":
        from cosim.planners.simple import ConstantVelocityPlanner
        return ConstantVelocityPlanner()
    if name == "idm":
        from cosim.planners.simple import IDMPlanner
        return IDMPlanner()
    if name == "expert":
        from cosim.planners.simple import ExpertPlanner
        return ExpertPlanner()
    if name == "pdm":
        from cosim.planners.pdm import PDMClosedPlanner
        return PDMClosedPlanner()
    if name == "momadv2":
        raise InputError("planner 'momadv2' has no trained checkpoint yet (see issue #4); use pdm, idm, cv or expert")
    raise InputError(f"unknown planner '{name}'; choose one of: {', '.join(available())}")
