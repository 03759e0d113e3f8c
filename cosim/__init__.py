"""SUMO co-simulation evaluator for driving planners."""

__version__ = "0.1.0"
