"""Scripted, reactive scenarios (`cosim scenarios`, `cosim sim --scenario TYPE[:p=v,...]`): the catalogue of types
(cosim.scenarios.catalogue), their building blocks (base, road, vehicles) and the verdict on a finished run
(outcome).

The catalogue is loaded on first use of one of its names. Why: every scored run imports `outcome`, which
imports this package, and the eight types' modules (27 dataclasses, ~35 ms of a `cosim sim` start-up) are needed
only by a run that scripts a scenario.
"""

from __future__ import annotations

import importlib

__all__ = ["CATALOGUE", "NoPlace", "PreparedScenario", "describe", "parse_spec", "prepare"]


def __getattr__(name: str):
    if name in __all__:
        return getattr(importlib.import_module("cosim.scenarios.catalogue"), name)
    raise AttributeError(f"module 'cosim.scenarios' has no attribute {name!r}")
