"""The tracker + bicycle against numbers produced by NAVSIM's own PDMSimulator (vectors/README.md).

Every case is the 41-pose reference the project tracks (``plan_to_reference`` of a 0.5 s plan)
and NAVSIM's initial state; NAVSIM's ``BatchLQRTracker`` + ``BatchKinematicBicycleModel`` were run
on exactly these, so a difference here is a difference of the tracker alone.
"""

import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest

from cosim.control import LQRConfig, fit_reference_profiles, propagate, simulate
from cosim.control.simulate import bicycle_step_s

VECTORS = Path(__file__).with_name("vectors")
DOC = json.loads((VECTORS / "navsim_tracker.json").read_text())
CASES = {c["name"]: c for c in DOC["cases"]}
COLUMNS = DOC["columns"]
TOL = 1e-6


def _generator():
    spec = importlib.util.spec_from_file_location("generate_navsim_vectors", VECTORS / "generate_navsim_vectors.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


SAME_FP = _generator().fp_fingerprint() == DOC["fp_fingerprint"]


def _inputs(case):
    return np.array(case["reference_poses"])[None], np.array(case["initial_state"])


def _skip_tie_elsewhere(case):
    if case["threshold_tie"] and not SAME_FP:
        pytest.skip(
            "threshold tie decided at ~1e-15 by pinv/einsum rounding, and this numpy/LAPACK build "
            "rounds differently from the one that ran NAVSIM (fp_fingerprint differs)"
        )


def _assert_columns(got, want, tol, label):
    bad = {COLUMNS[j]: float(np.abs(got[:, j] - want[:, j]).max()) for j in range(len(COLUMNS))}
    bad = {k: v for k, v in bad.items() if not v <= tol}
    assert not bad, f"{label}: columns off NAVSIM by more than {tol}: {bad}"


def test_vector_file():
    assert DOC["navsim_commit"].startswith("0a380a9")
    assert len(COLUMNS) == 11
    for name in ("lane_change_left", "lane_change_right", "lane_change_aggressive", "curve_r30_8mps",
                 "brake_to_stop", "const_0p2mps_ego_0p15", "stop_from_0p2mps"):
        assert name in CASES
    assert CASES["const_0p2mps_ego_0p15"]["threshold_tie"]
    for c in DOC["cases"]:
        assert np.array(c["reference_poses"]).shape == (41, 3)
        assert np.array(c["tracked_states"]).shape == (41, 11)


@pytest.mark.parametrize("name", list(CASES))
def test_tracked_states_match_navsim(name):
    case = CASES[name]
    _skip_tie_elsewhere(case)
    ref, init = _inputs(case)
    _assert_columns(simulate(ref, init)[0], np.array(case["tracked_states"]), TOL, name)


def test_batched_matches_navsim():
    """All cases in one batch (the threshold ties refitted as a sub-batch) give the same numbers."""
    cases = [c for c in DOC["cases"] if SAME_FP or not c["threshold_tie"]]
    refs = np.stack([np.array(c["reference_poses"]) for c in cases])
    inits = np.stack([np.array(c["initial_state"]) for c in cases])
    out = simulate(refs, inits)
    for c, got in zip(cases, out):
        _assert_columns(got, np.array(c["tracked_states"]), TOL, c["name"])


@pytest.mark.parametrize("name", list(CASES))
def test_fitted_profiles_match_navsim(name):
    case = CASES[name]
    ref, _ = _inputs(case)
    p = fit_reference_profiles(ref, DOC["dt_s"])
    np.testing.assert_allclose(p.velocity_mps[0], case["fitted_velocity"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(p.curvature_1pm[0], case["fitted_curvature"], rtol=0, atol=1e-9)


@pytest.mark.parametrize("name", [n for n, c in CASES.items() if c["threshold_tie"]])
def test_stopping_threshold_side_matches_navsim(name):
    """A plan at exactly 0.2 m/s fits to within ~1e-14 of the threshold; the side decides between
    the stopping P-controller and the LQR, so it must be NAVSIM's at every look-ahead index."""
    case = CASES[name]
    _skip_tie_elsewhere(case)
    ref, _ = _inputs(case)
    v = fit_reference_profiles(ref, DOC["dt_s"]).velocity_mps[0, 10:]
    v_navsim = np.array(case["fitted_velocity"])[10:]
    assert np.abs(v_navsim - 0.2).max() < 1e-12  # it is a tie
    np.testing.assert_array_equal(v <= 0.2, v_navsim <= 0.2)


@pytest.mark.parametrize("name", [n for n, c in CASES.items() if c["threshold_tie"]])
def test_threshold_ties_longitudinal_bit_identical(name):
    """Once the fit follows NAVSIM's rounding, so does the whole longitudinal chain (controller
    choice, LQR gain, acceleration lag, speed update with the bicycle's step): speeds and
    accelerations equal NAVSIM's to the last bit, so a later ``v <= 0.2`` test goes NAVSIM's way.
    The poses too (x, y, heading: the Euler step rounded as NAVSIM's bicycle rounds it); only the
    steering columns, fed by the lateral LQR, may differ in the last bits (~1e-18 here)."""
    case = CASES[name]
    _skip_tie_elsewhere(case)
    ref, init = _inputs(case)
    out = simulate(ref, init)[0]
    want = np.array(case["tracked_states"])
    for j in (0, 1, 2, 3, 5):
        np.testing.assert_array_equal(out[:, j], want[:, j], err_msg=COLUMNS[j])


def test_bicycle_step_navsim_fact():
    """PDMSimulator's bicycle step is a difference of microsecond time points, read back as
    time_us * 1e-6 (nuplan TimePoint.time_s): 0.1 s -> 0.09999999999999999 s."""
    assert bicycle_step_s(0.1) == 100000 * 1e-6 == 0.09999999999999999
    assert bicycle_step_s(0.5) == 0.5


def test_ego_at_0p15_stopping_controller_runs():
    """NAVSIM's fit of the 0.2 m/s plan lands just below 0.2 at every look-ahead index, so from 0.15
    m/s NAVSIM runs the P-controller: first command -0.5 (0.15 - 0.2) = 0.025 m/s^2, lagged by
    0.1 / 0.3 -> 0.00833 m/s^2 (the LQR would command 10/11 * 0.05)."""
    case = CASES["const_0p2mps_ego_0p15"]
    _skip_tie_elsewhere(case)
    ref, init = _inputs(case)
    out = simulate(ref, init)[0]
    want = np.array(case["tracked_states"])
    assert want[1, 5] == pytest.approx(0.025 / 3, abs=1e-12)
    assert out[1, 5] == pytest.approx(want[1, 5], abs=1e-12)


@pytest.mark.parametrize("name", ["brake_to_stop", "lane_change_left", "lane_change_aggressive", "accelerate_from_stop"])
def test_nuplan_velocity_fit_differs(name):
    """nuPlan's intended matrix is a real alternative: it moves the tracked states by mm / cm."""
    ref, init = _inputs(CASES[name])
    want = np.array(CASES[name]["tracked_states"])
    nuplan = simulate(ref, init, lqr=LQRConfig(velocity_fit="nuplan"))[0]
    assert np.abs(nuplan[:, 0:2] - want[:, 0:2]).max() > 1e-3
    assert np.abs(nuplan[:, 5] - want[:, 5]).max() > 1e-3


def test_bicycle_step_matches_navsim():
    """One bicycle step on 64 random states: to rounding anywhere, to the last bit where the
    floating-point fingerprint matches (same Euler-step grouping and step length as NAVSIM)."""
    d = DOC["bicycle_step"]
    states, cmd, want = (np.array(d[k]) for k in ("states", "commands_accel_steering_rate", "next_states"))
    got = propagate(states, cmd[:, 0], cmd[:, 1], bicycle_step_s(DOC["dt_s"]))
    _assert_columns(got, want, 1e-12, "bicycle step")
    if SAME_FP:
        for j in range(len(COLUMNS)):
            np.testing.assert_array_equal(got[:, j], want[:, j], err_msg=COLUMNS[j])
