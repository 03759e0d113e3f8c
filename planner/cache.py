"""Where the planner keeps what it derives from a checkpoint (TorchScript traces, numpy weights), and how a
checkpoint is identified: torch-free, so that the numpy engine never imports torch (cosim.cache's, shared with
the parsed nets)."""

from __future__ import annotations

from cosim.cache import cache_dir, file_digest

__all__ = ["cache_dir", "file_digest"]
