"""User-facing errors: bad input is reported in one line with exit code 2 (no traceback)."""


class InputError(Exception):
    """Bad input from the user (files, routes, planner names, planner output). Exit code 2."""

    exit_code = 2
