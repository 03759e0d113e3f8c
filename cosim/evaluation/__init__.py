"""Rollout-level evaluation: SUMO map/rollout -> NAVSIM scoring scenes -> per-frame and closed-loop scores."""
