"""The two-stage protocol's replay check can fail: it compares the restarted world (every agent,
every traffic light, up to T1) with the recorded stage-1 rollout, not the ego with its own script."""

import copy
import dataclasses
import os

import numpy as np
import pytest

from cosim.evaluation.robustness import RobustnessConfig, replay_difference, two_stage
from cosim.map import load_map
from cosim.rollout_log import RolloutLog
from cosim.session import ScenarioSpec, run_scenario
from cosim.types import AgentStates

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _agents(t: int, n: int) -> AgentStates:
    uid = np.arange(n) + 10
    return AgentStates(uid, np.column_stack([uid * 5.0 + t, np.full(n, 2.0)]), np.full(n, 0.1), np.full(n, 8.0),
                       np.zeros(n), np.full(n, 4.6), np.full(n, 1.8), np.zeros(n, np.int8))


def _log(T: int = 20) -> RolloutLog:
    log = RolloutLog("p", 0, "net", ("a", "b"))
    for t in range(T):
        log.times_s.append(30.0 + 0.1 * t)
        log.ego.append(np.full(11, float(t)))
        log.agents.append(_agents(t, 3 if t < 12 else 4))
        log.tls.append(("GGrr" if t < 8 else "yyrr", "rG"))
    return log


def _with_agents(log: RolloutLog, t: int, **changes) -> RolloutLog:
    out = copy.deepcopy(log)
    out.agents[t] = dataclasses.replace(out.agents[t], **changes)
    return out


def test_identical_world_is_exact():
    assert replay_difference(_log(), copy.deepcopy(_log()), 15) == {"replay_exact": True}


def test_agent_order_within_an_instant_does_not_matter():
    log = _log()
    rep = copy.deepcopy(log)
    rep.agents[5] = rep.agents[5].select(np.array([2, 0, 1]))
    assert replay_difference(log, rep, 15)["replay_exact"]


def test_agent_pose_difference_is_found_at_its_first_instant():
    log = _log()
    a = log.agents[7]
    rep = _with_agents(log, 7, yaw_rad=a.yaw_rad + np.array([0.0, 0.02, 0.0]))
    rep = _with_agents(rep, 9, xy_m=log.agents[9].xy_m + [[0.0, 0.0], [0.3, 0.4], [0.0, 0.0]])
    r = replay_difference(log, rep, 15)
    assert not r["replay_exact"]
    assert r["replay_first_difference"] == "agent pose" and r["replay_first_difference_step"] == 7
    assert r["replay_first_difference_s"] == pytest.approx(30.7)
    assert r["replay_max_agent_position_diff_m"] == pytest.approx(0.5)
    assert r["replay_max_agent_yaw_diff_rad"] == pytest.approx(0.02)
    assert r["replay_max_agent_speed_diff_mps"] == 0.0
    # after T1 (the restart step) anything may differ
    assert replay_difference(log, rep, 6)["replay_exact"]


@pytest.mark.parametrize("field,value", [("speed_mps", [8.0, 8.0, 8.5]), ("length_m", [4.6, 12.0, 4.6]),
                                         ("kind", np.array([0, 1, 0], np.int8))])
def test_every_agent_field_is_compared(field, value):
    log = _log()
    r = replay_difference(log, _with_agents(log, 4, **{field: np.asarray(value)}), 15)
    assert not r["replay_exact"] and r["replay_first_difference_step"] == 4


def test_agent_set_differences():
    log = _log()
    other_uid = _with_agents(log, 3, uid=np.array([10, 11, 99]))
    r = replay_difference(log, other_uid, 15)
    assert not r["replay_exact"] and r["replay_first_difference"] == "agent set"
    assert r["replay_first_difference_step"] == 3
    missing = copy.deepcopy(log)
    missing.agents[11] = missing.agents[11].select(np.array([0, 1]))
    r = replay_difference(log, missing, 15)
    assert r["replay_first_difference"] == "agent set" and r["replay_first_difference_step"] == 11


def test_traffic_light_difference():
    log = _log()
    rep = copy.deepcopy(log)
    rep.tls[8] = ("GGrr", "rG")  # the light changes one step late in the replay
    r = replay_difference(log, rep, 15)
    assert not r["replay_exact"] and r["replay_first_difference"] == "traffic lights"
    assert r["replay_first_difference_step"] == 8 and r["replay_tls_instants_differing"] == 1


def test_ego_time_and_length_differences():
    log = _log()
    rep = copy.deepcopy(log)
    rep.ego[6] = rep.ego[6] + 1e-9
    assert replay_difference(log, rep, 15)["replay_differences"] == {"ego state": 6}
    rep = copy.deepcopy(log)
    rep.times_s[2] += 0.1
    assert replay_difference(log, rep, 15)["replay_differences"] == {"simulation time": 2}
    short = copy.deepcopy(log)
    for f in ("times_s", "ego", "agents", "tls"):
        setattr(short, f, getattr(short, f)[:10])
    r = replay_difference(log, short, 15)
    assert r["replay_differences"] == {"replay ended early": 10}
    assert replay_difference(log, short, 9)["replay_exact"]


# ---- in SUMO: the junction with its demand and its signal program (phases change at 10, 13, 14 s).
# After a 4 s warm-up the ego enters at the same instant whatever the seed, so the replayed ego is
# identical in both restarts: only the world can tell them apart.


@pytest.fixture(scope="module")
def junction_stage1(tmp_path_factory):
    d = str(tmp_path_factory.mktemp("junction_replay"))
    spec = ScenarioSpec(os.path.join(ROOT, "networks/junction.net.xml"), os.path.join(ROOT, "routes/junction.rou.xml"),
                        seconds=12.0, seed=3, warmup_s=4.0)
    m = load_map(spec.net)
    _, _, log = run_scenario(spec, "idm", d, m)
    return spec, m, log, d


CFG = RobustnessConfig(stage2_s=2.0, perturbations=((0.3, 0.0, 0.02, 1.0),))


def test_stage_one_window_has_traffic_and_changing_lights(junction_stage1):
    _, _, log, _ = junction_stage1
    k1 = len(log.ego) - 1 - 20
    assert k1 >= 45 and np.mean([len(a) > 0 for a in log.agents[: k1 + 1]]) > 0.5
    assert len(set(log.tls[: k1 + 1])) > 1  # the replay check covers a light change


def test_same_seed_restart_replays_the_world_exactly(junction_stage1):
    spec, m, log, d = junction_stage1
    r = two_stage(spec, "idm", log, m, d, CFG)
    assert r["t1_s"] == pytest.approx(10.0)
    assert r["replay_exact"] and all(x["replay_exact"] for x in r["restarts"]), r["restarts"]


def test_restart_with_another_seed_is_not_exact(junction_stage1):
    spec, m, log, d = junction_stage1
    r = two_stage(spec, "idm", log, m, d, CFG, restart_seed=spec.seed + 1)
    x = r["restarts"][0]
    assert not r["replay_exact"] and not x["replay_exact"]
    assert 0 <= x["replay_first_difference_step"] <= round(10 * r["t1_s"])
    assert x["replay_first_difference_s"] == pytest.approx(log.times_s[x["replay_first_difference_step"]])
    # the ego replayed its script exactly (what the old ego-only check looked at); the traffic did not
    assert "ego state" not in x["replay_differences"] and "simulation time" not in x["replay_differences"]
    assert x["replay_first_difference"] == "agent set"


def test_restarts_of_generated_traffic_reuse_it_and_replay_exactly(tmp_path, monkeypatch):
    """With generated traffic the restarts take the stage-1 run's files (a second randomTrips fails this test) and
    still replay its world exactly; another seed generates its own traffic (its world differs)."""
    import cosim.traffic as traffic

    spec = ScenarioSpec(os.path.join(ROOT, "networks/junction.net.xml"), None, seconds=12.0, seed=3, warmup_s=4.0)
    m = load_map(spec.net)
    d = str(tmp_path)
    _, _, log = run_scenario(spec, "idm", d, m)
    generate = traffic.generate_traffic
    calls = []

    def counted(*a, **k):
        calls.append(a)
        return generate(*a, **k)

    monkeypatch.setattr(traffic, "generate_traffic", counted)
    r = two_stage(spec, "idm", log, m, d, CFG)
    assert calls == [] and r["replay_exact"] and all(x["replay_exact"] for x in r["restarts"]), r["restarts"]
    other = two_stage(spec, "idm", log, m, d, CFG, restart_seed=spec.seed + 1)  # the files there are seed 3's
    assert len(calls) == 1 and not other["replay_exact"]
