"""Closed-loop behaviour with SUMO: reactive traffic, ego pose contract, determinism."""

import os

import numpy as np
import pytest

from cosim.map import load_map
from cosim.map.route import build_route, continuation
from cosim.rollout import RolloutConfig, run_rollout
from cosim.summary import summarize
from cosim.world import World, WorldConfig
from planners_for_tests import CruiseThenStop, NaNAfterTwoFrames

FOLLOWER_ROUTES = """<routes>
  <vType id="car" vClass="passenger" sigma="0"/>
  <vehicle id="follower" type="car" depart="3" departSpeed="max"><route edges="ab"/></vehicle>
</routes>"""


def _rollout(net, routes, planner, seconds, tmp_path, seed=0, warmup_s=0.0):
    m = load_map(net)
    route = build_route(m, ["ab"])
    rf = ()
    if routes:
        rf = (str(tmp_path / "demand.rou.xml"),)
        with open(rf[0], "w") as f:
            f.write(routes)
    w = World(WorldConfig(net, rf, seed=seed, warmup_s=warmup_s, controlled_ego=planner.controls_ego), m.tls_ids,
              continuation=lambda e: continuation(m, e))
    w.start()
    try:
        log = run_rollout(w, m, route, planner, seed, RolloutConfig(seconds=seconds))
    finally:
        w.close()
    return m, route, log


@pytest.fixture(scope="module")
def braking_rollout(nets, tmp_path_factory):
    return _rollout(nets["straight"], FOLLOWER_ROUTES, CruiseThenStop(), 30.0, tmp_path_factory.mktemp("brake"))


def _follower_track(log):
    """(T,) speed and gap (m, box to box along x) of the follower behind the ego."""
    speed, gap = [], []
    for ego, ag in zip(log.ego, log.agents):
        if len(ag) == 0:
            speed.append(np.nan), gap.append(np.nan)
            continue
        ego_rear = ego[0] - 1.127
        speed.append(ag.speed_mps[0])
        gap.append(ego_rear - (ag.xy_m[0, 0] + ag.length_m[0] / 2))
    return np.array(speed), np.array(gap)


def test_follower_brakes_and_stops_behind_a_hard_braking_ego(braking_rollout):
    m, route, log = braking_rollout
    t = np.array(log.times_s) - log.times_s[0]
    speed, gap = _follower_track(log)
    ego_v = np.array([e[3] for e in log.ego])
    brake = t >= CruiseThenStop.t_stop_s
    assert ego_v[-1] < 0.05, "the ego came to a stop"
    before = (t > 10) & ~brake
    assert np.nanmax(gap[before]) < 60, "the follower caught up and followed the ego before it braked"
    assert np.nanmin(speed[before]) > 8.0
    # the follower starts decelerating within 1 s of the ego's brake and ends stopped behind it
    decel = np.diff(speed) / 0.1
    react = np.flatnonzero(decel[brake[1:]] < -1.0)
    assert len(react) and react[0] * 0.1 <= 1.0
    assert speed[-1] < 0.05
    assert 0.5 < gap[-1] < 10.0
    assert np.nanmin(gap) > 0.0
    assert summarize(log, route)["collisions"] == 0


def test_sumo_ego_pose_matches_controller_every_step(braking_rollout):
    _, _, log = braking_rollout
    assert len(log.sumo_pose_error_m) == len(log.ego) - 1 > 200
    assert max(log.sumo_pose_error_m) < 0.01


def test_nan_plan_stops_the_rollout_keeping_what_was_computed(nets, tmp_path):
    _, _, log = _rollout(nets["straight"], None, NaNAfterTwoFrames(), 10.0, tmp_path)
    assert log.error and "NaN" in log.error and "frame 2" in log.error
    assert len(log.frames) == 2 and len(log.ego) == 11  # two frames of 5 steps each survived


def test_same_seed_same_rollout(nets, tmp_path):
    from cosim.cli import main

    outs = []
    for i, seed in enumerate((3, 3, 4)):
        out = str(tmp_path / f"run{i}")
        assert main(["sim", "--net", nets["cross"], "--planner", "idm", "--seconds", "15", "--seed", str(seed),
                     "--warmup", "20", "--out", out, "--quiet"]) == 0
        outs.append(np.load(os.path.join(out, "rollout.npz")))
    a, b, c = outs
    for k in ("ego", "agent_xy", "agent_uid", "agent_speed", "tls"):
        assert np.array_equal(a[k], b[k]), k
    assert not (a["agent_xy"].shape == c["agent_xy"].shape and np.array_equal(a["agent_xy"], c["agent_xy"]))


def test_ego_leaving_the_network_ends_the_rollout_with_a_reason(nets, tmp_path):
    from planners_for_tests import VeerOffRoad

    _, _, log = _rollout(nets["straight"], None, VeerOffRoad(), 30.0, tmp_path)
    assert log.end_reason.startswith("ego left the road network")
    assert log.times_s[-1] - log.times_s[0] < 20.0


def test_world_leaves_no_temporary_files(nets, tmp_path, monkeypatch):
    """The ego's vType file is SUMO's to read at start; it must not outlive the start (one per run piled up)."""
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    m = load_map(nets["straight"])
    w = World(WorldConfig(nets["straight"], (), seed=0, warmup_s=0.0), m.tls_ids)
    w.start()
    try:
        w.insert_ego(("ab",))
        w.step(np.array([5.0, -1.6, 0.0, 0.0]))
    finally:
        w.close()
    assert os.listdir(tmp_path) == []


def test_the_lane_search_radius_changes_no_lane_assignment(nets, monkeypatch):
    """A fact of SUMO the world relies on: moveToXY searches lanes within World.MATCH_RADIUS_M (10 m, not SUMO's
    100 m, for half the call's cost) and the ego's lane (or its leaving the network) is the same either way,
    at sideways offsets on and off the road, on the route's lanes and on lanes it never uses. (Measured: the
    same holds down to 0.5 m here; this guards a SUMO whose mapping comes to depend on the radius.)"""
    from cosim.world import EgoLost

    m = load_map(nets["cross"])
    # sideways sweeps on the route (w_in, then c_e) and across lanes the route never uses (every other edge,
    # halfway along, and its connectors), in the world frame
    sweep = (0.0, 2.0, 4.5, 8.0, 15.0)
    poses = []
    for i in range(0, len(m.lane_ids), 3):
        c = m.lane_centers[i]
        x, y, yaw = c.interpolate(np.array([0.5 * c.length_m]))[0]
        for off in sweep:
            for side in (1.0, -1.0):
                poses.append((x - side * off * np.sin(yaw), y + side * off * np.cos(yaw), yaw))
    lanes = {}
    for radius in (World.MATCH_RADIUS_M, 100.0):
        monkeypatch.setattr(World, "MATCH_RADIUS_M", radius)
        w = World(WorldConfig(nets["cross"], (), seed=0, warmup_s=0.0), m.tls_ids, continuation=lambda e: continuation(m, e))
        seen = []
        try:
            for x, y, yaw in poses:  # each pose from a fresh insertion: off every lane, the ego is soon lost
                w.start()
                w.insert_ego(("w_in", "c_e"))
                try:
                    seen.append(w.step(np.array([x, y, yaw, 5.0])).ego.lane_id)
                except EgoLost:
                    seen.append("lost")
        finally:
            w.close()
        lanes[radius] = seen
    assert lanes[World.MATCH_RADIUS_M] == lanes[100.0]
    assert "" in lanes[100.0] and len(set(lanes[100.0])) >= 8  # off the road, and on many lanes


PEDESTRIAN_ROUTES = """<routes>
  <person id="near" depart="0" departPos="60"><walk edges="ab"/></person>
  <person id="far" depart="0" departPos="700"><walk edges="ab"/></person>
  <person id="late" depart="4" departPos="40"><walk edges="ab"/></person>
</routes>"""


@pytest.mark.parametrize("warmup_s", [0.0, 2.0])
def test_pedestrians_within_the_readout_radius_are_agents(nets, tmp_path, warmup_s):
    """SUMO's persons reach the planner and the log: those there from the start (departed during the
    warm-up or not) and those departing later, but not one beyond the readout radius."""
    from cosim.types import AgentType

    _, _, log = _rollout(nets["straight"], PEDESTRIAN_ROUTES, CruiseThenStop(), 10.0, tmp_path, warmup_s=warmup_s)
    seen = {}  # uid -> (first instant, x positions)
    for k, a in enumerate(log.agents):
        for uid, (x, y), v in zip(a.uid[a.kind == AgentType.PEDESTRIAN], a.xy_m[a.kind == AgentType.PEDESTRIAN],
                                  a.speed_mps[a.kind == AgentType.PEDESTRIAN]):
            seen.setdefault(int(uid), (k, []))[1].append((x, y, v))
    assert len(seen) == 2, seen.keys()  # "far" starts ~700 m away, beyond World.READOUT_RADIUS_M
    (k0, near), (k1, late) = sorted(seen.values(), key=lambda s: s[0])
    assert k0 == 0 and k1 >= (4.0 - warmup_s) * 10 - 1  # "late" appears once it departs (at 4 s)
    for track in (near, late):
        xs = np.array(track)
        assert xs[-1, 0] - xs[0, 0] > 5.0 and np.median(xs[:, 2]) > 0.5  # walking along +x (sidestepping at times)
