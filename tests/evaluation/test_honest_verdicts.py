"""The rollout-level verdict rules (docs/scoring.md): the human filter forgives only what the expert
itself failed at the same route progress, closed-loop NC is never forgiven, a failed run is judged
over its whole nominal duration, and the per-frame EPDMS is NAVSIM's formula.

Rollouts here are hand-made RolloutLogs on the 1-lane straight test net (no SUMO is stepped)."""

import numpy as np
import pytest

from cosim.control import make_states
from cosim.evaluation.frames import score_frames
from cosim.evaluation.report import evaluate, format_table
from cosim.map import load_map
from cosim.map.route import build_route
from cosim.rollout_log import FrameRecord, RolloutLog
from cosim.types import AgentStates

DT = 0.1
SPEED = 10.0
NO_AGENTS = AgentStates(np.zeros(0, int), np.zeros((0, 2)), *(np.zeros(0) for _ in range(5)), np.zeros(0, int))


@pytest.fixture(scope="module")
def road(nets):
    m = load_map(nets["straight"])
    route = build_route(m, ["ab"])
    y0 = float(route.centerline.points[0, 1])
    return m, route, y0


def _wall(x_m: float) -> AgentStates:
    """A parked car across the lane at x_m."""
    return AgentStates(np.array([7]), np.array([[x_m, 0.0]]), np.array([0.0]), np.zeros(1), np.zeros(1),
                       np.array([4.5]), np.array([1.8]), np.array([0]))


def make_log(road, planner: str, seconds: float, *, detour=None, agents=None, end_reason="time limit reached",
             nominal_s=None, x0=20.0) -> RolloutLog:
    """A constant-speed drive along the lane; detour = (x_start, length, offset_m) bends the path
    sideways (a smooth bump), agents(x) the agents at each instant (default none)."""
    m, route, y0 = road
    n = int(round(seconds / DT)) + 1
    x = x0 + SPEED * DT * np.arange(n)
    y = np.full(n, y0)
    if detour is not None:
        xs, length, off = detour
        u = np.clip((x - xs) / length, 0, 1)
        y = y0 + off * np.sin(np.pi * u) ** 2
    yaw = np.arctan2(np.gradient(y), np.gradient(x))
    states = make_states(x, y, yaw, SPEED)
    log = RolloutLog(planner, 0, m.path, route.edge_ids, nominal_s=seconds if nominal_s is None else nominal_s)
    log.route = route
    for k in range(n):
        log.times_s.append(k * DT)
        log.ego.append(states[k])
        log.agents.append(agents(k) if agents else NO_AGENTS)
        log.tls.append(())
        log.progress_m.append(float(route.centerline.project(states[k, :2])[0]))
    for k in range(0, n, 5):
        fut = states[np.minimum(k + 5 * np.arange(1, 9), n - 1), :3]
        log.frames.append(FrameRecord(k // 5, k // 5 - 1, k, k * DT, 1, log.progress_m[k],
                                      None if planner == "expert" else fut, 0.5, None))
    log.end_reason = end_reason
    return log


def test_a_failure_the_expert_shared_at_that_place_is_forgiven(road):
    m = road[0]
    ego = make_log(road, "p", 20.0, detour=(80.0, 40.0, 6.0))  # leaves the lane, off the road
    shared = make_log(road, "expert", 20.0, detour=(80.0, 40.0, 6.0))
    fr = score_frames(ego, m, shared)
    raw, filt = fr["closed_loop"]["raw"]["dac"], fr["closed_loop"]["dac"]
    assert (raw == 0).sum() >= 3, "the detour must leave the drivable area"
    assert np.all(filt == 1.0)
    assert fr["closed_loop"]["forgiven"]["dac"] == (raw == 0).sum()


def test_a_failure_only_the_ego_had_is_not_forgiven(road):
    m = road[0]
    ego = make_log(road, "p", 20.0, detour=(80.0, 40.0, 6.0))
    clean = make_log(road, "expert", 20.0)
    fr = score_frames(ego, m, clean)
    for view in ("closed_loop", "pseudo_sim"):
        np.testing.assert_array_equal(fr[view]["dac"], fr[view]["raw"]["dac"])
        assert fr[view]["forgiven"]["dac"] == 0
    assert (fr["closed_loop"]["dac"] == 0).sum() >= 3
    # the frames before the detour are clean either way: the filter does not hurt them either
    assert fr["closed_loop"]["dac"][0] == 1.0


def test_the_rebased_human_inherits_the_ego_state_and_is_only_an_option(road):
    """Rebased onto an ego that is already off the road, the expert's future is off the road too and
    forgives everything: the reason the default human is the expert's own rollout."""
    m = road[0]
    ego = make_log(road, "p", 20.0, detour=(30.0, 150.0, 6.0))  # off the road for a long stretch
    clean = make_log(road, "expert", 20.0)
    own = score_frames(ego, m, clean)
    rebased = score_frames(ego, m, clean, human="rebased")
    assert own["closed_loop"]["forgiven"]["dac"] == 0
    assert rebased["closed_loop"]["forgiven"]["dac"] > 0
    assert rebased["human_mode"] == "rebased" and own["human_mode"] == "expert"


def test_closed_loop_nc_is_never_forgiven_and_the_collision_is_in_the_headline(road):
    m = road[0]
    # the ego and the expert both drive into it at 10 m/s; it is there from 5 s on (the collision's window is not the
    # rollout's first: the at-fault ids are read from the right one)
    wall = lambda k: _wall(120.0) if k >= 50 else NO_AGENTS  # noqa: E731
    ego = make_log(road, "p", 20.0, agents=wall)
    expert = make_log(road, "expert", 20.0, agents=wall)
    s = evaluate(ego, m, expert)
    cl = s["closed_loop"]["per_frame"]
    assert min(cl["raw"]["nc"]) == 0.0
    assert s["nc"] < 1.0 and s["at_fault_collisions"] == 1 and s["scenario"]["at_fault_agents"] == [7]
    assert s["human_filter"]["forgiven_frames"]["closed_loop"]["nc"] == 0
    # the pseudo-simulation view keeps NAVSIM's rule: the expert hit it too, so it is forgiven there
    assert s["human_filter"]["forgiven_frames"]["pseudo_sim"]["nc"] > 0
    text = format_table(s)
    assert "at-fault collisions 1" in text.splitlines()[0] and "forgiven" in text


def test_a_failed_run_is_judged_over_its_whole_nominal_duration(road):
    m = road[0]
    short = make_log(road, "p", 10.0, end_reason="ego left the road network", nominal_s=30.0)
    s = evaluate(short, m, None)
    f = s["frames"]
    # nominal frames: t = 0, 0.5, ..., 26 s (a 4 s window must fit in 30 s) = 53
    assert f["nominal"] == 53 and f["scored"] == 13 and f["failed"] == 40
    pf = s["closed_loop"]["per_frame"]
    assert pf["epdms"][-40:] == [0.0] * 40 and all(e > 0.9 for e in pf["epdms"][:13])
    assert s["epdms"] == pytest.approx(np.mean(pf["epdms"]))
    assert s["epdms"] < 0.25 and s["failed_run"] and s["nuplan"]["cls"] == 0.0
    assert "40 of 53 frames failed" in format_table(s).splitlines()[0]


def test_a_completed_route_has_no_failed_frames_and_a_run_dead_at_once_is_still_scored(road):
    m = road[0]
    done = make_log(road, "p", 10.0, end_reason="route completed", nominal_s=30.0)
    s = evaluate(done, m, None)
    assert s["frames"]["failed"] == 0 and s["frames"]["scored"] == 13 and s["epdms"] > 0.9
    dead = make_log(road, "p", 2.0, end_reason="planner error", nominal_s=30.0)
    s = evaluate(dead, m, None)
    assert s["epdms"] == 0.0 and s["frames"]["failed"] == s["frames"]["nominal"] == 53


def test_per_frame_epdms_is_navsims_formula(road):
    """EPDMS = NC·DAC·DDC·TLC·(5 EP + 5 TTC + 2 LK + 2 HC + 2 EC) / 16 (EC dropped, /14, without a
    previous frame), recomputed here from the per-frame subscores (navsim-metrics §5.9)."""
    m = road[0]
    ego = make_log(road, "p", 20.0, detour=(60.0, 30.0, 2.5), agents=lambda k: _wall(210.0))
    s = evaluate(ego, m, make_log(road, "expert", 20.0))
    pf = s["closed_loop"]["per_frame"]
    sub = {k: np.array(pf[k], float) for k in ("nc", "dac", "ddc", "tlc", "ep", "ttc", "lk", "hc", "ec", "epdms")}
    assert len({tuple(np.round(sub[k], 3)) for k in ("ep", "ttc", "lk", "hc")}) == 4, "the case must separate the weights"
    ec = np.nan_to_num(sub["ec"])
    has_ec = np.isfinite(sub["ec"])
    weighted = 5 * sub["ep"] + 5 * sub["ttc"] + 2 * sub["lk"] + 2 * sub["hc"] + 2 * ec * has_ec
    want = sub["nc"] * sub["dac"] * sub["ddc"] * sub["tlc"] * weighted / np.where(has_ec, 16.0, 14.0)
    np.testing.assert_allclose(sub["epdms"], want, atol=2e-6)  # per-frame values are stored to 6 decimals


def test_plans_at_their_own_spacing_and_length_are_scored_as_planned(road):
    """A planner may return plans at any dt_s and of varying length (>= 4 s): pseudo-simulation tracks
    each at its own spacing (the same path at 0.25 s scores as at 0.5 s)."""
    m = road[0]
    base = make_log(road, "p", 20.0)
    fine = make_log(road, "p", 20.0)
    ego = np.asarray(fine.ego)
    for i, f in enumerate(fine.frames):
        n = 17 if i % 2 else 20  # 4.25 s or 5 s of plan, alternating
        t = f.step + 2.5 * np.arange(1, n + 1)  # instants (0.1 s steps) of a 0.25 s spacing
        poses = np.stack([np.interp(t, np.arange(len(ego)), ego[:, c]) for c in range(3)], 1)
        fine.frames[i] = FrameRecord(f.frame_id, f.prev_frame_id, f.step, f.time_s, f.command, f.progress_m,
                                     poses, 0.25, None)
    a, b = evaluate(base, m, None), evaluate(fine, m, None)
    np.testing.assert_allclose(b["pseudo_sim"]["per_frame"]["epdms"], a["pseudo_sim"]["per_frame"]["epdms"], atol=0.02)
    np.testing.assert_allclose(b["pseudo_sim"]["per_frame"]["ep"], a["pseudo_sim"]["per_frame"]["ep"], atol=0.02)
