"""Regenerate the NAVSIM scorer reference vectors in this folder (see README.md here).

Usage (with a scratch Python that has numpy, scipy, shapely and pandas; never the project venv):

    /tmp/navsim-venv/bin/python tests/scoring/vectors/generate_navsim_scorer_vectors.py \
        --navsim-v22 NAVSIM_MAIN_TREE --navsim-v11 NAVSIM_V1_1_TREE --nuplan NUPLAN_DEVKIT_TREE

Each tree is an unmodified checkout (``git archive``) of the repository; the script only imports
from them. No NAVSIM or nuPlan code is part of this project.

The script has two roles:

* **builder** (default): defines the hand-made scenes and the ego trajectories, runs a NAVSIM
  worker once per NAVSIM version in a subprocess, and writes ``navsim_scorer_states.npz`` (the
  41×11 states), ``navsim_scorer_trajectories.json`` (where each came from),
  ``navsim_scorer_cases.json`` and ``navsim_scorer_ec.json``.
* **worker** (``--worker v2.2|v1.1``): imports NAVSIM's real ``PDMScorer`` (and, for v2.2,
  ``SceneAggregator`` / ``ego_is_comfortable``), builds NAVSIM's own input objects (nuPlan
  ``Agent`` / ``StaticObject`` tracks, ``PDMObservation``, ``PDMDrivableMap.from_simulation`` on a
  stub map API, ``PDMPath``, ``InterpolatedTrajectory`` of ``EgoState`` history) and scores.

Trajectories: the NAVSIM-tracked states of ``tests/control/vectors/navsim_tracker.json`` (copied)
plus a few plans tracked here with the project's own tracker (``cosim.control``, numpy only).
"""

from __future__ import annotations

import argparse
import importlib.abc
import importlib.machinery
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[2]
T_OBS = 51  # NAVSIM v1.1 observes 5 s (51 frames); v2.2 gets the first 41
N = 41
DT = 0.1

# Rotated road frame of the tracker vectors: origin and heading of their initial rear axle.
O_X, O_Y, O_H = 312.5, -48.25, 0.35

TYPE_NAMES = ("vehicle", "pedestrian", "bicycle", "traffic_cone", "barrier", "czone_sign", "generic_object")


# =============================================================================== builder: geometry
def frame_fn(ox: float, oy: float, oh: float):
    c, s = math.cos(oh), math.sin(oh)

    def w(sv: float, lv: float) -> list[float]:
        # scene geometry is rounded to 1e-9 m (short JSON; these rounded values are the inputs)
        return [round(ox + sv * c - lv * s, 9), round(oy + sv * s + lv * c, 9)]

    return w, oh


W_ROT, H_ROT = frame_fn(O_X, O_Y, O_H)
W_ORG, H_ORG = frame_fn(0.0, 0.0, 0.0)


def rect(w, s0: float, s1: float, l0: float, l1: float) -> list[list[float]]:
    return [w(s0, l0), w(s1, l0), w(s1, l1), w(s0, l1)]


def line(w, s0: float, s1: float, lv: float, n: int = 2) -> list[list[float]]:
    return [w(float(s), lv) for s in np.linspace(s0, s1, n)]


def track(w, h0: float, fn, n_frames: int = T_OBS) -> list:
    """fn(t) -> (s, l, relative heading, speed) or None, in the local road frame."""
    out = []
    for k in range(n_frames):
        v = fn(round(k * DT, 10))
        if v is None:
            out.append(None)
            continue
        s, lv, dh, sp = v
        x, y = w(s, lv)
        out.append([x, y, round(math.atan2(math.sin(h0 + dh), math.cos(h0 + dh)), 9), round(float(sp), 9)])
    return out


def agent(aid: str, typ: str, length: float, width: float, frames: list) -> dict:
    assert typ in TYPE_NAMES
    return {"id": aid, "type": typ, "length": length, "width": width, "frames": frames}


# A map spec (NAVSIM's layers) -> worker stubs and the score-plan "map" section.
def map_spec(roadblocks, connectors=(), intersections=(), carparks=(), route=(), centerline=()):
    return {
        "roadblocks": [{"id": i, "points": p, "lanes": [{"id": a, "points": b} for a, b in lanes]} for i, p, lanes in roadblocks],
        "roadblock_connectors": [{"id": i, "connectors": [{"id": a, "points": b} for a, b in cs]} for i, cs in connectors],
        "intersections": [{"id": i, "points": p} for i, p in intersections],
        "carparks": [{"id": i, "points": p} for i, p in carparks],
        "route_lane_ids": list(route),
        "centerline": list(centerline),
    }


def score_plan_map(spec: dict) -> dict:
    polys = []
    for rb in spec["roadblocks"]:
        polys.append({"id": rb["id"], "type": "ROADBLOCK", "points": rb["points"]})
        polys += [{"id": ln["id"], "type": "LANE", "points": ln["points"]} for ln in rb["lanes"]]
    for rc in spec["roadblock_connectors"]:
        polys += [{"id": c["id"], "type": "LANE_CONNECTOR", "points": c["points"]} for c in rc["connectors"]]
    polys += [{"id": p["id"], "type": "INTERSECTION", "points": p["points"]} for p in spec["intersections"]]
    polys += [{"id": p["id"], "type": "CARPARK_AREA", "points": p["points"]} for p in spec["carparks"]]
    return {"polygons": polys, "route_lane_ids": spec["route_lane_ids"], "centerline": spec["centerline"]}


S0, S1 = -60.0, 160.0


def two_way_road(w=W_ROT, carpark=False, shoulder=1.0, centerline=None) -> dict:
    """Eastbound roadblock RB_E (lanes E_0 at l = 0 (ego) and E_1 to its right, both on route),
    westbound roadblock RB_W (lane W_0 to the left, off route); centerline l = 0. The roadblocks
    extend ``shoulder`` metres past the outer lane edges."""
    rbs = [
        ("RB_E", rect(w, S0, S1, -5.25 - shoulder, 1.75), [("E_0", rect(w, S0, S1, -1.75, 1.75)), ("E_1", rect(w, S0, S1, -5.25, -1.75))]),
        ("RB_W", rect(w, S0, S1, 1.75, 5.25 + shoulder), [("W_0", rect(w, S0, S1, 1.75, 5.25))]),
    ]
    cps = [("P_0", rect(w, 0.0, 80.0, -12.0, -5.25 - shoulder))] if carpark else []
    return map_spec(rbs, carparks=cps, route=("E_0", "E_1"), centerline=centerline or line(w, S0, S1, 0.0))


def straddle_road(w=W_ROT) -> dict:
    """One roadblock with two same-direction lanes meeting at l = 0.3 m, 0.3 m left of the ego's
    path: the ego (box centre in S_R) is always in MULTIPLE_LANES."""
    rbs = [("RB_S", rect(w, S0, S1, -4.5, 4.5), [("S_R", rect(w, S0, S1, -3.5, 0.3)), ("S_L", rect(w, S0, S1, 0.3, 3.5))])]
    return map_spec(rbs, route=("S_R", "S_L"), centerline=line(w, S0, S1, 0.0))


def wrong_way_road(w=W_ROT, shoulder=1.0) -> dict:
    """The ego starts in the westbound (off-route) lane W_0; the route lane E_0 is to its right."""
    rbs = [
        ("RB_E", rect(w, S0, S1, -5.25 - shoulder, -1.75), [("E_0", rect(w, S0, S1, -5.25, -1.75))]),
        ("RB_W", rect(w, S0, S1, -1.75, 5.25 + shoulder), [("W_0", rect(w, S0, S1, -1.75, 1.75)), ("W_1", rect(w, S0, S1, 1.75, 5.25))]),
    ]
    return map_spec(rbs, route=("E_0",), centerline=line(w, S0, S1, -3.5))


def junction_road(j0: float, j1: float, w=W_ROT, west_connector=True, shoulder=1.0) -> dict:
    """Two-way road with an intersection J at s in [j0, j1]: connectors C_E0, C_E1 (on route) and
    optionally C_W0 (westbound, off route); exit lanes X_0, X_1 (on route) and W_1 (off route)."""
    sh = shoulder
    rbs = [
        ("RB_E0", rect(w, S0, j0, -5.25 - sh, 1.75), [("E_0", rect(w, S0, j0, -1.75, 1.75)), ("E_1", rect(w, S0, j0, -5.25, -1.75))]),
        ("RB_W0", rect(w, S0, j0, 1.75, 5.25 + sh), [("W_0", rect(w, S0, j0, 1.75, 5.25))]),
        ("RB_E1", rect(w, j1, S1, -5.25 - sh, 1.75), [("X_0", rect(w, j1, S1, -1.75, 1.75)), ("X_1", rect(w, j1, S1, -5.25, -1.75))]),
        ("RB_W1", rect(w, j1, S1, 1.75, 5.25 + sh), [("W_1", rect(w, j1, S1, 1.75, 5.25))]),
    ]
    rcs = [("RC_E", [("C_E0", rect(w, j0, j1, -1.75, 1.75)), ("C_E1", rect(w, j0, j1, -5.25, -1.75))])]
    if west_connector:
        rcs.append(("RC_W", [("C_W0", rect(w, j0, j1, 1.75, 5.25))]))
    return map_spec(
        rbs,
        connectors=rcs,
        intersections=[("J", rect(w, j0, j1, -5.25 - sh, 5.25 + sh))],
        route=("E_0", "E_1", "C_E0", "C_E1", "X_0", "X_1"),
        centerline=line(w, S0, S1, 0.0),
    )


def curve_road() -> dict:
    """A left curve of radius 30 m (lanes K_0 at r in [28.25, 31.75] on route, K_1 outside it)."""
    r, hc = 30.0, 2.9
    cx, cy = O_X - r * math.sin(hc), O_Y + r * math.cos(hc)
    phi = np.linspace(-0.6, 1.8, 33)

    def arc(rad):
        return [[round(cx + rad * math.sin(hc + p), 9), round(cy - rad * math.cos(hc + p), 9)] for p in phi]

    def ring(r0, r1):
        return arc(r0) + arc(r1)[::-1]

    rbs = [("RB_K", ring(28.25, 35.25), [("K_0", ring(28.25, 31.75)), ("K_1", ring(31.75, 35.25))])]
    return map_spec(rbs, route=("K_0", "K_1"), centerline=arc(30.0))


# ============================================================================ builder: trajectories
def load_tracker_vectors() -> dict:
    d = json.loads((REPO / "tests/control/vectors/navsim_tracker.json").read_text())
    out = {}
    for c in d["cases"]:
        out[c["name"]] = {
            "source": "navsim_tracker.json (NAVSIM PDMSimulator, " + d["navsim_commit"][:7] + ")",
            "initial_state": c["initial_state"],
            "plan_dt": 0.5,
            "plan_poses": c["plan_poses_0p5s"],
            "states": c["tracked_states"],
        }
    return out


def project_tracked() -> dict:
    """Extra plans tracked with the project's tracker (cosim.control)."""
    sys.path.insert(0, str(REPO))
    from cosim.control import make_state, plan_to_reference, simulate

    t_plan = 0.5 * np.arange(1, 9)
    out = {}

    def add(name, x0, y0, h0, v0, a0, poses, note):
        ego = make_state(x0, y0, h0, v0, a0)
        ref = plan_to_reference(ego, np.asarray(poses, float), 0.5, 4.0, 0.1)
        st = simulate(ref[None], ego, 0.1)[0]
        out[name] = {
            "source": "project tracker (cosim.control.simulate): " + note,
            "initial_state": ego.tolist(),
            "plan_dt": 0.5,
            "plan_poses": np.asarray(poses, float).tolist(),
            "states": st.tolist(),
        }

    c, s = math.cos(O_H), math.sin(O_H)

    def along(s_arr, l_arr, dh_arr, ds0=0.0):
        return [[O_X + (ds0 + a) * c - b * s, O_Y + (ds0 + a) * s + b * c, O_H + d] for a, b, d in zip(s_arr, l_arr, dh_arr)]

    def lane_change(v, width, dur, t):
        u = np.clip(t / dur, 0.0, 1.0)
        lat = width * (1 - np.cos(np.pi * u)) / 2
        dlat = np.where(t < dur, width * np.pi / (2 * dur) * np.sin(np.pi * u), 0.0)
        return lat, np.arctan(dlat / v)

    lat, dh = lane_change(10.0, -3.5, 2.0, t_plan)
    add("lane_change_aggressive_right", O_X, O_Y, O_H, 10.0, 0.0, along(10 * t_plan, lat, dh),
        "3.5 m to the right in 2 s at 10 m/s")
    add("straight_3mps", O_X, O_Y, O_H, 3.0, 0.0, along(3 * t_plan, 0 * t_plan, 0 * t_plan), "straight at 3 m/s")
    hc = 2.9
    add("straight_heading_2p9_8mps", O_X, O_Y, hc, 8.0, 0.5,
        [[O_X + 8 * t * math.cos(hc), O_Y + 8 * t * math.sin(hc), hc] for t in t_plan], "straight at 8 m/s, heading 2.9")

    # previous frames (0.5 s / 0.4 s earlier) for EC
    for dt_prev, tag in ((0.5, ""), (0.4, "_0p4")):
        x0, y0 = O_X - 10 * dt_prev * c, O_Y - 10 * dt_prev * s
        add("prev_straight_10mps" + tag, x0, y0, O_H, 10.0, 0.3,
            along(10 * t_plan, 0 * t_plan, 0 * t_plan, -10 * dt_prev), f"straight at 10 m/s, {dt_prev} s earlier")
    # previous frame of lane_change_left: the same manoeuvre (3.5 m left in 3 s) starting 0.5 s later
    lat, dh = lane_change(10.0, 3.5, 3.0, np.maximum(t_plan - 0.5, 0.0))
    add("prev_lane_change_left", O_X - 5 * c, O_Y - 5 * s, O_H, 10.0, 0.0, along(10 * t_plan, lat, dh, -5.0),
        "0.5 s earlier, the 3 s lane change to the left starting 0.5 s into the plan")
    # previous frame of the curve: 0.5 s (4 m) earlier on the same circle
    r = 30.0
    ccx, ccy = O_X - r * math.sin(hc), O_Y + r * math.cos(hc)
    p0 = -8.0 * 0.5 / r
    pts = [[ccx + r * math.sin(hc + p0 + 8 * t / r), ccy - r * math.cos(hc + p0 + 8 * t / r),
            math.atan2(math.sin(hc + p0 + 8 * t / r), math.cos(hc + p0 + 8 * t / r))] for t in t_plan]
    add("prev_curve_r30_8mps", ccx + r * math.sin(hc + p0), ccy - r * math.cos(hc + p0), hc + p0, 8.0, 0.5, pts,
        "0.5 s earlier on the same 30 m circle")
    # previous frame for the braking plan: braking at 3 m/s^2 already, 0.5 s earlier from 11.5 m/s
    a, v = -3.0, 11.5
    tt = np.minimum(t_plan, -v / a)
    sb = v * tt + 0.5 * a * tt**2
    d0 = 11.5 * 0.5 - 1.5 * 0.25
    add("prev_brake_to_stop", O_X - d0 * c, O_Y - d0 * s, O_H, 11.5, -3.0, along(sb, 0 * sb, 0 * sb, -d0),
        "0.5 s earlier, braking at 3 m/s^2 from 11.5 m/s")
    return out


# Constructed kinematic states (not tracked): straight motion along the rotated road with chosen
# speed / acceleration / heading columns, to put a signal a few per cent either side of a NAVSIM
# threshold. Rounded to 1e-9 (the rounded arrays are the inputs of both scorers).
TIME = DT * np.arange(N)


def straight_states(v: float, a: float = 0.0, l0: float = 0.0, s0: float = 0.0) -> np.ndarray:
    """(41, 11) rear-axle states: s(t) = s0 + v t + a t^2 / 2 along heading O_H at lateral l0."""
    sv = s0 + v * TIME + 0.5 * a * TIME**2
    st = np.zeros((N, 11))
    c, s = math.cos(O_H), math.sin(O_H)
    st[:, 0] = O_X + sv * c - l0 * s
    st[:, 1] = O_Y + sv * s + l0 * c
    st[:, 2] = O_H
    st[:, 3] = v + a * TIME
    st[:, 5] = a
    return st


def wrap(h):
    return np.arctan2(np.sin(h), np.cos(h))


def _sg_peaks():
    """NAVSIM's comfort / EC signal chains (scipy savgol_filter, as pdm_comfort_metrics calls it),
    used only to tune the amplitude of the sinusoid probes; the reference numbers come from NAVSIM."""
    from scipy.signal import savgol_filter

    def acc_v2(x):  # v2 lon acc (window 8)
        return np.round(savgol_filter(x, 8, 2), 8)

    def lon_jerk_v2(x):  # smoothed (8), then derivative window 15
        return np.round(savgol_filter(acc_v2(x), 15, 2, deriv=1, delta=0.1), 8)

    def jerk_v1(x):  # smoothed (8), then derivative window n (v1.1)
        return np.round(savgol_filter(np.round(savgol_filter(x, 8, 2), 8), len(x), 2, deriv=1, delta=0.1), 8)

    def yaw_rate(h):
        return np.round(savgol_filter(h, 5, 2, deriv=1, delta=0.1), 8)

    def yaw_acc(h, poly):
        return np.round(savgol_filter(h, 5, poly, deriv=2, delta=0.1), 8)

    return acc_v2, lon_jerk_v2, jerk_v1, yaw_rate, yaw_acc


def constructed() -> dict:
    out = {}

    def add(name, st, note):
        st = np.round(st, 9)
        st[:, 2] = np.round(wrap(st[:, 2]), 9)
        out[name] = {"source": "constructed: " + note, "initial_state": st[0].tolist(), "plan_dt": 0.5,
                     "plan_poses": st[5::5, :3].tolist(), "states": st.tolist()}

    # constant speeds around the NC (0.05), TTC (0.005), EP (5 m in 4 s), DDC (2 m, 6 m per 1.1 s) thresholds
    for v in (0.048, 0.052, 0.0048, 0.0052, 1.225, 1.275, 1.75, 1.9, 5.3, 5.6):
        add(f"const_{v:g}mps".replace(".", "p"), straight_states(v), f"constant {v} m/s")
    # DAC: the right corners 5 cm inside / outside the road edge at l = -5.25
    for tag, l0 in (("in", -5.25 + 1.1485 + 0.05), ("out", -5.25 + 1.1485 - 0.05)):
        add(f"edge_5cm_{tag}", straight_states(10.0, l0=l0), f"10 m/s at l = {l0:.4f} (right corners 5 cm {tag}side)")

    # 2.5e-10 m inside a polygon edge (heading 0 at the origin, so the offsets are exact): NAVSIM's
    # shapely predicates are exact; see README (known mismatch: the project's 1e-9 m boundary band)
    for tag, y in (("centre", -1.75 - 2.5e-10), ("corner", -5.25 + 1.1485 + 2.5e-10)):
        st = np.zeros((N, 11))
        st[:, 0], st[:, 1], st[:, 3] = 3.0 * TIME, y, 3.0
        out[f"tol_{tag}_2p5e-10"] = {"source": f"constructed: 3 m/s along y = {y!r} at heading 0 (the {tag} 2.5e-10 m "
                                     "inside a polygon edge)", "initial_state": st[0].tolist(), "plan_dt": 0.5,
                                     "plan_poses": st[5::5, :3].tolist(), "states": st.tolist()}

    # comfort probes: per check, a value 1-2 % inside / outside its bound (exact for constant and
    # linear signals); two signals combined per probe where the checks do not interact
    acc_v2, lon_jerk_v2, jerk_v1, yaw_rate, yaw_acc = _sg_peaks()
    for tag, k in (("pass", -1), ("fail", 1)):
        st = straight_states(10.0)
        st[:, 5] = 2.40 + k * 0.02  # lon acc (upper)
        st[:, 6] = 4.89 + k * 0.02  # lat acc
        st[:, 2] = O_H + (0.95 + k * 0.01) * TIME  # yaw rate (angular-velocity column stays 0)
        add(f"comfort_acc_lat_yawrate_{tag}", st, "lon acc 2.40, lat acc 4.89, yaw rate 0.95 " + ("-" if k < 0 else "+") + " 1-2 %")
        st = straight_states(10.0)
        st[:, 5] = -4.05 - k * 0.02  # lon acc (lower)
        st[:, 2] = O_H + 0.5 * (1.93 + k * 0.02) * TIME**2  # yaw acceleration
        add(f"comfort_brake_yawacc_{tag}", st, "lon acc -4.05, yaw accel 1.93 " + ("inside" if k < 0 else "outside"))
        # ramps: SciPy's even window 8 is not exact on a ramp (fractional centre inside, 'interp'
        # edges), so the slopes are scaled to put the filtered peak 0.5 % inside / outside
        ramp = TIME - 2.0
        st = straight_states(10.0)
        st[:, 5] = ramp * 4.13 * (1 + k * 0.005) / np.abs(lon_jerk_v2(ramp)).max()  # v2 lon jerk
        add(f"comfort_lon_jerk_{tag}", st, "acceleration ramp, v2 lon jerk peak 4.13 " + ("- 0.5 %" if k < 0 else "+ 0.5 %"))
        ramp = 0.1 + TIME
        st = straight_states(10.0)
        st[:, 6] = ramp * 8.37 * (1 + k * 0.005) / np.abs(jerk_v1(ramp)).max()  # v1.1 jerk magnitude (ay > 0)
        add(f"comfort_jerk_{tag}", st, "lateral acceleration ramp, v1.1 jerk-magnitude peak 8.37 " + ("- 0.5 %" if k < 0 else "+ 0.5 %"))
        # window-sensitive probes: sinusoids whose filtered peak is 0.5 % inside / outside
        st = straight_states(10.0)
        ax = np.sin(2 * np.pi * 0.8 * TIME)
        st[:, 5] = ax * 2.40 * (1 + k * 0.005) / acc_v2(ax).max()
        hh = np.sin(2 * np.pi * 1.0 * TIME)
        st[:, 2] = O_H + hh * 0.95 * (1 + k * 0.005) / np.abs(yaw_rate(hh)).max()
        add(f"comfort_sine_acc_yawrate_{tag}", st, "sinusoids: v2 lon acc (window 8) and yaw rate (window 5) peaks 0.5 % " + ("inside" if k < 0 else "outside"))
        st = straight_states(10.0)
        ax = np.sin(2 * np.pi * 0.4 * TIME)
        st[:, 5] = ax * 4.13 * (1 + k * 0.005) / np.abs(lon_jerk_v2(ax)).max()
        hh = np.sin(2 * np.pi * 0.7 * TIME)
        st[:, 2] = O_H + hh * 1.93 * (1 + k * 0.005) / np.abs(yaw_acc(hh, 3)).max()
        add(f"comfort_sine_jerk_yawacc_{tag}", st, "sinusoids: v2 lon jerk (window 15) and yaw accel (window 5, poly 3) peaks 0.5 % " + ("inside" if k < 0 else "outside"))

    # EC probes: previous frames (absolute time 0..4 s) and current frames (0.5..4.5 s) whose
    # feature RMS over the 36 common samples is 1-2 % inside / outside one EC limit
    tau_now = TIME + 0.5
    st = straight_states(10.0, s0=-5.0)
    st[:, 5] = 1.0
    add("ec_prev_acc", st, "EC previous frame: a = 1 m/s^2, heading constant")
    st = straight_states(10.0, s0=-5.0)
    st[:, 2] = O_H + 0.2 * TIME
    add("ec_prev_yaw", st, "EC previous frame: yaw rate 0.2 rad/s")
    ov = 0.5 + DT * np.arange(N - 5)  # absolute times of the overlap
    for tag, k in (("pass", -1), ("fail", 1)):
        st = straight_states(10.0)
        st[:, 5] = 1.0 + 0.7 + k * 0.01
        add(f"ec_acc_{tag}", st, "EC: acceleration differs by 0.7 " + ("-" if k < 0 else "+") + " 0.01")
        st = straight_states(10.0)
        st[:, 5] = 1.0 + (0.5 + k * 0.01) * (tau_now - ov.mean())
        add(f"ec_jerk_{tag}", st, "EC: jerk differs by 0.5 " + ("-" if k < 0 else "+") + " 0.01")
        st = straight_states(10.0)
        st[:, 2] = O_H + (0.2 + 0.1 + k * 0.001) * tau_now
        add(f"ec_yawrate_{tag}", st, "EC: yaw rate differs by 0.1 " + ("-" if k < 0 else "+") + " 0.001")
        # sinusoidal differences, RMS of the NAVSIM feature 1 % inside / outside the limit
        from scipy.signal import savgol_filter

        def rms(x):
            return float(np.sqrt(np.mean(x**2)))

        hh = np.sin(2 * np.pi * 0.5 * tau_now)
        unit = rms(savgol_filter(hh[: N - 5], 5, 2, deriv=2, delta=0.1))
        st = straight_states(10.0)
        st[:, 2] = O_H + 0.2 * tau_now + hh * 0.1 * (1 + k * 0.01) / unit
        add(f"ec_yawacc_{tag}", st, "EC: sinusoidal heading difference, yaw-accel RMS 0.1 " + ("-" if k < 0 else "+") + " 1 %")
        aa = np.sin(2 * np.pi * 0.6 * tau_now)
        sm = savgol_filter(aa[: N - 5], 8, 2)
        unit = rms(savgol_filter(sm, 15, 2, deriv=1, delta=0.1))
        st = straight_states(10.0)
        st[:, 5] = 1.0 + aa * 0.5 * (1 + k * 0.01) / unit
        add(f"ec_jerk_sine_{tag}", st, "EC: sinusoidal acceleration difference, jerk RMS 0.5 " + ("-" if k < 0 else "+") + " 1 % (windows 8, 15)")
    return out


# ================================================================================ builder: scenes
def red(ids_per_frame):
    return [list(x) for x in ids_per_frame]


def history_spec(kind: str) -> list[dict]:
    """2 Hz logged ego states at t = -1.5, -1.0, -0.5, 0 s along the rotated road (rear axle)."""
    c, s = math.cos(O_H), math.sin(O_H)
    rows = []
    for k, t in enumerate((-1.5, -1.0, -0.5, 0.0)):
        ax, ay, h = 0.0, 0.0, O_H
        if kind == "hard_brake" and k < 3:
            ax = -6.0
        if kind == "lateral" and k < 3:
            ay = 5.5
        if kind == "yaw_wiggle":
            h = O_H + (0.0, 0.6, -0.6, 0.0)[k]
        rows.append({"t": t, "x": O_X + 10 * t * c, "y": O_Y + 10 * t * s, "heading": h, "vx": 10.0, "ax": ax, "ay": ay})
    return rows


def scenes(trajs: dict) -> list[dict]:
    w = W_ROT
    out = []

    def add(name, desc, spec, proposals, agents=(), red_lights=None, history=None):
        out.append({"name": name, "description": desc, "map_spec": spec, "agents": list(agents),
                    "red_lights": red_lights or [[] for _ in range(N)], "history": history, "proposals": proposals})

    add("ep_multi_proposal", "No agents; six plans scored together (EP normalised over all of them); lane changes "
        "right (LK) and left into the oncoming lane (DDC 0, LK); stop now (comfort).",
        two_way_road(), ["straight_10mps", "brake_to_stop", "stop_now_10mps", "accelerate_from_stop",
                         "lane_change_right", "lane_change_left"])
    add("dac_offroad", "Aggressive lane changes overshoot past the road edge (DAC 0).",
        two_way_road(shoulder=0.0), ["straight_10mps", "lane_change_aggressive", "lane_change_aggressive_right"])
    add("dac_carpark", "A CARPARK_AREA next to the road: the aggressive right overshoot stays drivable.",
        two_way_road(carpark=True, shoulder=0.0), ["straight_10mps", "lane_change_aggressive_right"])
    add("ddc_wrong_way", "The ego starts in the off-route westbound lane: DDC 0 at 10 m/s, 0.5 at 3 m/s, 1 at 0.2 m/s.",
        wrong_way_road(), ["straight_10mps", "straight_3mps", "const_0p2mps_rotated", "lane_change_right"])

    lead = agent("lead", "vehicle", 4.5, 1.8, track(w, H_ROT, lambda t: (20 + 2 * t, 0.0, 0.0, 2.0)))
    add("nc_lead_vehicle", "A slow lead vehicle (2 m/s) in the ego lane: straight rear-ends it (NC 0, TTC 0).",
        two_way_road(), ["straight_10mps", "brake_to_stop", "stop_now_10mps", "lane_change_right"], [lead])

    cone = agent("cone", "traffic_cone", 0.5, 0.5, track(w, H_ROT, lambda t: (25.0, 0.0, 0.0, 0.0)))
    add("nc_static_object", "A traffic cone in the ego lane: hitting it gives NC 0.5 (EP masked by 0.5).",
        two_way_road(), ["straight_10mps", "brake_to_stop", "lane_change_right", "stop_now_10mps"], [cone])

    rear = agent("rear", "vehicle", 4.5, 1.8, track(w, H_ROT, lambda t: (-10 + 14 * t, 0.0, 0.0, 14.0)))
    side = agent("side", "vehicle", 4.5, 1.8, track(w, H_ROT, lambda t: (1.461 + 10 * t, min(-3.5 + 0.8 * t, -2.0),
                                                                       math.atan2(0.8, 10.0) if t < 1.875 else 0.0, 10.0)))
    add("nc_rear_and_lateral", "A faster car rear-ends the ego (not at fault) and a car in the right lane drifts into "
        "its side (not at fault in one lane, at fault while the ego changes lanes).",
        two_way_road(), ["straight_10mps", "lane_change_right"], [rear, side])

    def first_stopped(t):
        return (-6.0, 0.0, 0.0, 0.0) if t <= 0.5 else (-6.0 + 3 * (t - 0.5) ** 2, 0.0, 0.0, 6 * (t - 0.5))

    behind = agent("behind", "vehicle", 4.5, 1.8, track(w, H_ROT, first_stopped))
    ped = agent("ped", "pedestrian", 0.6, 0.6, track(w, H_ROT, lambda t: None if t < 1.2 - 1e-9 else
                                                     (28.0, -3.5 + 1.5 * (t - 1.2), math.pi / 2, 1.5)))
    add("nc_first_seen_stopped", "A car standing behind the ego in its first frame accelerates into the braking ego: "
        "NAVSIM classifies it with its first-seen speed (stopped track: at fault, NC 0); a pedestrian appears at "
        "1.2 s and walks into the side of the ego.",
        two_way_road(), ["brake_to_stop", "stop_now_10mps", "straight_10mps"], [behind, ped])

    onc = agent("oncoming", "vehicle", 4.5, 1.8, track(w, H_ROT, lambda t: (25.0 - 5 * t, 0.0, math.pi, 5.0)))
    add("stopped_ego", "An oncoming car drives into the ego: at fault while the ego moves (0.2 m/s), a stopped-ego "
        "collision (not at fault) once the 'stop here' plan is below 0.05 m/s.",
        two_way_road(), ["stop_here_0p2mps", "const_0p2mps_rotated", "const_0p2mps_rotated_ego_0p15"], [onc])

    cross = agent("crossing", "vehicle", 4.5, 1.8, track(w, H_ROT, lambda t: (23.85, 8 * (t - 3.8), math.pi / 2, 8.0)))
    add("ttc_crossing", "A car crosses 23.85 m ahead at ~3.8 s: the constant-velocity projection of the braking ego "
        "hits it (TTC 0) although the ego stops 0.23 m short of it (NC 1); straight has passed already.",
        two_way_road(), ["straight_10mps", "brake_to_stop", "stop_now_10mps", "accelerate_from_stop"], [cross])

    late = agent("late_crossing", "vehicle", 4.5, 1.8, track(w, H_ROT, lambda t: (50.0, 8 * (t - 4.6), math.pi / 2, 8.0)))
    add("ttc_v1_only", "A car crosses 50 m ahead at ~4.6 s: only the v1.1 TTC (ego steps up to 4.0 s, 51 object "
        "frames) sees it; v2 stops at 3.1 s.",
        two_way_road(), ["straight_10mps", "brake_to_stop", "accelerate_from_stop"], [late])

    add("tlc_red_light", "Red on-route connector C_E0 (and a red off-route C_W0): straight enters it (TLC 0).",
        junction_road(30.0, 50.0), ["straight_10mps", "brake_to_stop", "stop_now_10mps", "lane_change_right",
                                    "lane_change_left"],
        red_lights=red([["C_E0", "C_W0"]] * N))
    add("intersection_ddc_lk", "Intersection from s = 17.5 m (no westbound connector): the left lane change is off "
        "route mostly inside it (v2 DDC excludes intersections, v1 does not) and LK skips intersection samples.",
        junction_road(17.5, 42.0, west_connector=False), ["lane_change_left", "lane_change_right", "straight_10mps"])

    def side_cut(t):
        return (7.0, -3.4 + 2.0 * (t - 2.0), math.pi / 2, 2.0)

    cut = agent("side_cut", "vehicle", 4.5, 1.8, track(w, H_ROT, side_cut))
    add("ttc_intersection_side", "The ego (3 m/s) is inside an intersection; a car from the right drives into its "
        "side (neither ahead nor behind): TTC 0 because the rear axle is in the intersection.",
        junction_road(-20.0, 60.0), ["straight_3mps"], [cut])
    add("ttc_side_no_intersection", "The same side car on the plain road: not ahead, ego in one lane: TTC ignores it.",
        two_way_road(), ["straight_3mps"], [cut])

    for kind, desc in (("smooth", "a smooth 10 m/s history"), ("hard_brake", "history braking at 6 m/s^2"),
                       ("lateral", "history with 5.5 m/s^2 lateral acceleration"),
                       ("yaw_wiggle", "history heading +-0.6 rad at 2 Hz")):
        add(f"hc_{kind}", f"HC with {desc} (2 Hz log, resampled to 14 states by NAVSIM).",
            two_way_road(), ["straight_10mps", "brake_to_stop", "stop_now_10mps"], history=history_spec(kind))

    add("curve", "A 30 m-radius left curve: the tracked curve stays in its lane; straight leaves the road.",
        curve_road(), ["curve_r30_8mps", "straight_heading_2p9_8mps"])

    stopped = agent("stopped", "vehicle", 4.5, 1.8, track(W_ORG, H_ORG, lambda t: (4.5 + 2.25, 0.0, 0.0, 0.0)))
    add("slow_ep_floor", "Plans near 0.2 m/s (all progress below 5 m: EP floor) and a stopped car 0.45 m ahead of "
        "the front bumper (NC 0 for the plans that reach it: v1.1 EP 0 there).",
        two_way_road(W_ORG), ["const_0p2mps", "stop_from_0p2mps", "const_0p2mps_ego_0p15"], [stopped])
    # ---------------------------------------------------------------- threshold probes (a few % each side)
    def local(name):
        """(s, l) of a trajectory's rear axle in the rotated road frame, and its speed."""
        st = np.array(trajs[name]["states"])
        dx, dy = st[:, 0] - O_X, st[:, 1] - O_Y
        return dx * math.cos(O_H) + dy * math.sin(O_H), -dx * math.sin(O_H) + dy * math.cos(O_H), st[:, 3]

    onc2 = agent("oncoming", "vehicle", 4.5, 1.8, track(w, H_ROT, lambda t: (10.3 - 2 * t, 0.0, math.pi, 2.0)))
    add("nc_ego_speed_threshold", "An oncoming car hits the front of an ego creeping at 0.048 m/s (stopped ego: not at "
        "fault) or 0.052 m/s (active front: at fault); NC's stopped threshold is 0.05 m/s.",
        two_way_road(), ["const_0p048mps", "const_0p052mps"], [onc2])
    for v0 in (0.048, 0.052):
        def first_v(t, v0=v0):
            if t <= 0.5:
                return (-6.0 + v0 * t, 0.0, 0.0, v0)
            return (-6.0 + v0 * t + 3 * (t - 0.5) ** 2, 0.0, 0.0, v0 + 6 * (t - 0.5))

        tag = f"{v0:g}".replace(".", "p")
        add(f"nc_track_speed_{tag}", f"A car behind the braking ego, first seen at {v0} m/s, accelerates into it: a "
            "stopped track (at fault) below 0.05 m/s, an active rear collision (not at fault) above.",
            two_way_road(), ["brake_to_stop"], [agent("behind", "vehicle", 4.5, 1.8, track(w, H_ROT, first_v))])
    parked = agent("parked", "vehicle", 4.5, 1.8, track(w, H_ROT, lambda t: (4.049 - 0.05 + 2.25, 0.0, 0.0, 0.0)))
    add("ttc_ego_speed_threshold", "A parked car overlaps the front bumper by 5 cm from t = 0: TTC skips an ego slower "
        "than 0.005 m/s (0.0048: TTC 1) and fails one at 0.0052 m/s; NC: stopped ego.",
        two_way_road(), ["const_0p0048mps", "const_0p0052mps"], [parked])

    s3, _, _ = local("straight_3mps")
    for deg in (28.5, 31.5):
        sc = float(s3[11]) + 3.3 / math.tan(math.radians(deg))
        cutter = agent("side_cut", "vehicle", 4.5, 1.8, track(w, H_ROT, lambda t, sc=sc: (sc, -3.3 + 2.0 * (t - 2.0), math.pi / 2, 2.0)))
        add(f"ttc_ahead_angle_{deg:g}".replace(".", "p"), f"A car from the right first meets the 0.9 s projection of the 3 m/s ego at "
            f"{deg:g} deg from its heading (seen from the rear axle at 1.1 s): 'ahead' (< 30 deg) fails TTC, otherwise "
            "the car is ignored for the rest of the horizon.",
            two_way_road(), ["straight_3mps"], [cutter])
    for deg, dy in ((152.0, 3.227 * math.tan(math.radians(28.0))), (148.0, 3.227 * math.tan(math.radians(32.0)))):
        s0 = float(s3[20]) - 3.227
        chaser = agent("chaser", "vehicle", 4.5, 1.8, track(w, H_ROT, lambda t, s0=s0, dy=dy: (s0 + 6.0 * (t - 2.0), dy, 0.0, 6.0)))
        add(f"nc_behind_angle_{deg:g}", f"The ego straddles two lanes at 3 m/s; a 6 m/s car clips its rear-left corner "
            f"with its centroid {deg:g} deg from the ego heading: behind (> 150 deg) is a rear collision (not at "
            "fault), otherwise lateral while in multiple lanes (at fault).",
            straddle_road(), ["straight_3mps"], [chaser])
    for v in (1.225, 1.275):
        tag = f"{4 * v:.1f}".replace(".", "p")
        add(f"ep_threshold_{tag}m", f"The best progress is {4 * v:.1f} m: EP is normalised only above 5 m.",
            two_way_road(), [f"const_{v:g}mps".replace(".", "p"), "const_0p2mps_rotated"])
    add("ddc_thresholds", "Wrong-way driving at constant speed: 1.1 s of travel is 1.925, 2.09, 5.83 and 6.16 m "
        "(DDC 1, 0.5, 0.5, 0).", wrong_way_road(), ["const_1p75mps", "const_1p9mps", "const_5p3mps", "const_5p6mps"])
    for dev in (0.48, 0.52):
        add(f"lk_deviation_{dev:g}".replace(".", "p"), f"The route centerline is {dev} m left of the straight ego.",
            two_way_road(centerline=line(w, S0, S1, dev)), ["straight_10mps"])
    # LK run length: a 1 m jog of the centerline that exactly n box centres are > 0.5 m from
    sc10, _, _ = local("straight_10mps")
    cx = sc10 + 1.461
    for n_run in (19, 20):
        k0 = 5
        a = 0.5 * (cx[k0 - 1] + cx[k0]) - 0.5
        b = 0.5 * (cx[k0 + n_run - 1] + cx[k0 + n_run]) + 0.5
        cl = [w(S0, 0.0), w(a, 0.0), w(a, 1.0), w(b, 1.0), w(b, 0.0), w(S1, 0.0)]
        add(f"lk_run_{n_run}", f"The centerline jogs 1 m left over s in ({a:.2f}, {b:.2f}): {n_run} consecutive box "
            "centres are > 0.5 m from it (LK fails at 20).", two_way_road(centerline=cl), ["straight_10mps"])
    # TTC projection horizon: a cone reached by the 0.9 s projection of the braking ego but not by 0.8 s
    sb, _, vb = local("brake_to_stop")
    front = sb + 4.049
    r9, r8 = float((front + 0.9 * vb)[:32].max()), float((front + 0.8 * vb)[:32].max())
    assert front.max() < r8 < r9
    edge = 0.5 * (r8 + r9)
    cone2 = agent("cone", "traffic_cone", 0.4, 0.4, track(w, H_ROT, lambda t: (edge + 0.2, 0.0, 0.0, 0.0)))
    add("ttc_projection_horizon", f"A cone {edge:.3f} m ahead: the braking ego stops {edge - front.max():.3f} m short, "
        f"its 0.9 s projection reaches {r9 - edge:.3f} m into it, a 0.8 s one would not.",
        two_way_road(), ["brake_to_stop"], [cone2])
    add("dac_edge_margin", "Right corners 5 cm inside / outside the road edge (no shoulder).",
        two_way_road(shoulder=0.0), ["edge_5cm_in", "edge_5cm_out"])
    add("boundary_tolerance", "Known mismatch (README): the box centre 2.5e-10 m inside the on-route lane E_0 (next "
        "to the off-route W_0), and the right corners 2.5e-10 m inside the road edge. NAVSIM (shapely, exact "
        "predicates): inside, DDC 1 and DAC 1; the project's polygon index treats points within 1e-9 m of an edge as "
        "outside.", wrong_way_road(W_ORG, shoulder=0.0), ["tol_centre_2p5e-10", "tol_corner_2p5e-10"])
    add("comfort_probes", "Constructed states whose comfort signals sit 0.5-2 % inside or outside each bound "
        "(per-check comparison of C and HC).", two_way_road(),
        [f"comfort_{p}_{t}" for p in ("acc_lat_yawrate", "brake_yawacc", "lon_jerk", "jerk", "sine_acc_yawrate",
                                      "sine_jerk_yawacc") for t in ("pass", "fail")])
    return out


# Cases built on purpose within 1e-9 m of a polygon edge, where the project is known to differ.
KNOWN_MISMATCH = {
    "boundary_tolerance": "cosim.geometry.polygons.PolygonIndex counts points within boundary_eps_m = 1e-9 m of an "
    "edge as outside; NAVSIM's shapely.vectorized.contains / STRtree 'within' are exact, so a box centre or corner "
    "2.5e-10 m inside is inside (NAVSIM DDC 1 and DAC 1 here, the project 0.5 and 0).",
}

EC_PAIRS = [
    ("straight_10mps", "prev_straight_10mps", 0.5),
    ("brake_to_stop", "prev_straight_10mps", 0.5),
    ("brake_to_stop", "prev_brake_to_stop", 0.5),
    ("lane_change_left", "prev_straight_10mps", 0.5),
    ("lane_change_left", "prev_lane_change_left", 0.5),
    ("stop_now_10mps", "prev_straight_10mps", 0.5),
    ("curve_r30_8mps", "prev_curve_r30_8mps", 0.5),
    ("straight_10mps", "prev_straight_10mps_0p4", 0.4),
    ("accelerate_from_stop", "prev_straight_10mps", 0.5),
] + [
    (f"ec_{p}_{t}", "ec_prev_yaw" if p.startswith("yaw") else "ec_prev_acc", 0.5)
    for p in ("acc", "jerk", "yawrate", "yawacc", "jerk_sine") for t in ("pass", "fail")
]


# ================================================================================= worker (NAVSIM)
# Modules NAVSIM / nuPlan import at module level for things the scorer never uses (S3 and file IO,
# images, point clouds, the map DB, the scenario builder, geopandas): import-only stand-ins. The
# worker checks that none of them is called while scoring.
STAND_INS = (
    "geopandas", "aiofiles", "aioboto3", "boto3", "urllib3", "botocore", "retry", "PIL", "pyquaternion",
    "nuplan.database", "nuplan.planning.scenario_builder",
)


class _StandInFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    def __init__(self):
        self.modules = {}

    def find_spec(self, name, path, target=None):
        if any(name == p or name.startswith(p + ".") for p in STAND_INS):
            return importlib.machinery.ModuleSpec(name, self, is_package=True)
        return None

    def create_module(self, spec):
        from unittest import mock

        m = mock.MagicMock(name=spec.name)
        m.__path__, m.__spec__, m.__name__ = [], spec, spec.name
        self.modules[spec.name] = m
        return m

    def exec_module(self, module):
        pass

    def calls(self):
        return {k: len(m.mock_calls) for k, m in self.modules.items()}


class _Obj:
    """Stub nuPlan map object: what PDMDrivableMap.from_simulation / PDMObservation read."""

    def __init__(self, oid, polygon, interior_edges=()):
        self.id, self.polygon, self.interior_edges = oid, polygon, list(interior_edges)


class _StubMap:
    """Stub AbstractMap: get_proximal_map_objects returns every object of the asked layers."""

    def __init__(self, layers):
        self.layers = layers

    def get_proximal_map_objects(self, point, radius, layers):
        return {layer: list(self.layers.get(layer, [])) for layer in layers}


def worker(version: str) -> None:
    finder = _StandInFinder()
    sys.meta_path.insert(0, finder)
    import pandas as pd
    from shapely.geometry import Polygon

    from nuplan.common.actor_state.agent import Agent
    from nuplan.common.actor_state.ego_state import EgoState
    from nuplan.common.actor_state.oriented_box import OrientedBox
    from nuplan.common.actor_state.scene_object import SceneObjectMetadata
    from nuplan.common.actor_state.state_representation import StateSE2, StateVector2D, TimePoint
    from nuplan.common.actor_state.static_object import StaticObject
    from nuplan.common.actor_state.tracked_objects import TrackedObjects
    from nuplan.common.actor_state.tracked_objects_types import TrackedObjectType
    from nuplan.common.actor_state.vehicle_parameters import get_pacifica_parameters
    from nuplan.common.maps.maps_datatypes import SemanticMapLayer, TrafficLightStatusData, TrafficLightStatusType
    from nuplan.planning.simulation.observation.observation_type import DetectionsTracks
    from nuplan.planning.simulation.trajectory.interpolated_trajectory import InterpolatedTrajectory
    from nuplan.planning.simulation.trajectory.trajectory_sampling import TrajectorySampling

    pdm = "navsim.planning.simulation.planner.pdm_planner"
    scorer_mod = importlib.import_module(pdm + ".scoring.pdm_scorer")
    PDMObservation = importlib.import_module(pdm + ".observation.pdm_observation").PDMObservation
    PDMDrivableMap = importlib.import_module(pdm + ".observation.pdm_occupancy_map").PDMDrivableMap
    PDMPath = importlib.import_module(pdm + ".utils.pdm_path").PDMPath
    comfort_mod = importlib.import_module(pdm + ".scoring.pdm_comfort_metrics")
    enums = importlib.import_module(pdm + ".utils.pdm_enums")
    arr_mod = importlib.import_module(pdm + ".utils.pdm_array_representation")

    calls_after_import = finder.calls()
    job = json.load(sys.stdin)
    trajs = {k: np.array(v["states"], dtype=np.float64) for k, v in job["trajectories"].items()}
    ps = TrajectorySampling(num_poses=40, interval_length=0.1)
    vp = get_pacifica_parameters()
    t0_us = 1_700_000_000_000_000

    # observe NAVSIM's collision classification (the real function, only wrapped)
    seen_types = []
    real_get_collision_type = scorer_mod.get_collision_type

    def recording_get_collision_type(*a, **k):
        ct = real_get_collision_type(*a, **k)
        seen_types.append((a[2].track_token, ct.name))
        return ct

    scorer_mod.get_collision_type = recording_get_collision_type

    ttype = {n: getattr(TrackedObjectType, n.upper()) for n in TYPE_NAMES}

    def build_tracks(agents, n_frames):
        frames = []
        for k in range(n_frames):
            objs = []
            for a in agents:
                f = a["frames"][k]
                if f is None:
                    continue
                x, y, h, sp = f
                box = OrientedBox(StateSE2(x, y, h), a["length"], a["width"], 1.5)
                meta = SceneObjectMetadata(timestamp_us=t0_us + k * 100_000, token=f"{a['id']}_{k}", track_id=None,
                                           track_token=a["id"])
                typ = ttype[a["type"]]
                if a["type"] in ("vehicle", "pedestrian", "bicycle"):
                    objs.append(Agent(typ, box, StateVector2D(sp * math.cos(h), sp * math.sin(h)), meta))
                else:
                    objs.append(StaticObject(typ, box, meta))
            frames.append(DetectionsTracks(TrackedObjects(objs)))
        return frames

    def build_map(spec, ego_state):
        poly = lambda pts: Polygon(pts)  # noqa: E731
        layers = {
            SemanticMapLayer.ROADBLOCK: [
                _Obj(rb["id"], poly(rb["points"]), [_Obj(ln["id"], poly(ln["points"])) for ln in rb["lanes"]])
                for rb in spec["roadblocks"]
            ],
            SemanticMapLayer.ROADBLOCK_CONNECTOR: [
                _Obj(rc["id"], None, [_Obj(c["id"], poly(c["points"])) for c in rc["connectors"]])
                for rc in spec["roadblock_connectors"]
            ],
            SemanticMapLayer.INTERSECTION: [_Obj(p["id"], poly(p["points"])) for p in spec["intersections"]],
            SemanticMapLayer.CARPARK_AREA: [_Obj(p["id"], poly(p["points"])) for p in spec["carparks"]],
        }
        dmap = PDMDrivableMap.from_simulation(_StubMap(layers), ego_state, map_radius=100)
        lanes = {o.id: o for rb in layers[SemanticMapLayer.ROADBLOCK] for o in rb.interior_edges}
        lanes.update({o.id: o for rc in layers[SemanticMapLayer.ROADBLOCK_CONNECTOR] for o in rc.interior_edges})
        route_lane_dict = {i: lanes[i] for i in spec["route_lane_ids"]}
        cl = np.array(spec["centerline"], dtype=np.float64)
        hd = np.arctan2(np.diff(cl[:, 1]), np.diff(cl[:, 0]))
        hd = np.append(hd, hd[-1])
        centerline = PDMPath([StateSE2(float(x), float(y), float(h)) for (x, y), h in zip(cl, hd)])
        return dmap, route_lane_dict, centerline

    def ego_from_state(st, time_us):
        return EgoState.build_from_rear_axle(
            rear_axle_pose=StateSE2(st[0], st[1], st[2]),
            rear_axle_velocity_2d=StateVector2D(st[3], st[4]),
            rear_axle_acceleration_2d=StateVector2D(st[5], st[6]),
            tire_steering_angle=0.0,
            time_point=TimePoint(time_us),
            vehicle_parameters=vp,
        )

    def build_history(rows):
        egos = [
            EgoState.build_from_rear_axle(
                rear_axle_pose=StateSE2(r["x"], r["y"], r["heading"]),
                rear_axle_velocity_2d=StateVector2D(r["vx"], 0.0),
                rear_axle_acceleration_2d=StateVector2D(r["ax"], r["ay"]),
                tire_steering_angle=0.0,
                time_point=TimePoint(t0_us + int(round(r["t"] * 1e6))),
                vehicle_parameters=vp,
            )
            for r in rows
        ]
        traj = InterpolatedTrajectory(egos)
        # the states NAVSIM's _calculate_history_comfort pads with (same sampling, for the record)
        t_us = np.arange(traj.start_time.time_us, traj.end_time.time_us, int(0.1 * 1e6), dtype=np.int64)
        t_us = np.clip(t_us, traj.start_time.time_us, traj.end_time.time_us)
        hist = arr_mod.ego_states_to_state_array(traj.get_state_at_times([TimePoint(int(u)) for u in t_us[:-1]]))
        return traj, hist

    def score(case, states):
        first = trajs[case["proposals"][0]][0]
        ego0 = ego_from_state(first, t0_us)
        dmap, route_lane_dict, centerline = build_map(case["map_spec"], ego0)
        route_ids = list(route_lane_dict.keys())
        res = {}
        del seen_types[:]
        if version == "v2.2":
            tracks = build_tracks(case["agents"], N)
            tl = [[TrafficLightStatusData(TrafficLightStatusType.RED, i, t0_us + k * 100_000) for i in ids]
                  for k, ids in enumerate(case["red_lights"][:N])]
            obs = PDMObservation(ps, ps, 100.0, observation_sample_res=1, extend_observation_for_ttc=False)
            obs.update_detections_tracks(tracks, tl, route_lane_dict, compute_traffic_light_data=True)
            hist_traj, hist = build_history(case["history"]) if case["history"] else (None, None)
            sc = scorer_mod.PDMScorer(ps, scorer_mod.PDMScorerConfig())
            rows = sc.score_proposals(states, obs, centerline, route_ids, dmap, None, tracks, hist_traj)
            cols = {"nc": "no_at_fault_collisions", "dac": "drivable_area_compliance", "ddc": "driving_direction_compliance",
                    "tlc": "traffic_light_compliance", "ep": "ego_progress", "ttc": "time_to_collision_within_bound",
                    "lk": "lane_keeping", "hc": "history_comfort", "multiplicative": "multiplicative_metrics_prod",
                    "pdm_score_v2": "pdm_score"}
            res["per_proposal"] = [{k: float(r[c].iloc[0]) for k, c in cols.items()} for r in rows]
            # comfort checks behind HC (NAVSIM's own function on NAVSIM's padded sequence)
            padded = states if hist is None else np.concatenate([np.broadcast_to(hist, (len(states),) + hist.shape), states], 1)
            checks = comfort_mod.ego_is_comfortable(padded, np.arange(padded.shape[1]) * 0.1)
            if hist is not None:
                assert np.array_equal(checks.all(-1).astype(float), np.array([p["hc"] for p in res["per_proposal"]]))
                res["history_states"] = hist.tolist()
            res["hc_checks"] = checks.astype(int).tolist()
        else:
            tracks = build_tracks(case["agents"], T_OBS)
            obs = PDMObservation(TrajectorySampling(num_poses=50, interval_length=0.1), ps, 100.0, observation_sample_res=1)
            obs.update_detections_tracks(tracks)
            sc = scorer_mod.PDMScorer(ps, scorer_mod.PDMScorerConfig())
            pdms = sc.score_proposals(states, obs, centerline, route_ids, dmap)
            M, Wm = enums.MultiMetricIndex, enums.WeightedMetricIndex
            res["per_proposal"] = [
                {
                    "nc": float(sc._multi_metrics[M.NO_COLLISION, i]),
                    "dac": float(sc._multi_metrics[M.DRIVABLE_AREA, i]),
                    "ep_v1": float(sc._weighted_metrics[Wm.PROGRESS, i]),
                    "ttc_v1": float(sc._weighted_metrics[Wm.TTC, i]),
                    "c": float(sc._weighted_metrics[Wm.COMFORTABLE, i]),
                    "ddc_v1": float(sc._weighted_metrics[Wm.DRIVING_DIRECTION, i]),
                    "multiplicative_v1": float(sc._multi_metrics[:, i].prod()),
                    "pdm_score_v1": float(pdms[i]),
                }
                for i in range(len(states))
            ]
            res["c_checks"] = comfort_mod.ego_is_comfortable(states, np.arange(N) * 0.1).astype(int).tolist()
        for i, p in enumerate(res["per_proposal"]):
            p["progress_m"] = float(sc._progress_raw[i])
            p["collision_time_s"] = float(sc.time_to_at_fault_collision(i))
            p["ttc_time_s"] = float(sc.time_to_ttc_infraction(i))
        areas = sc._ego_areas  # (B, 41, 3): MULTIPLE_LANES, NON_DRIVABLE_AREA, ONCOMING_TRAFFIC
        ea = enums.EgoAreaIndex
        res["ego_area"] = [
            {k: "".join("1" if v else "0" for v in areas[i, :, idx])
             for k, idx in (("multiple_lanes", ea.MULTIPLE_LANES), ("non_drivable", ea.NON_DRIVABLE_AREA),
                            ("oncoming", ea.ONCOMING_TRAFFIC))}
            for i in range(len(states))
        ]
        res["collision_types"] = sorted({f"{tok}:{ct}" for tok, ct in seen_types})
        return res

    out = {"version": version, "cases": {}, "perturbed": {}, "ec": []}
    for case in job["cases"]:
        states = np.stack([trajs[p] for p in case["proposals"]])
        out["cases"][case["name"]] = score(case, states)
        # knife-edge check: a sub-micrometre shift / rotation / speed change must not flip anything
        flips = []
        for sign in (1.0, -1.0):
            pert = states.copy()
            pert[..., 0] += sign * 3e-7
            pert[..., 1] -= sign * 2e-7
            pert[..., 2] += sign * 1e-8
            pert[..., 3] *= 1 + sign * 1e-7
            r2 = score(case, pert)
            for i, (a, b) in enumerate(zip(out["cases"][case["name"]]["per_proposal"], r2["per_proposal"])):
                for k in a:
                    if k.endswith("_time_s"):
                        continue
                    tol = 1e-5 if k in ("ep", "ep_v1", "pdm_score_v2", "pdm_score_v1", "progress_m") else 0.0
                    if abs(a[k] - b[k]) > tol:
                        flips.append(f"{case['proposals'][i]}.{k}: {a[k]} -> {b[k]} (sign {sign:+})")
        out["perturbed"][case["name"]] = flips

    if version == "v2.2":
        agg_mod = importlib.import_module(pdm + ".scoring.scene_aggregator")
        for now, prev, dt in job["ec_pairs"]:
            t_now = t0_us + int(round(dt * 1e6))
            df = pd.DataFrame(
                {"token": ["prev", "now"], "start_time": [TimePoint(t0_us).time_s, TimePoint(t_now).time_s],
                 "ego_simulated_states": [trajs[prev], trajs[now]]}
            ).set_index("token")
            agg = agg_mod.SceneAggregator(now_frame="now", previous_frame="prev", score_df=df, proposal_sampling=ps)
            ec = float(agg._compute_two_frame_comfort("now", "prev"))
            # RMS feature differences (NAVSIM's own feature functions on the same overlap), for margins
            k = round(dt / 0.1)
            a, b = trajs[now][:-k][None], trajs[prev][k:][None]
            tp = np.arange(a.shape[1]) * 0.1
            fa, fb = comfort_mod.extract_features(a, tp), comfort_mod.extract_features(b, tp)
            rms = {f: float(comfort_mod.calculate_rms(fa[f] - fb[f])[0]) for f in fa}
            out["ec"].append({"now": now, "prev": prev, "offset_s": dt, "ec": ec, "rms": rms})

    assert finder.calls() == calls_after_import, "a stand-in module was called while scoring"
    out["stand_ins_called"] = False
    json.dump(out, sys.stdout)


# ======================================================================================= builder
def run_worker(version, navsim_root, nuplan_root, job):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(navsim_root), str(nuplan_root)]), PYTHONHASHSEED="0")
    p = subprocess.run([sys.executable, __file__, "--worker", version], input=json.dumps(job), capture_output=True,
                       text=True, env=env, check=False)
    if p.returncode != 0:
        sys.stderr.write(p.stderr)
        raise SystemExit(f"NAVSIM {version} worker failed")
    return json.loads(p.stdout)


def git_head(path: Path) -> str:
    f = path / "COMMIT"
    return f.read_text().strip() if f.exists() else "unknown"


def build(args) -> None:
    trajs = load_tracker_vectors()
    trajs.update(project_tracked())
    trajs.update(constructed())
    cases = scenes(trajs)
    used = sorted({p for c in cases for p in c["proposals"]} | {x for n, p, _ in EC_PAIRS for x in (n, p)})
    trajs = {k: trajs[k] for k in used}
    job = {"trajectories": trajs, "cases": cases, "ec_pairs": EC_PAIRS}
    r22 = run_worker("v2.2", args.navsim_v22, args.nuplan, job)
    r11 = run_worker("v1.1", args.navsim_v11, args.nuplan, job)

    problems = {f"{r['version']} {k}": v for r in (r22, r11) for k, v in r["perturbed"].items()
                if v and k not in KNOWN_MISMATCH}
    if problems:
        print("knife-edge cases (a 3e-7 m perturbation flips a subscore):", json.dumps(problems, indent=1), file=sys.stderr)

    meta = {
        "generator": "tests/scoring/vectors/generate_navsim_scorer_vectors.py",
        "navsim_v2_2_commit": git_head(Path(args.navsim_v22)),
        "navsim_v1_1_commit": git_head(Path(args.navsim_v11)),
        "nuplan_devkit_commit": git_head(Path(args.nuplan)),
        "numpy": np.__version__,
    }
    try:
        import scipy
        import shapely

        meta.update(scipy=scipy.__version__, shapely=shapely.__version__)
    except ImportError:
        pass

    out_cases = []
    for c in cases:
        a, b = r22["cases"][c["name"]], r11["cases"][c["name"]]
        p0, p1 = trajs[c["proposals"][0]], trajs[c["proposals"][min(1, len(c["proposals"]) - 1)]]
        st1 = p1["initial_state"]
        scene = {
            "format": "cosim-score-scene/1",
            "description": c["description"],
            "map": score_plan_map(c["map_spec"]),
            "ego": {"x": st1[0], "y": st1[1], "heading": st1[2], "speed": st1[3], "accel": st1[5], "accel_lat": st1[6]},
            "agents": c["agents"],
            **({"red_lights": c["red_lights"]} if any(c["red_lights"]) else {}),
            "plan": {"dt": p1["plan_dt"], "frame": "world", "poses": p1["plan_poses"]},
            "reference_plan": {"dt": p0["plan_dt"], "frame": "world", "poses": p0["plan_poses"]},
        }
        if c["history"]:
            hist = np.array(a["history_states"])
            assert np.all(hist[:, [4, 7, 8, 9, 10]] == 0.0), "history has columns the scene format cannot carry"
            scene["history"] = [{"x": r[0], "y": r[1], "heading": r[2], "speed": r[3], "accel": r[5], "accel_lat": r[6]}
                                for r in hist.tolist()]
        navsim = []
        for i, name in enumerate(c["proposals"]):
            v2, v1 = a["per_proposal"][i], b["per_proposal"][i]
            assert v2["nc"] == v1["nc"] and v2["dac"] == v1["dac"] and abs(v2["progress_m"] - v1["progress_m"]) < 1e-12
            navsim.append({
                "proposal": name,
                "v2_2": {k: v2[k] for k in ("nc", "dac", "ddc", "tlc", "ep", "ttc", "lk", "hc", "multiplicative", "pdm_score_v2")},
                "v1_1": {k: v1[k] for k in ("nc", "dac", "ep_v1", "ttc_v1", "c", "ddc_v1", "multiplicative_v1", "pdm_score_v1")},
                "progress_m": v2["progress_m"],
                "hc_checks": a["hc_checks"][i],
                "c_checks": b["c_checks"][i],
                "ego_area_v2_2": a["ego_area"][i],
                "info": {"collision_time_s_v2_2": v2["collision_time_s"], "ttc_time_s_v2_2": v2["ttc_time_s"],
                         "ttc_time_s_v1_1": v1["ttc_time_s"]},
            })
        out_cases.append({
            "name": c["name"],
            **({"known_mismatch": KNOWN_MISMATCH[c["name"]]} if c["name"] in KNOWN_MISMATCH else {}),
            "proposals": c["proposals"],
            "scene": scene,
            "navsim": navsim,
            "navsim_collision_types": {"v2_2": a["collision_types"], "v1_1": b["collision_types"]},
        })

    def dump(path, obj):
        path.write_text(pretty(obj) + "\n")

    np.savez_compressed(HERE / "navsim_scorer_states.npz", **{k: np.asarray(v["states"], np.float64) for k, v in trajs.items()})
    dump(HERE / "navsim_scorer_trajectories.json", {**meta, "states_file": "navsim_scorer_states.npz", "columns": [
         "x", "y", "heading", "velocity_x", "velocity_y", "acceleration_x", "acceleration_y", "steering_angle",
         "steering_rate", "angular_velocity", "angular_acceleration"],
         "trajectories": {k: {"source": v["source"]} for k, v in trajs.items()}})
    dump(HERE / "navsim_scorer_cases.json", {**meta, "cases": out_cases})
    dump(HERE / "navsim_scorer_ec.json", {**meta, "pairs": r22["ec"]})
    for c in out_cases:
        print(c["name"], c["navsim_collision_types"]["v2_2"])
        for p in c["navsim"]:
            print(f"   {p['proposal']:32s} v2 {p['v2_2']}  v1 {p['v1_1']}")
    for e in r22["ec"]:
        print("EC", e)


def pretty(obj, ind: int = 0) -> str:
    """JSON with one key per line, but lists of numbers (and of number lists) on one line."""
    pad = " " * (ind + 1)

    def flat(x):
        return isinstance(x, (int, float, str, bool)) or x is None or (isinstance(x, list) and all(flat(y) for y in x))

    if isinstance(obj, dict):
        if not obj:
            return "{}"
        items = [f"{pad}{json.dumps(k)}: {pretty(v, ind + 1)}" for k, v in obj.items()]
        return "{\n" + ",\n".join(items) + "\n" + " " * ind + "}"
    if isinstance(obj, list) and not flat(obj):
        return "[\n" + ",\n".join(pad + pretty(v, ind + 1) for v in obj) + "\n" + " " * ind + "]"
    return json.dumps(obj, separators=(",", ":"))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--worker", choices=("v2.2", "v1.1"))
    ap.add_argument("--navsim-v22")
    ap.add_argument("--navsim-v11")
    ap.add_argument("--nuplan")
    args = ap.parse_args()
    if args.worker:
        worker(args.worker)
    else:
        if not (args.navsim_v22 and args.navsim_v11 and args.nuplan):
            ap.error("--navsim-v22, --navsim-v11 and --nuplan are required")
        build(args)


if __name__ == "__main__":
    main()
