"""The project's scorer against NAVSIM's own scorer (issue 11, point 4).

``tests/scoring/vectors/`` holds hand-made scenes in the ``cosim score-plan`` JSON format, 41×11
simulated ego states per proposal and the numbers NAVSIM's real code computed on exactly those
states (``PDMScorer.score_proposals`` of navsim main = v2.2 and of tag v1.1, ``ego_is_comfortable``,
``SceneAggregator._compute_two_frame_comfort``); ``tests/scoring/vectors/README.md`` says how they
were generated. Every subscore of every proposal must match to 1e-6.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from cosim.scoring import score_proposals
from cosim.scoring.comfort import CHECK_NAMES, comfort_checks, extended_comfort
from cosim.scoring.metrics import ego_area_flags
from cosim.scoring.scene_json import parse_scene

VECTORS = Path(__file__).parent / "vectors"
TOL = 1e-6
NAVSIM_MAIN = "0a380a9063d7162ec93d0f51e9990ebac585f720"
NAVSIM_V1_1 = "0811876c274e8b058ab2be9b3dcd4d37bd23f177"

_CASES = json.loads((VECTORS / "navsim_scorer_cases.json").read_text())
_TRAJ = json.loads((VECTORS / "navsim_scorer_trajectories.json").read_text())
_EC = json.loads((VECTORS / "navsim_scorer_ec.json").read_text())
CASES = {c["name"]: c for c in _CASES["cases"]}
with np.load(VECTORS / _TRAJ["states_file"], allow_pickle=False) as _npz:
    TRAJ = {k: _npz[k] for k in _TRAJ["trajectories"]}


def _params():
    """Case names; a case recorded with ``known_mismatch`` (a difference from NAVSIM that this
    project has not fixed yet, described there) is a strict xfail: it fails once fixed."""
    out = []
    for name in sorted(CASES):
        why = CASES[name].get("known_mismatch")
        out.append(pytest.param(name, marks=pytest.mark.xfail(strict=True, reason=why)) if why else name)
    return out


# our score_proposals key -> where NAVSIM's value is stored
V2_KEYS = ("nc", "dac", "ddc", "tlc", "ep", "ttc", "lk", "hc", "multiplicative", "pdm_score_v2")
V1_KEYS = ("nc", "dac", "ep_v1", "ttc_v1", "c", "ddc_v1", "multiplicative_v1", "pdm_score_v1")


def _inputs(case):
    inp = parse_scene(case["scene"], source=case["name"])
    states = np.stack([TRAJ[p] for p in case["proposals"]])
    return inp, states


def _ours(case):
    inp, states = _inputs(case)
    return score_proposals(states, inp.scene, inp.cfg, inp.history)


def _differences(case) -> list[tuple[str, str, str, float, float]]:
    """(proposal, version, key, navsim, ours) for every compared number."""
    ours = _ours(case)
    rows = []
    for i, ref in enumerate(case["navsim"]):
        for key in V2_KEYS:
            rows.append((ref["proposal"], "v2.2", key, ref["v2_2"][key], float(ours[key][i])))
        for key in V1_KEYS:
            rows.append((ref["proposal"], "v1.1", key, ref["v1_1"][key], float(ours[key][i])))
        rows.append((ref["proposal"], "v2.2", "progress_m", ref["progress_m"], float(ours["progress_m"][i])))
    return rows


@pytest.mark.parametrize("name", _params())
def test_subscores_match_navsim(name):
    """NC DAC DDC TLC EP TTC LK HC, the product, pdm_score (v2.2) and NC DAC EP TTC C DDC and
    the PDMS (v1.1) of every proposal, and the raw progress, equal NAVSIM's to 1e-6."""
    bad = [r for r in _differences(CASES[name]) if not abs(r[3] - r[4]) <= TOL]
    assert not bad, "\n".join(f"{p} {v} {k}: NAVSIM {a!r}, ours {b!r}" for p, v, k, a, b in bad)


@pytest.mark.parametrize("name", sorted(CASES))
def test_comfort_checks_match_navsim(name):
    """The six comfort checks behind C (v1.1, 41 states) and HC (v2.2, history + 41 states)."""
    case = CASES[name]
    inp, states = _inputs(case)
    padded = states
    if inp.history is not None:
        padded = np.concatenate([np.broadcast_to(inp.history, (len(states),) + inp.history.shape), states], 1)
    ours_v1 = comfort_checks(states, inp.cfg, "v1").astype(int)
    ours_v2 = comfort_checks(padded, inp.cfg, "v2").astype(int)
    bad = []
    for i, ref in enumerate(case["navsim"]):
        for version, ours, theirs in (("v1.1", ours_v1[i], ref["c_checks"]), ("v2.2", ours_v2[i], ref["hc_checks"])):
            for check, a, b in zip(CHECK_NAMES, theirs, ours):
                if a != b:
                    bad.append(f"{ref['proposal']} {version} {check}: NAVSIM {a}, ours {b}")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("name", _params())
def test_ego_area_flags_match_navsim(name):
    """Per state: MULTIPLE_LANES, NON_DRIVABLE_AREA and ONCOMING_TRAFFIC (NAVSIM ``_ego_areas``)."""
    case = CASES[name]
    inp, states = _inputs(case)
    area = ego_area_flags(states, inp.scene, inp.cfg)
    bad = []
    for i, ref in enumerate(case["navsim"]):
        for key, ours in (("multiple_lanes", area.multiple_lanes), ("non_drivable", area.non_drivable),
                          ("oncoming", area.oncoming)):
            mine = "".join("1" if v else "0" for v in ours[i])
            if mine != ref["ego_area_v2_2"][key]:
                bad.append(f"{ref['proposal']} {key}:\n  NAVSIM {ref['ego_area_v2_2'][key]}\n  ours   {mine}")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("pair", _EC["pairs"], ids=lambda p: f"{p['now']}-vs-{p['prev']}-{p['offset_s']}s")
def test_extended_comfort_matches_navsim(pair):
    """EC between two frames' simulated states (NAVSIM ``SceneAggregator._compute_two_frame_comfort``)."""
    k = int(round(pair["offset_s"] / 0.1))
    ours = extended_comfort(TRAJ[pair["now"]][None], TRAJ[pair["prev"]][None], k, parse_scene(_any_scene()).cfg)
    assert float(ours[0]) == pair["ec"]


def _any_scene():
    return next(iter(CASES.values()))["scene"]


def test_history_is_navsims_resampled_log():
    """HC scenes carry the 14 states NAVSIM pads with (2 Hz log at -1.5 ... 0 s, resampled at
    0.1 s, last sample dropped), and they parse back bit-exactly."""
    hc = [c for c in CASES.values() if "history" in c["scene"]]
    assert len(hc) >= 3
    for c in hc:
        inp, states = _inputs(c)
        assert inp.history.shape == (14, 11)
        assert np.all(inp.history[:, [4, 7, 8, 9, 10]] == 0.0)
        # 0.1 s apart along the heading of a 10 m/s log, ending 0.2 s before the first simulated state
        step = np.hypot(*np.diff(inp.history[:, :2], axis=0).T)
        assert np.allclose(step, 1.0) and np.hypot(*(states[0, 0, :2] - inp.history[-1, :2])) == pytest.approx(2.0)


def test_vectors_cover_every_branch():
    """The stored NAVSIM numbers exercise every value of every subscore (so a regenerated set
    cannot silently lose a case), and the folder stays small."""
    v2 = [r["v2_2"] for c in CASES.values() for r in c["navsim"]]
    v1 = [r["v1_1"] for c in CASES.values() for r in c["navsim"]]
    values = lambda rows, k: {r[k] for r in rows}  # noqa: E731
    assert values(v2, "nc") == {0.0, 0.5, 1.0}
    assert values(v2, "ddc") == {0.0, 0.5, 1.0} and values(v1, "ddc_v1") == {0.0, 0.5, 1.0}
    for k in ("dac", "tlc", "ttc", "lk", "hc"):
        assert values(v2, k) == {0.0, 1.0}, k
    for k in ("ttc_v1", "c"):
        assert values(v1, k) == {0.0, 1.0}, k
    assert any(0.0 < r["ep"] < 1.0 for r in v2) and any(0.0 < r["ep_v1"] < 1.0 for r in v1)
    assert any(a["ep"] != b["ep_v1"] for a, b in zip(v2, v1))  # masked (v1.1) vs clipped (v2.2) EP
    assert any(a["ttc"] != b["ttc_v1"] for a, b in zip(v2, v1))  # v2 evaluates TTC to 3.1 s only
    assert any(a["ddc"] != b["ddc_v1"] for a, b in zip(v2, v1))  # v2 excludes intersections
    assert {p["ec"] for p in _EC["pairs"]} == {0.0, 1.0}
    assert any(p["offset_s"] != 0.5 for p in _EC["pairs"])
    types = {t.split(":")[1] for c in CASES.values() for t in c["navsim_collision_types"]["v2_2"]}
    assert types == {"STOPPED_EGO_COLLISION", "STOPPED_TRACK_COLLISION", "ACTIVE_REAR_COLLISION",
                     "ACTIVE_FRONT_COLLISION", "ACTIVE_LATERAL_COLLISION"}
    size = sum(p.stat().st_size for p in VECTORS.iterdir() if p.is_file())
    assert size <= 500_000, size  # the whole folder, generator and README included


def test_vectors_provenance():
    for d in (_CASES, _TRAJ, _EC):
        assert d["navsim_v2_2_commit"] == NAVSIM_MAIN
        assert d["navsim_v1_1_commit"] == NAVSIM_V1_1
    for name, st in TRAJ.items():
        assert st.shape == (41, 11) and st.dtype == np.float64 and np.isfinite(st).all(), name
    used = {p for c in CASES.values() for p in c["proposals"]} | {x for p in _EC["pairs"] for x in (p["now"], p["prev"])}
    assert used == set(TRAJ)


def test_known_mismatch_is_only_the_boundary_band():
    """``boundary_tolerance`` differs from NAVSIM exactly where its points lie 2.5e-10 m inside an
    edge, i.e. inside the project's 1e-9 m boundary band (cosim/geometry/polygons.py,
    ``PolygonIndex.build(boundary_eps_m=1e-9)``): the centre inside the on-route lane counts as
    off route (DDC 0.5, NAVSIM 1) and the corners inside the road edge as off-road (DAC 0,
    NAVSIM 1). Everything else matches. Update this test (and drop ``known_mismatch``) once fixed."""
    case = CASES["boundary_tolerance"]
    diff = {(p, v, k): (a, b) for p, v, k, a, b in _differences(case) if not abs(a - b) <= TOL}
    centre, corner = "tol_centre_2p5e-10", "tol_corner_2p5e-10"
    assert diff[(centre, "v2.2", "ddc")] == (1.0, 0.5) and diff[(centre, "v1.1", "ddc_v1")] == (1.0, 0.5)
    assert diff[(corner, "v2.2", "dac")] == (1.0, 0.0) and diff[(corner, "v1.1", "dac")] == (1.0, 0.0)
    allowed = {"ddc", "ddc_v1", "dac", "multiplicative", "multiplicative_v1", "pdm_score_v2", "pdm_score_v1", "ep_v1"}
    assert {k for _, _, k in diff} <= allowed, diff


@pytest.mark.parametrize("name", sorted(CASES))
def test_v2_only_scoring_is_the_full_scoring_less_the_v1_entries(name):
    """The ranking path (score_proposals(v1=False): PDM-Closed's and MomADv2's selection) gives every v2
    entry bit for bit as the full call does, and no v1-only entry."""
    inp, states = _inputs(CASES[name])
    full = score_proposals(states, inp.scene, inp.cfg, inp.history)
    v2 = score_proposals(states, inp.scene, inp.cfg, inp.history, v1=False)
    assert set(full) - set(v2) == {"c", "ep_v1", "multiplicative_v1", "pdm_score_v1"}
    for k, v in v2.items():
        np.testing.assert_array_equal(v, full[k], err_msg=k)
