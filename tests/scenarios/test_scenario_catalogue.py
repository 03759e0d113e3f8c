"""The hard-scenario catalogue: every type happens as specified in SUMO, the same seed gives the same
scenario, and a net without a place for a type says so in one line with exit code 2."""

import os

import numpy as np
import pytest

from cosim.cli import main
from cosim.evaluation.report import evaluate
from cosim.map import load_map
from cosim.scenarios import CATALOGUE, parse_spec, prepare
from cosim.session import ScenarioSpec, run_scenario
from cosim.types import AgentType

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NET = {n: os.path.join(ROOT, "networks", f"{n}.net.xml") for n in ("junction", "t_junction", "arterial", "highway_merge")}
ROUTES = {n: os.path.join(ROOT, "routes", f"{n}.rou.xml") for n in NET}


def run(net: str, spec: str, planner: str, tmp_path, seconds=30.0, seed=3, routes=True):
    m = load_map(NET[net])
    s = ScenarioSpec(NET[net], ROUTES[net] if routes else None, seconds, seed, 20.0, spec)
    return m, run_scenario(s, planner, str(tmp_path), m)[2]


def events(log, what):
    return [e for e in log.scenario["events"] if e["what"] == what]


def track(log, uid):
    """(T, 3) time, speed, x/y rows of one agent where present."""
    rows = []
    for t, a in zip(log.times_s, log.agents):
        j = np.flatnonzero(a.uid == uid)
        if len(j):
            rows.append((t, a.speed_mps[j[0]], *a.xy_m[j[0]], a.kind[j[0]]))
    return np.array(rows)


def test_the_cli_lists_every_type_one_per_line(capsys):
    assert main(["scenarios"]) == 0
    assert capsys.readouterr().out.split() == list(CATALOGUE)
    assert len(CATALOGUE) >= 8
    assert main(["scenarios", "cut-in"]) == 0
    out = capsys.readouterr().out
    assert "gap_m" in out and "[6, 15]" in out


@pytest.mark.parametrize("name", list(CATALOGUE))
def test_same_seed_same_scenario_other_seed_other_parameters(name):
    m = load_map(NET["arterial"] if name != "dense-merge" else NET["highway_merge"])
    a, b, c = prepare(name, m, 11), prepare(name, m, 11), prepare(name, m, 12)
    assert a.params == b.params and a.placement == b.placement
    assert a.params != c.params
    t = CATALOGUE[name]
    for p in t.params:
        assert p.lo <= a.params[p.name] <= p.hi


def test_parameters_can_be_fixed_and_unknown_ones_are_refused():
    m = load_map(NET["arterial"])
    assert prepare("cut-in:gap_m=7.5", m, 1).params["gap_m"] == 7.5
    with pytest.raises(Exception, match="no parameter 'gap'"):
        parse_spec("cut-in:gap=3")


def test_a_net_without_a_place_gives_one_line_and_exit_2(capsys):
    rc = main(["sim", "--net", NET["junction"], "--scenario", "dense-merge", "--seconds", "5", "--quiet"])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1
    assert "has no place for a dense-merge scenario" in err[0] and "Traceback" not in err[0]


def test_cut_in_ends_in_the_ego_lane_within_the_drawn_gap(tmp_path):
    m, log = run("arterial", "cut-in:gap_m=8,rel_speed_mps=-2", "idm", tmp_path, seconds=25.0)
    done = events(log, "cutter in the ego's lane")
    assert done, log.scenario["events"]
    assert abs(done[0]["gap_m"] - 8.0) <= 2.5
    # the cutter is then really ahead of the ego in the ego's lane (the rollout's own agent record)
    uid = log.scenario["actor_uids"]["scn_cutin"]
    k = int(np.searchsorted(log.times_s, done[0]["time_s"]))
    a = log.agents[k]
    j = int(np.flatnonzero(a.uid == uid)[0])
    d = a.xy_m[j] - np.asarray(log.ego)[k, :2]
    heading = np.asarray(log.ego)[k, 2]
    assert 3.0 < d[0] * np.cos(heading) + d[1] * np.sin(heading) < 25.0
    assert abs(-d[0] * np.sin(heading) + d[1] * np.cos(heading)) < 2.5


def test_hard_braking_lead_decelerates_within_the_range_to_a_stop(tmp_path):
    m, log = run("arterial", "hard-braking-lead:decel_mps2=6.5", "idm", tmp_path, seconds=25.0)
    uid = log.scenario["actor_uids"]["scn_lead"]
    tr = track(log, uid)
    t0 = events(log, "lead brakes")[0]["time_s"]
    t1 = events(log, "lead stopped")[0]["time_s"]
    sel = (tr[:, 0] >= t0) & (tr[:, 0] <= t1 + 0.1 + 1e-6)  # a command acts over the next step
    dv = -np.diff(tr[sel, 1]) / 0.1
    assert len(dv) >= 5 and tr[sel, 1][-1] == 0.0
    assert np.all(dv[:-1] == pytest.approx(6.5, abs=1e-6))  # the last step only reaches 0
    assert 5.0 <= log.scenario["params"]["decel_mps2"] <= 8.0


def test_stalled_vehicle_stays_put_in_the_ego_lane(tmp_path):
    m, log = run("arterial", "stalled-vehicle", "expert", tmp_path, seconds=20.0)
    tr = track(log, log.scenario["actor_uids"]["scn_stalled"])
    assert len(tr) > 50 and np.all(tr[:, 1] == 0.0)
    assert np.ptp(tr[:, 2]) < 1e-6 and np.ptp(tr[:, 3]) < 1e-6


def test_cones_are_static_objects_in_the_observation_and_nc_is_half_when_hit(tmp_path):
    m = load_map(NET["arterial"])
    seen = []
    spec = ScenarioSpec(NET["arterial"], ROUTES["arterial"], 20.0, 4, 20.0, "lane-closure:start_m=40,length_m=40")
    log = run_scenario(spec, "cv", str(tmp_path), m, frame_hooks=(lambda obs, plan: seen.append(obs),))[2]
    cones = len(log.scenario["site"]["cones"])
    kinds = [obs.agents.kind for obs in seen]
    assert max(int((k == AgentType.STATIC).sum()) for k in kinds) == cones
    # constant velocity drives straight into the work zone: a static object, so NC is 0.5, not 0
    s = evaluate(log, m, None)
    nc = np.array(s["closed_loop"]["per_frame"]["raw"]["nc"])
    assert s["at_fault_collisions"] >= 1 and nc.min() == 0.5


def test_jaywalker_crosses_the_ego_route(tmp_path):
    m, log = run("arterial", "jaywalking-pedestrian", "idm", tmp_path, seconds=25.0)
    assert events(log, "pedestrian starts crossing") and events(log, "pedestrian reached the other side")
    peds = np.concatenate([a.uid[a.kind == AgentType.PEDESTRIAN] for a in log.agents])
    tr = track(log, int(peds[0]))
    lat = log.route.centerline.project(tr[:, 2:4])[1]
    assert lat.min() < -2.0 and lat.max() > 2.0  # from one side of the ego's lane to the other
    assert np.all(tr[:, 4] == AgentType.PEDESTRIAN)


def test_red_light_runner_enters_its_junction_on_red(tmp_path):
    m, log = run("junction", "red-light-runner", "idm", tmp_path, seconds=40.0, seed=5)
    enter = events(log, "runner enters the junction")
    assert enter, log.scenario["events"]
    assert enter[0]["runner_light"] in "rR"


def test_red_light_runner_holds_its_drawn_speed_from_its_insertion(tmp_path):
    m, log = run("junction", "red-light-runner:speed_mps=12", "idm", tmp_path, seconds=40.0, seed=5)
    (ins,) = events(log, "runner inserted")
    (enter,) = events(log, "runner enters the junction")
    tr = track(log, log.scenario["actor_uids"]["scn_runner"])
    before = tr[(tr[:, 0] >= ins["time_s"]) & (tr[:, 0] < enter["time_s"])]
    assert len(before) >= 10 and before[0, 0] <= ins["time_s"] + 0.15  # seen from its first step
    assert np.abs(before[:, 1] - 12.0).max() < 1e-6  # the script's speed from the first step, not SUMO's


def lights(log, tls: int, link: int, t0: float, t1: float) -> str:
    """One letter per instant in [t0, t1]: link `link` of light `tls`."""
    return "".join(st[tls][link] for t, st in zip(log.times_s, log.tls) if t0 - 1e-9 <= t <= t1 + 1e-9)


def test_red_light_runner_meets_an_ego_green_that_lasts(tmp_path):
    # seed 3001 on junction: the ego turns left, whose protected phase lasts 10 s; the green must hold 20 s
    m, log = run("junction", "red-light-runner", "expert", tmp_path, seconds=35.0, seed=3001, routes=True)
    site, (sw,) = log.scenario["site"], events(log, "ego's light switched to green")
    seen = lights(log, site["tls"], site["link"], sw["time_s"] + 0.2, sw["time_s"] + 19.8)
    assert set(seen) <= set("Gg") and len(seen) >= 190, seen
    assert set(lights(log, site["tls"], site["runner_link"], sw["time_s"] + 0.2, sw["time_s"] + 19.8)) == {"r"}


def test_unprotected_left_platoon_then_a_gap(tmp_path):
    m, log = run("t_junction", "unprotected-left:headway_s=2.5,n_vehicles=5", "expert", tmp_path, seconds=40.0)
    site = log.scenario["site"]
    stream = [v for k, v in log.scenario["actor_uids"].items() if k.startswith("scn_stream")]
    assert len(stream) == 5  # the drawn platoon, then no more
    # the oncoming vehicles really drive past the ego's turn: seen near it, moving, 2.5 s apart
    seen = [tr for u in stream if len(tr := track(log, u))]
    assert len(seen) >= 3 and sum(1 for tr in seen if tr[:, 1].max() > 5.0) >= 3
    passing = sorted(tr[np.argmax(tr[:, 2] > -30.0), 0] for tr in seen if (tr[:, 2] > -30.0).any())  # x = -30 m
    assert len(passing) == 5 and (passing[-1] - passing[0]) / 4 == pytest.approx(2.5, abs=0.3)  # mean headway
    assert site["approach"] != log.route.edge_ids[0] and site["tls"] == -1  # a priority junction: no light


def test_signalised_unprotected_left_is_a_long_permissive_green(tmp_path):
    m, log = run("junction", "unprotected-left", "expert", tmp_path, seconds=60.0, seed=3000)
    site, (sw,) = log.scenario["site"], events(log, "ego's light switched to green")
    # the ego's turn yields ('g') while the oncoming stream has its green, for the whole hold (the program's
    # own permissive phase and clearance last 25 s)
    seen = lights(log, site["tls"], site["link"], sw["time_s"] + 0.2, sw["time_s"] + 29.8)
    assert set(seen) == {"g"} and len(seen) >= 290, seen
    assert set(lights(log, site["tls"], site["stream_link"], sw["time_s"] + 0.2, sw["time_s"] + 29.8)) <= set("Gg")


def test_dense_merge_feeds_the_target_lane_at_the_drawn_headway(tmp_path):
    m, log = run("highway_merge", "dense-merge:headway_s=1.5", "expert", tmp_path, seconds=35.0)
    assert log.scenario["site"]["ending_lane"] == "hw_accel_0"
    stream = [v for k, v in log.scenario["actor_uids"].items() if k.startswith("scn_stream")]
    first = sorted(track(log, u)[0, 0] for u in stream if len(track(log, u)))
    assert len(stream) >= 5  # those inside the ego's 120 m readout
    assert np.median(np.diff(first)) == pytest.approx(1.5, abs=0.15)


def test_a_light_switch_no_phase_allows_is_noted_and_changes_nothing(tmp_path):
    # a scenario's log says "switched" when it asks; where no phase of the program qualifies the world must
    # say so in the same log, and leave the light to its program
    from cosim.map.route import build_route, continuation
    from cosim.scenarios.base import Script, SwitchLight
    from cosim.traffic import pick_ego_route
    from cosim.world import World, WorldConfig

    net = os.path.join(ROOT, "networks", "junction.net.xml")
    m = load_map(net)
    edges = pick_ego_route(m, 0, 300.0)

    class AskOnce(Script):
        def step(self, view):
            if self.triggered_at_s is None:
                self.triggered_at_s = view.time_s
                return [SwitchLight(0, 0, "u", hold_s=30.0)]  # no phase shows 'u' (red-yellow) on link 0
            return []

    def states(script):
        w = World(WorldConfig(net, (), seed=0, warmup_s=0.0, controlled_ego=False), m.tls_ids,
                  continuation=lambda e: continuation(m, e))
        w.script = script
        w.start()
        try:
            w.insert_ego(edges)
            return [w.step().tls_states[0] for _ in range(50)]
        finally:
            w.close()

    script = AskOnce(m, build_route(m, list(edges)), {}, {})
    seen = states(script)
    assert [e["what"] for e in script.events] == ["light not switched: no phase of its program qualifies"]
    assert script.events[0]["wanted"] == "u" and script.events[0]["tls"] == m.tls_ids[0]
    assert seen == states(Script(m, build_route(m, list(edges)), {}, {}))  # the program runs as without the ask
