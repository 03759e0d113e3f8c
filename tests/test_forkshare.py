"""What the rollout's process shares with the expert reference's forked child (cosim.forkshare): the lock
excludes, the event is seen once set and stays set, the integers are the same memory on both sides."""

import os
import signal
import time

from cosim.forkshare import ForkEvent, ForkLock, shared_ints


def _forked(body) -> int:
    pid = os.fork()
    if pid == 0:
        try:
            body()
        finally:
            os._exit(0)
    return pid


def _joined(pid: int, timeout_s: float = 10.0) -> bool:
    """The child ended within timeout_s (else it is killed: a wait that never returns fails, not hangs)."""
    t_end = time.monotonic() + timeout_s
    while time.monotonic() < t_end:
        if os.waitpid(pid, os.WNOHANG)[0]:
            return True
        time.sleep(0.01)
    os.kill(pid, signal.SIGKILL)
    os.waitpid(pid, 0)
    return False


def test_the_lock_excludes_a_forked_child():
    """Two processes add 1 to a shared counter 300 times each, reading and writing it with a pause between: under
    the lock no update is lost."""
    lock, counter = ForkLock(), shared_ints([0])

    def add():
        for _ in range(300):
            with lock:
                v = counter[0]
                time.sleep(0)  # the other process's turn, were it not excluded
                counter[0] = v + 1

    pid = _forked(add)
    add()
    assert _joined(pid) and counter[0] == 600


def test_the_event_is_seen_across_the_fork_and_stays_set():
    ev, seen = ForkEvent(), shared_ints([0, 0])

    def child():
        ev.wait()
        seen[0] = 1
        ev.wait()  # set for good: a second wait returns at once
        seen[1] = int(ev.is_set())

    pid = _forked(child)
    assert not ev.is_set()
    time.sleep(0.05)
    assert seen[0] == 0  # still waiting
    ev.set()
    ev.set()  # idempotent
    assert _joined(pid) and list(seen) == [1, 1] and ev.is_set()
