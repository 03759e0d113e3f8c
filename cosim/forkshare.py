"""What this process shares with a child it forks (the expert reference's): a lock, an event and a few integers,
without multiprocessing's synchronisation primitives.

Why: their first use in a process imports and builds them (measured: a `Lock` 16 ms, a `RawArray` 5.6 ms, then
0.2 ms for both again), and `cosim sim` made them once, on its start-up's path. A pipe holding one byte is a
lock (the holder has read it), a pipe that has a byte is a set event, and an anonymous shared mapping holds the
integers: ~50 µs to make, nothing imported.
"""

from __future__ import annotations

import mmap
import os
import select
import weakref


class ForkLock:
    """A lock for this process and the children it forks afterwards (a context manager)."""

    def __init__(self):
        self._r, self._w = os.pipe()
        os.write(self._w, b".")  # the token
        weakref.finalize(self, _close, self._r, self._w)

    def __enter__(self) -> "ForkLock":
        os.read(self._r, 1)  # blocks while another process holds the token
        return self

    def __exit__(self, *exc) -> None:
        os.write(self._w, b".")


class ForkEvent:
    """An event one process sets and another waits for (set once, for good)."""

    def __init__(self):
        self._r, self._w = os.pipe()
        weakref.finalize(self, _close, self._r, self._w)

    def set(self) -> None:
        if not self.is_set():
            os.write(self._w, b"!")

    def is_set(self) -> bool:
        return bool(select.select([self._r], [], [], 0)[0])

    def wait(self) -> None:
        select.select([self._r], [], [])  # the byte stays: every later wait returns at once


def shared_ints(values: list[int]) -> memoryview:
    """int64 values in memory shared with children forked afterwards (a writable (len,) memoryview)."""
    mm = mmap.mmap(-1, 8 * max(len(values), 1))  # anonymous and MAP_SHARED
    view = memoryview(mm).cast("q")
    for i, v in enumerate(values):
        view[i] = v
    return view


def _close(*fds: int) -> None:
    for fd in fds:
        try:
            os.close(fd)
        except OSError:
            pass
