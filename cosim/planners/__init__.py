"""Planner registry: `--planner NAME[:options]`."""

from __future__ import annotations

import os

from cosim.errors import InputError
from cosim.planners.base import Planner


def available() -> list[str]:
    return ["momadv2", "pdm", "idm", "cv", "expert"]


def _load_user_planner(spec: str) -> Planner:
    """`package.module:Class` or `path/to/file.py:Class`: a researcher's own planner, built with no arguments."""
    import importlib
    import importlib.util
    import os

    target, _, cls_name = spec.rpartition(":")
    try:
        if target.endswith(".py"):
            if not os.path.isfile(target):
                raise InputError(f"planner file not found: {target}")
            mod_spec = importlib.util.spec_from_file_location(os.path.basename(target)[:-3], target)
            module = importlib.util.module_from_spec(mod_spec)
            mod_spec.loader.exec_module(module)
        else:
            module = importlib.import_module(target)
        planner = getattr(module, cls_name)()
    except InputError:
        raise
    except Exception as e:
        raise InputError(f"cannot load planner '{spec}': {type(e).__name__}: {e}") from None
    for attr in ("name", "controls_ego", "reset", "plan"):
        if not hasattr(planner, attr):
            raise InputError(f"planner '{spec}' lacks '{attr}' (see cosim.planners.base.Planner)")
    return planner


def check_name(spec: str) -> None:
    """InputError for a planner name make_planner would not know, without building (or importing) anything."""
    name = spec.partition(":")[0]
    if not ("." in name or "/" in name or name in available()):
        raise InputError(f"unknown planner '{name}'; choose one of: {', '.join(available())}")


def make_planner(spec: str) -> Planner:
    """Build a planner from its name, optionally with ':'-separated options (MomADv2 ablations),
    or a researcher's own class given as `package.module:Class` or `file.py:Class`."""
    name, _, opts = spec.partition(":")
    if "." in name or "/" in name:
        return _load_user_planner(spec)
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
        # a missing planner file is bad input: said before torch is imported (seconds on a loaded machine)
        ckpt = next((p.partition("=")[2].strip() for p in (opts or "").split(",") if p.strip().startswith("ckpt=")), "")
        if ckpt and not os.path.isfile(ckpt):
            raise InputError(f"MomADv2 checkpoint not found: {ckpt} (train one with `make train`)")
        from planner.agent import MomADv2Planner  # the learned planner lives in the top-level `planner` package
        return MomADv2Planner.from_spec(opts)
    check_name(spec)
    raise AssertionError(f"planner '{name}' is in available() but not built here")
