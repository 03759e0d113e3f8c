"""Where the planner keeps what it derives from a checkpoint (TorchScript traces, numpy weights), and how a
checkpoint is identified: torch-free, so that the numpy engine never imports torch."""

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
