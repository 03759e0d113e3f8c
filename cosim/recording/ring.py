"""A one-writer, one-reader byte ring in shared memory: the rollout's process hands the recorder's child its
messages without a system call (the child forked or spawned: the memory is a memfd's).

Why: a pipe write that wakes a reader blocked on the pipe costs ~55 µs whatever its size (measured: 4 KB
58 µs, 16 KB 54 µs; a copy into shared memory 7-8 µs), once per simulated second, a third of what recording
cost the cheapest rollout. The child polls the ring instead (every POLL_S, or at once when a doorbell byte
arrives on the pipe that the rollout's process keeps for control messages and that tells the child of its
death by closing).

Layout: a 64-byte header (the writer's and the reader's byte counters, uint64, each only ever grown by its
own side), then `size` bytes. A record is an 8-byte word (payload length, bit 63 set when the message goes
on in the next record), the payload's CRC-32 in the next 8 bytes, the payload, padding to 8 bytes. The
writer publishes a record by storing its counter after the record's bytes; the reader checks the CRC, so
a record read before its bytes arrived (a CPU that reorders stores) is read again, never mis-read.
"""

from __future__ import annotations

import mmap
import os
import time
import zlib

HEADER_B = 64
RECORD_HEADER_B = 16
MORE = 1 << 63
POLL_S = 0.02


def _pad8(n: int) -> int:
    """Records start on 8-byte boundaries, so an 8-byte header never wraps around the ring's end."""
    return (n + 7) & ~7


def _memory_file() -> int:
    """A descriptor of an anonymous file in memory: a memfd (Linux), else an unlinked file in /dev/shm or the
    temporary folder (macOS)."""
    if hasattr(os, "memfd_create"):
        return os.memfd_create("cosim-ring", os.MFD_CLOEXEC)
    import tempfile

    f = tempfile.TemporaryFile(dir="/dev/shm" if os.path.isdir("/dev/shm") else None)
    return os.dup(f.fileno())  # the file object closes its own descriptor; this one stays for the mapping


class ShmRing:
    """Create in the writer, then hand it to the reader: across a fork as it is, or to a spawned process by its
    file descriptor (`fileno()`; the reader opens it with `ShmRing(size_b, fd=...)`). Afterwards one process
    calls `put`, the other `take`."""

    def __init__(self, size_b: int = 256 << 10, fd: int | None = None, populate: bool = True):
        if size_b % 8 or size_b < 1024:
            raise ValueError("the ring's size must be a multiple of 8 bytes, at least 1 KiB")
        self.size_b = size_b
        # a memory file (memfd) mapped MAP_SHARED: a fork shares the pages, and a spawned process maps the same
        # ones from the descriptor. populate: all pages at once, else each at its first write. Either way a page
        # costs ~5 us (shared memory is allocated and zeroed at the first touch), ~1.3 ms per MB; a small ring
        # is best populated (reused lap after lap: a second of simulation is ~20 KB), a large one that a short
        # rollout never fills not
        if fd is None:
            fd = _memory_file()
            os.ftruncate(fd, HEADER_B + size_b)
        self._fd = fd
        flags = mmap.MAP_SHARED | (getattr(mmap, "MAP_POPULATE", 0) if populate else 0)
        self._mm = mmap.mmap(fd, HEADER_B + size_b, flags=flags)
        self._pos = memoryview(self._mm)[:16].cast("Q")  # [0] written up to, [1] read up to (byte counters)
        self._chunk_b = size_b // 4 - RECORD_HEADER_B  # a long message goes as several records, read as they come
        self._partial: list[bytes] = []  # the reader's records of a message not yet whole

    def fileno(self) -> int:
        """The memory file's descriptor, for a spawned reader (pass it with subprocess's pass_fds)."""
        return self._fd

    # ------------------------------------------------------------------ writer
    def put(self, parts, alive=lambda: True, timeout_s: float = 120.0, wake=lambda: None) -> bool:
        """Append one message, the concatenation of the buffers `parts`; waits while the ring is full (after
        calling `wake()`, which should make the reader look now). False when the reader is gone (`alive()`
        false) or has not made room within timeout_s; the ring may then hold part of the message and must not
        be written again."""
        views = [memoryview(p).cast("B") for p in parts]
        n = sum(len(v) for v in views)
        if n <= self._chunk_b:  # the usual case: one record, its parts written one after the other
            return self._put_record(views, n, False, alive, timeout_s, wake)
        whole = memoryview(b"".join(views))
        for i in range(0, n, self._chunk_b):
            if not self._put_record([whole[i:i + self._chunk_b]], min(self._chunk_b, n - i), i + self._chunk_b < n,
                                    alive, timeout_s, wake):
                return False
        return True

    def _put_record(self, views: list, n: int, more: bool, alive, timeout_s: float, wake) -> bool:
        need = RECORD_HEADER_B + _pad8(n)
        w = self._pos[0]
        if self.size_b - (w - self._pos[1]) < need:
            wake()
            t_end = time.monotonic() + timeout_s
            while self.size_b - (w - self._pos[1]) < need:
                if not alive() or time.monotonic() > t_end:
                    return False
                time.sleep(0.0002)
        crc = 0
        for v in views:
            crc = zlib.crc32(v, crc)
        self._write(w, (n | (MORE if more else 0)).to_bytes(8, "little") + crc.to_bytes(8, "little"))
        at = w + RECORD_HEADER_B
        for v in views:
            self._write(at, v)
            at += len(v)
        self._pos[0] = w + need  # published: the reader may now read the record
        return True

    def _write(self, pos: int, data) -> None:
        i = pos % self.size_b
        first = min(len(data), self.size_b - i)
        self._mm[HEADER_B + i:HEADER_B + i + first] = data[:first]
        if first < len(data):  # wraps around the ring's end
            self._mm[HEADER_B:HEADER_B + len(data) - first] = data[first:]

    # ------------------------------------------------------------------ reader
    def take(self) -> list[bytes]:
        """Every whole message written so far, in order (the records of an unfinished long message are kept
        here, so a message longer than the ring passes too)."""
        out = []
        r, w = self._pos[1], self._pos[0]
        while r < w:
            head = self._read(r, RECORD_HEADER_B)
            word, crc = int.from_bytes(head[:8], "little"), int.from_bytes(head[8:], "little")
            n = word & ~MORE
            if n > self._chunk_b:  # a header not yet visible (what is there is an older lap's)
                break
            part = self._read(r + RECORD_HEADER_B, n)
            if zlib.crc32(part) != crc:  # its bytes are not all visible yet: read it again next time
                break
            self._partial.append(part)
            r += RECORD_HEADER_B + _pad8(n)
            if not word & MORE:
                out.append(self._partial[0] if len(self._partial) == 1 else b"".join(self._partial))
                self._partial = []
        self._pos[1] = r
        return out

    def has_data(self) -> bool:
        return self._pos[0] > self._pos[1]

    def _read(self, pos: int, n: int) -> bytes:
        i = pos % self.size_b
        first = min(n, self.size_b - i)
        data = self._mm[HEADER_B + i:HEADER_B + i + first]
        if first < n:
            data += self._mm[HEADER_B:HEADER_B + n - first]
        return data
