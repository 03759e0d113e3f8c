"""Array helpers the hot paths share.

``unique`` is ``np.unique(a)`` for the plain call (sorted distinct values, flattened). NumPy 2.4 answers
that call from a hash table that is 3-9x slower than sorting on the 200-5,000-element index arrays the
scorer and the planner's checks deduplicate (44 vs 15 us, 1.2 ms vs 0.14 ms), and its first call imports
``numpy.ma`` (35-50 ms of every process's start-up).
"""

from __future__ import annotations

import numpy as np

__all__ = ["unique"]


def unique(a) -> np.ndarray:
    """Sorted distinct values of ``a`` (any shape, flattened); NaNs, if any, are each kept."""
    s = np.sort(np.asarray(a), axis=None)
    if s.size < 2:
        return s
    keep = np.empty(s.shape, bool)
    keep[0] = True
    np.not_equal(s[1:], s[:-1], out=keep[1:])
    return s[keep]
