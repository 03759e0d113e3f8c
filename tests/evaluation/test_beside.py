"""The tail split of the scoring beside the rollout (cosim.evaluation.beside.Split)."""

import os

from cosim.evaluation.beside import CHUNK, MIN_CHUNK, Split


def test_the_split_hands_every_frame_to_exactly_one_process():
    """Claims from the front (the child) and the back (this process) never overlap and leave nothing out, and
    shrink near the meeting point so that the two finish together."""
    split = Split()
    assert split.front(40) == CHUNK  # open (the rollout goes on): whole chunks
    n, front, back = 100, [(0, CHUNK)], []
    while True:
        b = split.back(n)
        lo = front[-1][1]
        f = split.front(n)
        if f > lo:
            front.append((lo, f))
        if b is not None:
            back.append(b)
        if b is None and f == lo:
            break
    got = sorted(front + back)
    assert got[0][0] == 0 and got[-1][1] == n and all(a[1] == b[0] for a, b in zip(got, got[1:]))
    sizes = [b - a for a, b in got]
    assert back[0] == (n - CHUNK, n) and min(sizes) >= 1 and sizes.count(MIN_CHUNK) >= 2
    assert split.back(n) is None and split.front(n) == front[-1][1]


def test_a_forked_child_and_this_process_share_the_split():
    """The child's claims (front) and this process's (back), made at the same time, still cover every frame
    once: the counters and the lock are shared across the fork."""
    split, n = Split(), 400
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: claim from the front until the two meet
        os.close(r)
        got, lo = [], 0
        while (f := split.front(n)) > lo:
            got.append(f"{lo}:{f}")
            lo = f
        os.write(w, ",".join(got).encode())
        os._exit(0)
    os.close(w)
    back = []
    while (b := split.back(n)) is not None:
        back.append(b)
    out = b""
    while chunk := os.read(r, 65536):
        out += chunk
    os.waitpid(pid, 0)
    front = [tuple(int(x) for x in c.split(":")) for c in out.decode().split(",") if c]
    got = sorted(front + back)
    assert got[0][0] == 0 and got[-1][1] == n and all(a[1] == b[0] for a, b in zip(got, got[1:]))
