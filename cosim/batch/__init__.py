"""Headless batch scoring: a suite of scenarios x planners, run on a process pool (or Ray), resumable
results (results.jsonl) and NAVSIM-style summary tables.

    cosim batch --suite suites/default.toml --workers N --out DIR [--backend local|ray] [--resume]
"""
