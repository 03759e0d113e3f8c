"""The recorder's child process: spawned by `RecorderChild` (a fresh interpreter running `main(RING_FD RING_SIZE
BELL_FD REPLY_FD)`), served by cosim.recording.background.serve.

Spawned, not forked: a fork of the rollout's process cost it ~4.5 ms (copying the page tables of a 110-300 MB
process), and afterwards every page the rollout wrote was copied first while the child lived (copy-on-write,
~5 us a page; 1,400-2,750 more page faults in a 60 s rollout, measured), which the rollout paid inside its own
stages. A spawned interpreter shares nothing but the ring and two pipes, and costs ~0.8 ms to start.

Before anything heavy (numpy, the writer) is imported, a thread starts draining the ring into a queue: the
rollout's process never waits on a full ring while this interpreter starts up (~50 ms, then ~0.3-0.6 s of the
imports and the Recorder's own start: hashing the net, the road mesh). The doorbell pipe's end of file tells it
that the rollout's process is gone. This module imports only the standard library and the ring, so that
`cosim sim` spawns the child before its own imports.
"""

from __future__ import annotations

import contextlib
import os
import pickle
import queue
import select
import subprocess
import sys
import threading

from cosim.recording.ring import POLL_S, ShmRing

# 1 MB, about 50 s of simulation, 0.4 s of the fastest rollout: the parent does not wait while the child starts
# up. The child drains the ring as it comes from ~50 ms after the spawn, whatever its own backlog, but not while
# its main thread imports a C extension (numpy's takes ~70 ms and holds the GIL): a 256 KB ring (0.1 s of the
# expert's rollout) filled then, and the rollout waited up to 0.15 s (measured)
RING_B = 1 << 20
# the folder holding this cosim package: the child imports the same one, wherever this process was started (put
# first only where it is not on the path already: a site-packages folder ahead of the standard library would shadow it)
_PACKAGE_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
_ENTRY = ("import sys\n"
          "if sys.argv[1] not in sys.path: sys.path.insert(0, sys.argv[1])\n"
          "from cosim.recording.child import main\n"
          "main(sys.argv[2:])\n")


def background_available() -> bool:
    """A POSIX system (a descriptor passes to the child) where COSIM_RECORD_INPROCESS=1 does not ask for the
    in-process Recorder."""
    return os.name == "posix" and os.environ.get("COSIM_RECORD_INPROCESS") != "1"


def spawn_child() -> "RecorderChild | None":
    """A RecorderChild for make_recorder where background recording is available, else None."""
    return RecorderChild() if background_available() else None


class RecorderChild:
    """The spawned child, its ring and its two pipes, waiting for a BackgroundRecorder's first message. Spawn it
    early (`cosim sim` does, before its own imports and the map): the child's interpreter and imports (~0.4 s of
    CPU) then overlap this process's start-up instead of delaying the end of a short rollout. One recorder each;
    close() without one lets it exit (it reads end of file)."""

    def __init__(self):
        self.ring = ShmRing(RING_B, populate=False)  # pages as they are written
        bell_r, self._bell = os.pipe()  # parent -> child: doorbells, and EOF at the parent's death
        self._reply, reply_w = os.pipe()  # child -> parent: length-prefixed pickles
        fds = (self.ring.fileno(), bell_r, reply_w)
        try:
            self.proc = subprocess.Popen([sys.executable, "-c", _ENTRY, _PACKAGE_ROOT, str(fds[0]), str(self.ring.size_b),
                                          *map(str, fds[1:])], pass_fds=fds, stdin=subprocess.DEVNULL)
        except BaseException:
            os.close(self._bell)
            os.close(self._reply)
            raise
        finally:
            for fd in fds:  # the child's now (the ring stays mapped here)
                os.close(fd)
        _LIVE.add(self)
        self.taken = False
        self.closed = False

    def alive(self) -> bool:
        return self.proc.poll() is None

    def ring_doorbell(self) -> bool:
        """Make the child look at the ring now; False when it is gone."""
        try:
            os.write(self._bell, b"!")
        except OSError:  # BrokenPipeError: the child has exited
            return False
        return True

    def poll_reply(self, timeout_s: float) -> bool:
        """An answer (or the child's end) is there to read within timeout_s."""
        return bool(select.select([self._reply], [], [], timeout_s)[0])

    def recv_reply(self):
        """The child's next answer; EOFError when it has exited without one."""
        n = int.from_bytes(_read_exactly(self._reply, 8), "little")
        return pickle.loads(_read_exactly(self._reply, n))

    def close(self) -> None:
        """This side's pipe ends: the child reads end of file (and, unless it was told to close, leaves the file
        unfinished, as after this process's death). Idempotent."""
        _LIVE.discard(self)
        if not self.closed:
            self.closed = True
            for fd in (self._bell, self._reply):
                with contextlib.suppress(OSError):
                    os.close(fd)


def _read_exactly(fd: int, n: int) -> bytes:
    out = b""
    while len(out) < n:
        b = os.read(fd, n - len(out))
        if not b:
            raise EOFError("the recorder process ended")
        out += b
    return out


def send_reply(fd: int, msg) -> None:
    """The child's answer to the parent (RecorderChild.recv_reply reads it)."""
    b = pickle.dumps(msg, protocol=pickle.HIGHEST_PROTOCOL)
    view = memoryview(len(b).to_bytes(8, "little") + b)
    while view:
        view = view[os.write(fd, view):]


# this process's live children: a process forked from this one (the expert reference's) closes their pipe ends, so
# that a recorder's child still reads end of file when this process dies
_LIVE: set[RecorderChild] = set()


def _close_in_fork() -> None:
    for c in list(_LIVE):
        c.close()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_close_in_fork)


# ---- the child's side -----------------------------------------------------------------------------------------
def drain(bell_fd: int, ring: ShmRing, inbox: queue.SimpleQueue) -> None:
    """Every message of the ring into `inbox`, raw, as it comes (every POLL_S, at once on a doorbell byte; without
    a pause while the ring holds data), so the ring never stays full however far behind the child's own work is;
    at the doorbell pipe's end of file (the rollout's process is gone) what the ring holds, then None."""
    bell = select.poll()
    bell.register(bell_fd, select.POLLIN)
    eof = False
    while not eof:
        while bell.poll(0 if ring.has_data() else POLL_S * 1000):
            try:
                eof = not os.read(bell_fd, 4096)
            except OSError:
                eof = True
            if eof:
                break
        for b in ring.take():
            inbox.put(b)
    for b in ring.take():
        inbox.put(b)
    inbox.put(None)


def main(argv: list[str]) -> None:
    ring_fd, ring_size, bell_fd, reply_fd = (int(a) for a in argv)
    ring = ShmRing(ring_size, fd=ring_fd)
    inbox: queue.SimpleQueue = queue.SimpleQueue()
    threading.Thread(target=drain, args=(bell_fd, ring, inbox), daemon=True).start()
    with contextlib.suppress(OSError):
        os.nice(10)  # the rollout comes first where the two share a CPU
    from cosim.recording.background import serve  # numpy, the log stream: once the ring is being drained

    try:
        serve(inbox, reply_fd)
    finally:
        # what serve wrote is flushed; the Recorder's atexit close() must not run: after the rollout's process died
        # the file stays unfinished for `cosim replay --salvage`, as a killed recorder's would
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(0)
