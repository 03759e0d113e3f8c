"""The tail split of the scoring beside the rollout (cosim.evaluation.beside.Split)."""

import multiprocessing as mp

from cosim.evaluation.beside import CHUNK, MIN_CHUNK, Split


def test_the_split_hands_every_frame_to_exactly_one_process():
    """Claims from the front (the child) and the back (this process) never overlap and leave nothing out, and
    shrink near the meeting point so that the two finish together."""
    split = Split(mp.get_context("fork"))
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
