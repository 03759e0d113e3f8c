"""Regenerate navsim_tracker.json by running NAVSIM's own tracker (see README.md in this folder).

Usage: python generate_navsim_vectors.py NAVSIM_ROOT [OUT.json]

NAVSIM_ROOT must make ``navsim.planning.simulation.planner.pdm_planner.simulation.pdm_simulator``
importable (NAVSIM's sources plus minimal numpy-only stand-ins for the nuplan modules it imports;
README.md lists them). Nothing from NAVSIM is part of this project; this script only calls it.

The reference fed to NAVSIM is the project's ``plan_to_reference`` (the 0.5 s plan, ego pose
prepended, resampled at 0.1 s), i.e. exactly the 41 poses the project's ``simulate`` tracks, so the
comparison isolates the tracker + bicycle model.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[3]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))
from cosim.control import make_state, plan_to_reference  # noqa: E402

DT_PLAN = 0.5
T_PLAN = DT_PLAN * np.arange(1, 9)  # 8 poses, 0.5 .. 4.0 s


def _along(x0, y0, h0, s, lat, dlat_ds):
    """Poses from arc length s along heading h0 with lateral offset lat(s); heading tangent."""
    c, sn = np.cos(h0), np.sin(h0)
    x = x0 + s * c - lat * sn
    y = y0 + s * sn + lat * c
    return np.stack([x, y, h0 + np.arctan(dlat_ds)], -1)


def _lane_change(v, width, dur, t):
    u = np.clip(t / dur, 0.0, 1.0)
    lat = width * (1 - np.cos(np.pi * u)) / 2
    dlat_dt = np.where(t < dur, width * np.pi / (2 * dur) * np.sin(np.pi * u), 0.0)
    return lat, dlat_dt / v


def plans():
    """name -> (ego state (11,), plan poses (8, 3) at 0.5 s)."""
    out = {}
    x0, y0, h0 = 312.5, -48.25, 0.35  # off-origin, rotated, as in a real map frame

    v = 10.0
    out["straight_10mps"] = (make_state(x0, y0, h0, v, 0.3), _along(x0, y0, h0, v * T_PLAN, 0.0 * T_PLAN, 0.0 * T_PLAN))

    # braking at 3 m/s^2 from 10 m/s to a stop at 3.33 s, holding afterwards
    a, v = -3.0, 10.0
    t_stop = -v / a
    tt = np.minimum(T_PLAN, t_stop)
    s = v * tt + 0.5 * a * tt**2
    out["brake_to_stop"] = (make_state(x0, y0, h0, v, -1.0), _along(x0, y0, h0, s, 0 * s, 0 * s))

    # "stop now": every planned pose at the current one, from 10 m/s (spec 2.4: ~10.9 m, -6.8 m/s^2)
    out["stop_now_10mps"] = (make_state(x0, y0, h0, 10.0), np.tile([x0, y0, h0], (8, 1)))

    # exactly 0.2 m/s (the stopping threshold), heading 0 and a rotated one
    v = 0.2
    out["const_0p2mps"] = (make_state(0.0, 0.0, 0.0, v), _along(0.0, 0.0, 0.0, v * T_PLAN, 0 * T_PLAN, 0 * T_PLAN))
    out["const_0p2mps_rotated"] = (make_state(x0, y0, h0, v), _along(x0, y0, h0, v * T_PLAN, 0 * T_PLAN, 0 * T_PLAN))

    # the same 0.2 m/s plans with the ego slower (0.15 m/s): the P-controller and the LQR then
    # command different accelerations, so the side of the threshold the fit lands on shows
    out["const_0p2mps_ego_0p15"] = (make_state(0.0, 0.0, 0.0, 0.15), out["const_0p2mps"][1])
    out["const_0p2mps_rotated_ego_0p15"] = (make_state(x0, y0, h0, 0.15), out["const_0p2mps_rotated"][1])

    # at 0.2 m/s, plan 0.2 m/s for 1.5 s then stop (hold); and at 0.2 m/s a "stop here" plan
    tt = np.minimum(T_PLAN, 1.5)
    out["stop_from_0p2mps"] = (make_state(0.0, 0.0, 0.0, 0.2), _along(0.0, 0.0, 0.0, 0.2 * tt, 0 * tt, 0 * tt))
    out["stop_here_0p2mps"] = (make_state(x0, y0, h0, 0.2), np.tile([x0, y0, h0], (8, 1)))

    # lane changes, 3.5 m in 3 s at 10 m/s, left and right
    v = 10.0
    lat, dl = _lane_change(v, 3.5, 3.0, T_PLAN)
    out["lane_change_left"] = (make_state(x0, y0, h0, v), _along(x0, y0, h0, v * T_PLAN, lat, dl))
    out["lane_change_right"] = (make_state(x0, y0, h0, v), _along(x0, y0, h0, v * T_PLAN, -lat, -dl))

    # aggressive lane change: 3.5 m in 2 s at 10 m/s (spec 2.4: large overshoot)
    lat, dl = _lane_change(v, 3.5, 2.0, T_PLAN)
    out["lane_change_aggressive"] = (make_state(x0, y0, h0, v), _along(x0, y0, h0, v * T_PLAN, lat, dl))

    # curve: radius 30 m at 8 m/s turning left, starting near heading pi (wraps across +-pi)
    r, v, hc = 30.0, 8.0, 2.9
    phi = v * T_PLAN / r
    cx, cy = x0 - r * np.sin(hc), y0 + r * np.cos(hc)
    curve = np.stack([cx + r * np.sin(hc + phi), cy - r * np.cos(hc + phi), np.arctan2(np.sin(hc + phi), np.cos(hc + phi))], -1)
    out["curve_r30_8mps"] = (make_state(x0, y0, hc, v, 0.5), curve)

    # accelerating from standstill at 2 m/s^2
    a = 2.0
    s = 0.5 * a * T_PLAN**2
    out["accelerate_from_stop"] = (make_state(x0, y0, h0, 0.0), _along(x0, y0, h0, s, 0 * s, 0 * s))
    return out


def fp_fingerprint() -> str:
    """Hash of a pinv and of a batched einsum over a transposed view on fixed inputs.

    NAVSIM's velocity fit is computed with exactly these two numpy routines; where they round
    differently (another numpy / LAPACK build or CPU kernel) a fit that lands within ~1e-15 of the
    stopping threshold may land on the other side, for NAVSIM itself too. The tests compare the
    threshold-tie cases strictly only when this fingerprint equals the generator's.
    """
    i = np.arange(80 * 40, dtype=np.float64).reshape(1, 80, 40)
    a = np.where(np.tril(np.ones((40, 40), bool)).repeat(2, 0), np.sin(0.37 * i) * 0.01, 0.0)
    normal = np.einsum("bij, bjk -> bik", a.transpose(0, 2, 1), a) + 1e-4 * np.eye(40)
    gain = np.einsum("bij, bjk -> bik", np.linalg.pinv(normal), a.transpose(0, 2, 1))
    x = np.linspace(-4.0, 4.0, 4001)
    trig = np.stack([np.sin(x), np.cos(x), np.tan(x), np.arctan2(np.sin(x), np.cos(x))])
    return hashlib.sha256(normal.tobytes() + gain.tobytes() + trig.tobytes()).hexdigest()[:16]


def bicycle_inputs(n: int = 64):
    """Seeded random states and commands for single bicycle steps (steering near the clip too)."""
    rng = np.random.default_rng(20251215)
    states = np.zeros((n, 11))
    states[:, 0:2] = rng.uniform(-500.0, 500.0, (n, 2))
    states[:, 2] = rng.uniform(-np.pi, np.pi, n)
    states[:, 3] = rng.uniform(0.0, 20.0, n)
    states[:, 5] = rng.uniform(-6.0, 3.0, n)
    states[:, 7] = rng.uniform(-1.1, 1.1, n)
    states[:, 8] = rng.uniform(-0.5, 0.5, n)
    states[:, 9] = rng.uniform(-0.5, 0.5, n)
    commands = np.stack([rng.uniform(-8.0, 4.0, n), rng.uniform(-1.0, 1.0, n)], -1)  # accel, steering rate
    return states, commands


def run_navsim_bicycle(states: np.ndarray, commands: np.ndarray) -> np.ndarray:
    """One step of NAVSIM's BatchKinematicBicycleModel with PDMSimulator's step (two time points 0.1 s apart)."""
    from nuplan.common.actor_state.state_representation import TimePoint
    from navsim.planning.simulation.planner.pdm_planner.simulation.batch_kinematic_bicycle import (
        BatchKinematicBicycleModel,
    )

    t0 = 1_700_000_000_000_000
    step = TimePoint(t0 + 100_000) - TimePoint(t0)
    return BatchKinematicBicycleModel().propagate_state(states, commands, step)


def run_navsim(refs: np.ndarray, inits: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """NAVSIM's PDMSimulator on each (reference, initial state); also its fitted profiles."""
    from nuplan.common.actor_state.state_representation import TimePoint
    from nuplan.common.actor_state.vehicle_parameters import get_pacifica_parameters
    from nuplan.planning.simulation.trajectory.trajectory_sampling import TrajectorySampling
    from navsim.planning.simulation.planner.pdm_planner.simulation.batch_lqr_utils import (
        get_velocity_curvature_profiles_with_derivatives_from_poses,
    )
    from navsim.planning.simulation.planner.pdm_planner.simulation.pdm_simulator import PDMSimulator

    class _Footprint:
        vehicle_parameters = get_pacifica_parameters()

    class _Ego:  # what PDMSimulator reads from the EgoState
        def __init__(self, state):
            self.state_array = state
            self.car_footprint = _Footprint()
            self.time_point = TimePoint(1_700_000_000_000_000)

    out = np.empty(refs.shape[:2] + (11,))
    for i, (ref, init) in enumerate(zip(refs, inits)):  # one scene each: one initial ego state
        states = np.zeros((1, ref.shape[0], 11))
        states[0, :, :3] = ref
        sim = PDMSimulator(TrajectorySampling(num_poses=40, interval_length=0.1))
        out[i] = sim.simulate_proposals(states, _Ego(init))[0]
    # tracker defaults: jerk penalty 1e-4, curvature-rate penalty 1e-2
    vel, _, curv, _ = get_velocity_curvature_profiles_with_derivatives_from_poses(0.1, refs, 1e-4, 1e-2)
    return out, vel, curv


def _commit(root: Path, name: str) -> str:
    f = root / f"{name.upper()}_COMMIT"
    if f.exists():
        return f.read_text().strip()
    return subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()


def main():
    root = Path(sys.argv[1]).resolve()
    dst = Path(sys.argv[2]) if len(sys.argv) > 2 else Path(__file__).with_name("navsim_tracker.json")
    sys.path.insert(0, str(root))
    cases = plans()
    names = list(cases)
    inits = np.stack([cases[n][0] for n in names])
    refs = np.stack([plan_to_reference(cases[n][0], cases[n][1], dt_plan_s=DT_PLAN) for n in names])
    tracked, vel, curv = run_navsim(refs, inits)
    # a case is a threshold tie when a look-ahead reference speed (index >= 10) is within 1e-9 of
    # 0.2 m/s and the ego is slow enough for the stopping controller to be an option
    tie = (np.abs(vel[:, 10:] - 0.2) <= 1e-9).any(1) & (tracked[:, :, 3] <= 0.2 + 1e-9).any(1)
    b_states, b_commands = bicycle_inputs()
    b_next = run_navsim_bicycle(b_states, b_commands)
    doc = {
        "generator": "tests/control/vectors/generate_navsim_vectors.py",
        "navsim_commit": _commit(root, "navsim"),
        "nuplan_devkit_commit": _commit(root, "nuplan"),
        "numpy": np.__version__,
        "fp_fingerprint": fp_fingerprint(),
        "dt_s": 0.1,
        "columns": ["x", "y", "heading", "velocity_x", "velocity_y", "acceleration_x", "acceleration_y",
                    "steering_angle", "steering_rate", "angular_velocity", "angular_acceleration"],
        "cases": [
            {
                "name": n,
                "threshold_tie": bool(tie[i]),
                "plan_poses_0p5s": cases[n][1].tolist(),
                "initial_state": inits[i].tolist(),
                "reference_poses": refs[i].tolist(),
                "tracked_states": tracked[i].tolist(),
                "fitted_velocity": vel[i].tolist(),
                "fitted_curvature": curv[i].tolist(),
            }
            for i, n in enumerate(names)
        ],
        "bicycle_step": {
            "states": b_states.tolist(),
            "commands_accel_steering_rate": b_commands.tolist(),
            "next_states": b_next.tolist(),
        },
    }
    dst.write_text(json.dumps(doc, indent=None, separators=(",", ":")) + "\n")
    print(f"wrote {dst} ({dst.stat().st_size} bytes, {len(names)} cases, ties: {[n for n, t in zip(names, tie) if t]})")


if __name__ == "__main__":
    main()
