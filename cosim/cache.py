"""Where the project keeps what it derives from input files (parsed nets, the planner's traces and numpy
weights): `$COSIM_CACHE_DIR`, default ~/.cache/cosim; entries are keyed by the bytes they come from."""

from __future__ import annotations

import hashlib
import os


def cache_dir() -> str:
    if os.environ.get("COSIM_CACHE_DIR"):
        return os.environ["COSIM_CACHE_DIR"]
    home = os.path.expanduser("~")
    if home.startswith("~"):  # no home directory: not a folder named "~" in the working directory
        import tempfile

        home = tempfile.gettempdir()
    return os.path.join(home, ".cache", "cosim")


def file_digest(path: str) -> str:
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()
