"""The background recorder (a child process encodes and writes) makes the same file as the in-process one,
and a killed run still leaves every shipped second salvageable."""

import contextlib
import dataclasses
import os
import signal
import subprocess
import sys
import time

import pytest

from cosim.recording.reader import load_recording, read_raw

KILLER = r"""
import os, signal, sys
from cosim.map import load_map
from cosim.recording import BackgroundRecorder
from cosim.session import ScenarioSpec, run_scenario
net, out = sys.argv[1], sys.argv[2]
m = load_map(net)
spec = ScenarioSpec(net, None, 15.0, 1, 20.0)
rec = BackgroundRecorder(os.path.join(out, "rollout.mcap"), m, spec, "idm")
with open(os.path.join(out, "child.pid"), "w") as f:
    f.write(str(rec._proc.pid))
if len(sys.argv) > 3 and os.fork() == 0:  # a process forked after the recorder (as `cosim sim`'s expert reference)
    import time
    time.sleep(60)  # outlives this one: it must not hold the recorder child's pipe open
    os._exit(0)
def kill(log, step):
    if step == 75:
        os.kill(os.getpid(), signal.SIGKILL)
run_scenario(spec, "idm", out, m, (rec, kill))
"""


def test_same_messages_as_in_process(nets, tmp_path):
    from cosim.evaluation.report import evaluate
    from cosim.map import load_map
    from cosim.recording import BackgroundRecorder, Recorder
    from cosim.session import ScenarioSpec, run_scenario

    m = load_map(nets["cross"])
    spec = ScenarioSpec(nets["cross"], None, 8.0, 3, 20.0)
    a = Recorder(str(tmp_path / "a.mcap"), m, spec, "idm")
    b = BackgroundRecorder(str(tmp_path / "b.mcap"), m, spec, "idm")  # the child reads the map from the cache
    c = BackgroundRecorder(str(tmp_path / "c.mcap"), dataclasses.replace(m), spec, "idm")  # not the cache's: pickled
    _, _, log = run_scenario(spec, "idm", str(tmp_path), m, (a, b, c))
    _, _, expert = run_scenario(spec, "expert", str(tmp_path), m)
    scores = evaluate(log, m, expert)
    for r in (a, b, c):
        r.end_rollout(log)
        r.add_expert(expert)
        r.close(scores)
    assert b.error is None and c.error is None
    ma = read_raw(a.path).messages
    for r in (b, c):
        mb = read_raw(r.path).messages
        assert len(ma) == len(mb) == r.n_messages > 100
        assert [(x.channel_id, x.log_time, x.data) for x in ma] == [(x.channel_id, x.log_time, x.data) for x in mb]
    assert b.flush_points  # the child flushed once per simulated second
    assert load_recording(b.path).complete["planner"] is True


@pytest.mark.parametrize("forked_sibling", [False, True])
def test_killed_run_leaves_salvageable_file(nets, tmp_path, forked_sibling):
    from cosim.recording.salvage import salvage

    out = str(tmp_path / "run")
    os.makedirs(out)
    err = tmp_path / "stderr.txt"  # a file, not a pipe: the recorder's child has it too
    with open(err, "wb") as f:
        p = subprocess.Popen([sys.executable, "-c", KILLER, nets["cross"], out] + ["fork"] * forked_sibling,
                             stdout=subprocess.DEVNULL, stderr=f, start_new_session=True)
    try:
        p.wait(timeout=120)
        assert p.returncode == -signal.SIGKILL, err.read_text()[-2000:]
        pid = int(open(os.path.join(out, "child.pid")).read())
        for _ in range(200):  # the child sees the closed pipe, writes what it had, exits
            if not _running(pid):
                break
            time.sleep(0.05)
        assert not _running(pid)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(p.pid, signal.SIGKILL)  # the sleeping sibling
    fixed = os.path.join(out, "fixed.mcap")
    salvage(os.path.join(out, "rollout.mcap"), fixed)
    r = load_recording(fixed)
    # shipped after steps 9, 19, ..., 69: instants 0..70 survive
    assert len(r.planner.times_s) == 71
    assert r.complete["planner"] is False


def _running(pid: int) -> bool:
    """pid is a live process (not a zombie: an orphan's is reaped by init, a grandchild's may linger)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except (FileNotFoundError, ProcessLookupError):
        return False
