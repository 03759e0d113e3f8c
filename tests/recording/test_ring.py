"""The shared-memory ring between the rollout's process and the recorder's child: every message arrives
whole and in order (around the ring's end, longer than the ring, across a fork), a record whose bytes
are not all there is never handed out, and a writer facing a full ring of a dead reader gives up."""

import multiprocessing
import os

import numpy as np
import pytest

from cosim.recording.ring import ShmRing


def _messages(n: int, seed: int = 0) -> list[bytes]:
    rng = np.random.default_rng(seed)
    return [rng.integers(0, 256, int(rng.integers(0, 3000)), dtype=np.uint8).tobytes() for _ in range(n)]


def test_messages_come_out_whole_and_in_order_around_the_end():
    ring = ShmRing(8192)  # small: the 200 messages (up to 3 KB, in several records) wrap around it many times
    sent, got = _messages(200), []
    for i in range(0, len(sent), 2):
        for m in sent[i:i + 2]:
            assert ring.put((m[:7], m[7:]), timeout_s=1)  # a message may come in parts: they arrive as one
        got += ring.take()
    assert got == sent
    assert ring.take() == []


def test_a_message_longer_than_the_ring_passes_through_a_forked_reader():
    ring = ShmRing(4096)
    big = os.urandom(50_000)  # 12 times the ring
    small = _messages(20, seed=1)
    ctx = multiprocessing.get_context("fork")
    r, w = ctx.Pipe(duplex=False)

    def reader():
        out = []
        while len(out) < len(small) + 1:
            out += ring.take()
        w.send_bytes(b"".join(len(x).to_bytes(8, "little") + x for x in out))

    p = ctx.Process(target=reader)
    p.start()
    assert ring.put((small[0],)) and ring.put((big,), alive=p.is_alive, timeout_s=30)
    for m in small[1:]:
        assert ring.put((m,), alive=p.is_alive, timeout_s=30)
    blob, out, i = r.recv_bytes(), [], 0
    while i < len(blob):
        n = int.from_bytes(blob[i:i + 8], "little")
        out.append(blob[i + 8:i + 8 + n])
        i += 8 + n
    p.join(10)
    assert out == [small[0], big] + small[1:]


def test_a_record_whose_bytes_do_not_match_its_checksum_waits():
    ring = ShmRing(4096)
    ring.put((b"first",))
    ring.put((b"second message",))
    # as a reader may see it on a CPU that reorders stores: the second record's payload not yet written
    at = 64 + 16 + 8 + 16  # header, the first record (16 + 8 padded), the second's record header
    ring._mm[at] ^= 0xFF
    assert ring.take() == [b"first"]
    assert ring.take() == []
    ring._mm[at] ^= 0xFF
    assert ring.take() == [b"second message"]


def test_a_full_ring_of_a_dead_reader_gives_up():
    ring = ShmRing(1024)
    assert ring.put((b"x" * 900,))
    woken = []
    assert not ring.put((b"y" * 900,), alive=lambda: False, wake=lambda: woken.append(1))
    assert woken == [1]  # the reader was told to look before the writer waited


def test_bad_size_refused():
    with pytest.raises(ValueError):
        ShmRing(1000)


@pytest.mark.parametrize("memfd", [True, False])
def test_a_spawned_reader_maps_the_ring_by_its_descriptor(monkeypatch, memfd):
    """The recorder's child is spawned (cosim.recording.child): it maps the ring from the descriptor it inherits,
    a memfd, or where there is none (macOS) an unlinked temporary file."""
    import subprocess
    import sys

    if not memfd:
        monkeypatch.delattr(os, "memfd_create", raising=False)
    ring = ShmRing(4096, populate=memfd)
    sent = _messages(30, seed=2)
    reader = ("import os, sys; from cosim.recording.ring import ShmRing\n"
              "r = ShmRing(4096, fd=int(sys.argv[1])); out = []\n"
              "while len(out) < 30: out += r.take()\n"
              "sys.stdout.write(','.join(m.hex() for m in out))")
    p = subprocess.Popen([sys.executable, "-c", reader, str(ring.fileno())], pass_fds=(ring.fileno(),),
                         stdout=subprocess.PIPE)
    for m in sent:
        assert ring.put((m,), alive=lambda: p.poll() is None, timeout_s=30)
    out = p.communicate(timeout=60)[0].decode()
    assert [bytes.fromhex(h) for h in out.split(",")] == sent
