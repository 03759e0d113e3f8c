"""Crash safety: a file cut anywhere keeps every flushed message; a SIGKILLed run is salvaged."""

import os
import shutil
import signal
import subprocess
import sys

import pytest
from mcap.reader import make_reader

from cosim.errors import InputError
from cosim.recording.reader import load_recording, read_raw
from cosim.recording.salvage import salvage

HERE = os.path.dirname(os.path.abspath(__file__))


def _cut(src, dst, n):
    with open(src, "rb") as f:
        data = f.read(n)
    with open(dst, "wb") as f:
        f.write(data)


def test_truncated_at_many_points_keeps_all_flushed_messages(recorded, tmp_path):
    path, rec, *_ = recorded
    full = read_raw(path).messages
    size = os.path.getsize(path)
    points = rec.flush_points
    assert len(points) >= 15  # one flush per simulated second
    cuts = set()
    for (a, _), (b, _) in zip(points, points[1:]):
        cuts |= {a, a + 1, (a + b) // 2, b - 1}
    cuts |= {points[0][0] - 1, size - 1, size - 20}
    for cut in sorted(c for c in cuts if 0 < c < size):
        flushed = max((n for pos, n in points if pos <= cut), default=0)
        bad = str(tmp_path / "cut.mcap")
        _cut(path, bad, cut)
        with pytest.raises(InputError, match="truncated.*--salvage"):
            load_recording(bad, with_map=False)
        out = str(tmp_path / "fixed.mcap")
        if flushed == 0:
            continue
        rep = salvage(bad, out)
        assert rep.messages >= flushed, cut
        with open(out, "rb") as f:  # a valid, indexed MCAP file again
            reader = make_reader(f)
            assert reader.get_summary() is not None
            got = [m for _, _, m in reader.iter_messages(log_time_order=False)]
        assert [m.data for m in got] == [m.data for m in full[:len(got)]]
        r = load_recording(out)
        assert len(r.planner.times_s) >= 1


KILLER = r"""
import os, signal, sys
from cosim.map import load_map
from cosim.recording import Recorder
from cosim.session import ScenarioSpec, run_scenario
net, out = sys.argv[1], sys.argv[2]
m = load_map(net)
spec = ScenarioSpec(net, None, 15.0, 1, 20.0)
rec = Recorder(os.path.join(out, "rollout.mcap"), m, spec, "idm")
def kill(log, step):
    if step == 75:
        os.kill(os.getpid(), signal.SIGKILL)
run_scenario(spec, "idm", out, m, (rec, kill))
"""


def test_killed_run_is_salvaged(nets, tmp_path, capsys):
    from cosim.cli import main

    out = str(tmp_path / "run")
    p = subprocess.run([sys.executable, "-c", KILLER, nets["cross"], out], capture_output=True, timeout=120)
    assert p.returncode == -signal.SIGKILL, p.stderr.decode()[-2000:]
    mcap = os.path.join(out, "rollout.mcap")
    capsys.readouterr()
    assert main(["replay", mcap]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "truncated" in err[0] and "--salvage" in err[0]
    assert main(["replay", mcap, "--salvage", "--rescore"]) == 0
    assert "salvaged" in capsys.readouterr().out
    r = load_recording(os.path.join(out, "rollout.salvaged.mcap"))
    # flushed after steps 9, 19, ..., 69: instants 0..70 survive; step 75 was written but never flushed
    assert len(r.planner.times_s) == 71
    assert r.complete["planner"] is False and r.planner.end_reason.startswith("recording incomplete")
    shutil.rmtree(out)
