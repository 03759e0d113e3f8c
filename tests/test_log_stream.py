"""A rollout log shipped in deltas (to the recorder's child, to the expert reference's) grows a mirror equal
to it entry for entry: values, dtypes, instants without agents, frames with and without plans."""

import numpy as np

from cosim.log_stream import LogStream, apply_delta
from cosim.rollout_log import FrameRecord, RolloutLog
from cosim.types import AgentStates


def _agents(rng, n: int) -> AgentStates:
    return AgentStates(rng.integers(1, 10**12, n), rng.normal(size=(n, 2)) * 100, rng.uniform(-3, 3, n),
                       rng.uniform(0, 20, n), rng.normal(size=n), rng.uniform(0.3, 18, n), rng.uniform(0.3, 3, n),
                       rng.integers(0, 4, n).astype(np.int8))


def _grow(log: RolloutLog, rng, n_agents: list[int]) -> None:
    for n in n_agents:
        k = len(log.times_s)
        log.times_s.append(0.1 * k)
        log.ego.append(rng.normal(size=11))
        log.agents.append(_agents(rng, n))
        log.tls.append(("rGy" * (k % 3 + 1),))
        log.progress_m.append(float(k) * 1.3)
        log.sumo_pose_error_m.append(abs(rng.normal()))
        if k % 5 == 0:
            plan = rng.normal(size=(12, 3)) if k % 2 else None
            log.frames.append(FrameRecord(k // 5, k // 5 - 1, k, 0.1 * k, k % 3, 1.3 * k, plan, 0.5,
                                          None if plan is None else rng.normal(size=(6, 12, 3))))


def _assert_same(a: RolloutLog, b: RolloutLog) -> None:
    assert (a.planner, a.seed, a.network, a.route_edges) == (b.planner, b.seed, b.network, b.route_edges)
    assert a.times_s == b.times_s and a.progress_m == b.progress_m and a.tls == b.tls
    assert a.sumo_pose_error_m == b.sumo_pose_error_m and a.teleports == b.teleports
    assert len(a.ego) == len(b.ego) and all(np.array_equal(x, y) for x, y in zip(a.ego, b.ego))
    assert len(a.agents) == len(b.agents)
    for x, y in zip(a.agents, b.agents):
        for f in ("uid", "xy_m", "yaw_rad", "speed_mps", "accel_mps2", "length_m", "width_m", "kind"):
            u, v = getattr(x, f), getattr(y, f)
            assert u.dtype == v.dtype and u.shape == v.shape and np.array_equal(u, v), f
    assert len(a.frames) == len(b.frames)
    for x, y in zip(a.frames, b.frames):
        assert x.frame_id == y.frame_id and x.step == y.step and x.command == y.command
        for f in ("plan_poses", "candidates"):
            u, v = getattr(x, f), getattr(y, f)
            assert (u is None and v is None) or np.array_equal(u, v)


def test_deltas_grow_an_equal_mirror():
    rng = np.random.default_rng(3)
    log = RolloutLog(planner="idm", seed=7, network="n.net.xml", route_edges=("a", "b"))
    stream, mirror = LogStream(), None
    for chunk in ([3, 0, 5], [], [1], [0, 0], [30] * 10, [2]):
        _grow(log, rng, chunk)
        log.teleports += 1
        head, d = stream.delta(log)
        assert (head is None) == (mirror is not None)  # the head goes once
        mirror = apply_delta(mirror, head, d)
        _assert_same(log, mirror)
    assert sum(len(a) for a in mirror.agents) == 3 + 5 + 1 + 300 + 2


def test_a_packed_log_unpacks_field_for_field():
    """The expert reference's answer: every field of the log comes back, the ones a stream never ships included."""
    import dataclasses
    import pickle

    from cosim.log_stream import pack_log, unpack_log

    rng = np.random.default_rng(5)
    log = RolloutLog(planner="expert", seed=2, network="n.net.xml", route_edges=("a",), nominal_s=12.0)
    _grow(log, rng, [4, 0, 7, 2] * 3)
    log.teleports, log.sumo_collisions, log.end_reason, log.error = 2, 1, "route completed", "why"
    log.scenario, log.wall_s, log.stage_s = {"type": "cut-in"}, 1.5, {"planner": 0.25}
    back = unpack_log(pickle.loads(pickle.dumps(pack_log(log))))
    _assert_same(log, back)
    simple = [f.name for f in dataclasses.fields(RolloutLog) if f.name not in ("ego", "agents", "frames")]
    for name in simple:
        assert getattr(back, name) == getattr(log, name), name
