"""Record and read back: every field of both rollouts comes back bit for bit; re-scoring equals the live scores."""

import json
import os

import numpy as np

from cosim.recording import codec
from cosim.recording.cli import canonical
from cosim.recording.reader import load_recording


def _same_logs(a, b):
    assert (a.planner, a.seed, a.network, a.route_edges) == (b.planner, b.seed, b.network, b.route_edges)
    assert a.times_s == b.times_s and a.progress_m == b.progress_m
    assert a.sumo_pose_error_m == b.sumo_pose_error_m
    assert len(a.ego) == len(b.ego) and all(np.array_equal(x, y) and x.dtype == y.dtype for x, y in zip(a.ego, b.ego))
    assert a.tls == b.tls
    for x, y in zip(a.agents, b.agents):
        for f in ("uid", "xy_m", "yaw_rad", "speed_mps", "accel_mps2", "length_m", "width_m", "kind"):
            u, v = getattr(x, f), getattr(y, f)
            assert u.dtype == v.dtype and np.array_equal(u, v), f
    assert len(a.frames) == len(b.frames)
    for f, g in zip(a.frames, b.frames):
        assert (f.frame_id, f.prev_frame_id, f.step, f.time_s, f.command, f.progress_m, f.plan_dt_s) == \
               (g.frame_id, g.prev_frame_id, g.step, g.time_s, g.command, g.progress_m, g.plan_dt_s)
        for p, q in ((f.plan_poses, g.plan_poses), (f.candidates, g.candidates)):
            assert (p is None) == (q is None)
            if p is not None:
                assert np.array_equal(np.asarray(p), q) and np.asarray(p).dtype == q.dtype
    assert (a.end_reason, a.error, a.teleports, a.sumo_collisions, a.wall_s) == \
           (b.end_reason, b.error, b.teleports, b.sumo_collisions, b.wall_s)
    assert a.route.edge_ids == b.route.edge_ids and a.route.lane_sequence == b.route.lane_sequence
    assert np.array_equal(a.route.centerline.points, b.route.centerline.points)


def test_round_trip_is_bit_exact(recorded):
    path, _, log, expert, scores = recorded
    r = load_recording(path)
    assert r.complete == {"planner": True, "expert": True}
    assert r.planner.frames[0].candidates.shape[0] == 5  # the candidates made it
    _same_logs(log, r.planner)
    _same_logs(expert, r.expert)
    assert r.run["planner"].endswith(":IdmWithCandidates") and r.run["seed"] == "3"
    assert int(r.meta["cosim.recording"]["format_version"]) == 1
    assert canonical(r.scores) == canonical(scores)


def test_rescore_from_recording_equals_live_scores(recorded):
    from cosim.evaluation.report import evaluate

    path, _, _, _, scores = recorded
    r = load_recording(path)
    assert canonical(evaluate(r.planner, r.map, r.expert)) == canonical(scores)


def test_sim_writes_mcap_and_replay_rescore_matches_scores_json(sim_run, capsys):
    from cosim.cli import main

    mcap = os.path.join(sim_run, "rollout.mcap")
    assert os.path.isfile(mcap)
    capsys.readouterr()
    assert main(["replay", mcap, "--rescore"]) == 0
    out = capsys.readouterr().out
    assert "identical to " + os.path.join(sim_run, "scores.json") in out and "identical to the recorded scores" in out
    with open(os.path.join(sim_run, "config.json")) as f:
        config = json.load(f)
    r = load_recording(mcap, with_map=False)
    assert json.loads(r.meta["cosim.config"]["json"]) == config


def test_replay_reports_a_difference(sim_run, tmp_path, capsys):
    from cosim.cli import main

    with open(os.path.join(sim_run, "scores.json")) as f:
        s = json.load(f)
    s["epdms"] = 0.123
    bad = tmp_path / "scores.json"
    bad.write_text(json.dumps(s))
    assert main(["replay", os.path.join(sim_run, "rollout.mcap"), "--rescore", "--scores", str(bad)]) == 1
    assert "DIFFERS" in capsys.readouterr().err


def test_codec_is_bit_exact():
    vals = np.array([0.1, -0.0, np.nan, np.inf, 5e-324, 1.7976931348623157e308])
    data = codec.encode({"s": "x", "f": 0.1 + 0.2}, a=vals, b=np.arange(6, dtype=np.int8).reshape(2, 3),
                        c=np.zeros((0, 3), np.float32), d=np.asfortranarray(np.eye(3)), skipped=None)
    v, arr = codec.decode(data)
    assert v == {"s": "x", "f": 0.1 + 0.2}
    assert arr["a"].tobytes() == vals.tobytes()
    assert arr["b"].dtype == np.int8 and arr["b"].shape == (2, 3)
    assert arr["c"].shape == (0, 3) and arr["c"].dtype == np.float32
    assert np.array_equal(arr["d"], np.eye(3)) and "skipped" not in arr
