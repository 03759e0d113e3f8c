"""Every MomADv2 ablation switch changes the network's output where the paper says it should (issue 13.4).

A hand-made, deterministic sequence (the same synthetic scene around an ego driving at 10 m/s, 2 Hz, frame
ids consecutive; command 1 for frames 0-9, then 0) goes through each variant of the shipped checkpoint via
`MomADv2Planner.from_spec` (so an option that is not parsed or not forwarded fails here too), network only
(`select=learned,retime=off`), with `trace` on. Compared: the command's 6 modes as the network outputs them
(after FM-Ref), in metres. Each test also pins where two switches must NOT differ (no valid memory entry,
consecutive frames for the continuity filter), so that a difference from anything else is caught too.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import torch

from cosim.errors import InputError
from planner.agent import DEFAULT_CKPT, MomADv2Planner
from planner.bench import synthetic_obs

pytestmark = pytest.mark.skipif(not __import__("os").path.isfile(DEFAULT_CKPT), reason="no shipped checkpoint")

N_FRAMES, CHANGE = 14, 10  # the command changes (1 -> 0) at frame 10
NET = "select=learned,retime=off"
BIG = 0.05  # m: "differs" (measured differences are 0.2-3 m; the solver's 0.01-0.02 m is checked on its own)


def sequence(drop=(), late=()) -> list:
    """Frames 0..13 of one static synthetic scene (re-seeded per frame); `drop`: frames left out, so the next
    frame's predecessor is missing (its prev_frame_id points at a frame the planner never saw); `late`: frames
    from which on the clock runs 0.5 s ahead (ids still consecutive, but a 1 s interval before the first one)."""
    out = []
    for i in range(N_FRAMES):
        o = synthetic_obs(i, np.random.default_rng(0), n_agents=8, n_polys=16)
        out.append(replace(o, command=1 if i < CHANGE else 0, time_s=o.time_s + 0.5 * sum(i >= j for j in late)))
    return [o for i, o in enumerate(out) if i not in drop]


def run(spec: str, obs: list) -> list[dict]:
    torch.set_num_threads(1)
    p = MomADv2Planner.from_spec(",".join(filter(None, (spec, NET))))
    p.trace = True
    p.reset(None, None, 0)
    out = []
    for o in obs:
        p.plan(o)
        tr = p.last_trace
        info = tr["info"]
        out.append(dict(modes=tr["network"], unrefined=tr["unrefined"],
                        n_valid=float(info["n_valid"][0]) if info else 0.0,
                        hstar=info["hstar"][0].numpy() if info and "hstar" in info else None, info=info))
    return out


@pytest.fixture(scope="module")
def runs():
    cache: dict = {}

    def get(spec: str, drop=(), late=()):
        key = (spec, tuple(drop), tuple(late))
        if key not in cache:
            cache[key] = run(spec, sequence(drop, late))
        return cache[key]

    return get


def delta(a: list[dict], b: list[dict]) -> np.ndarray:
    """Per frame: max |difference| of the 6 modes (m)."""
    return np.array([np.abs(x["modes"] - y["modes"]).max() for x, y in zip(a, b)])


def n_valid(r: list[dict]) -> list[float]:
    return [x["n_valid"] for x in r]


def test_ssmq_switch_changes_the_modes_exactly_when_memory_is_valid(runs):
    full, off = runs(""), runs("ssmq=off")
    d = delta(full, off)
    nv = n_valid(full)
    assert nv[0] == 0 and nv[CHANGE] == 0 and nv[1] == 1 and nv[CHANGE - 1] == 4
    assert n_valid(off) == [0.0] * N_FRAMES
    for t in range(N_FRAMES):  # no valid entry: Q~ = Q exactly (eq. 15), so the same modes
        if nv[t] == 0:
            assert d[t] == 0.0, t
        else:
            assert d[t] > BIG, (t, d[t])


def test_fmref_switch_changes_every_frame_and_off_is_the_unrefined_output(runs):
    full, off = runs(""), runs("fmref=off")
    assert (delta(full, off) > BIG).all()
    for x, y in zip(full, off):
        assert np.array_equal(y["modes"], y["unrefined"])  # fmref=off: f_ref's output as it is
        assert np.allclose(x["unrefined"], y["modes"], atol=1e-5)  # FM-Ref acts after f_ref, on the same input
    both, ssmq_off = runs("ssmq=off,fmref=off"), runs("ssmq=off")
    assert (delta(both, ssmq_off) > BIG).all()
    assert (delta(both, off)[1:CHANGE] > BIG).all()  # ssmq=off on top of fmref=off still removes the memory


def test_memory_none_is_ssmq_off_and_naive_uses_the_memory(runs):
    none, off, naive = runs("memory=none"), runs("ssmq=off"), runs("memory=naive")
    # by construction: without any entry SSM-Q leaves the query unchanged, so 'no historical memory' is the
    # single-frame planner through the same f_ref + FM-Ref
    assert (delta(none, off) == 0.0).all()
    d = delta(none, naive)
    assert d[0] == 0.0 and (d[1:] > BIG).all()
    assert n_valid(naive) == [min(t, 4) for t in range(N_FRAMES)]  # naive: every stored entry, any command


def test_command_aware_memory_drops_the_other_commands_entries(runs):
    naive, cmd = runs("memory=naive"), runs("memory=command")
    d = delta(naive, cmd)
    assert (d[:CHANGE] == 0.0).all()  # one command so far: the command check removes nothing
    assert (d[CHANGE:CHANGE + 4] > BIG).all()  # after the change: naive still reads the 4 old-command entries
    assert n_valid(cmd)[CHANGE:CHANGE + 4] == [0, 1, 2, 3] and n_valid(naive)[CHANGE:CHANGE + 4] == [4, 4, 4, 4]


def test_continuity_filter_is_a_no_op_on_consecutive_frames_and_acts_when_a_frame_is_dropped(runs):
    cmd, cont = runs("memory=command"), runs("memory=continuity")
    # the closed loop plans every 0.5 s with consecutive frame ids: the chain is always intact
    assert (delta(cmd, cont) == 0.0).all()
    # frame 4 never reaches the planner: frame 5's predecessor is missing
    cmd_d, cont_d = runs("memory=command", drop=(4,)), runs("memory=continuity", drop=(4,))
    # after the gap: command-aware still reads frames 3, 2, 1, 0 as if they were t-1..t-4; continuity resets
    assert n_valid(cmd_d)[4:7] == [4, 4, 4] and n_valid(cont_d)[4:7] == [0, 1, 2]
    d = delta(cmd_d, cont_d)
    assert (d[:4] == 0.0).all() and (d[4:7] > BIG).all()


def test_continuity_filter_resets_on_a_wrong_frame_interval(runs):
    # ids consecutive, but 1 s between frames 4 and 5 (the expected interval is 0.5 s): a reset for the filter
    cmd_l, cont_l = runs("memory=command", late=(5,)), runs("memory=continuity", late=(5,))
    assert n_valid(cmd_l)[5:8] == [4, 4, 4] and n_valid(cont_l)[5:8] == [0, 1, 2]
    d = delta(cmd_l, cont_l)
    assert (d[:5] == 0.0).all() and (d[5:8] > BIG).all()


def test_continuity_mask_drops_entries_off_the_frame_chain():
    """The chain mask on its own (eq. 2), apart from the memory's reset: a memory that does not reset keeps
    frames 0-2, frame 4 (predecessor 3) reads them with a broken chain; only the continuity strategies mask them."""
    from planner.ssmq import MemoryEntry, PlanningMemory

    torch.manual_seed(0)
    p = MomADv2Planner.from_spec(NET)
    model, cfg = p.model, p.model.cfg
    N = 3 * cfg.M_c
    mem = PlanningMemory(4, check_continuity=False)
    for f in range(3):
        mem.write(MemoryEntry(f, f - 1, 0.5 * f, 1, torch.randn(N, cfg.d), torch.cumsum(torch.ones(N, cfg.T, 2), 1),
                              np.array([5.0 * f, 0.0, 0.0])))
    h = mem.read(4, 3, 2.0, np.array([20.0, 0.0, 0.0]), N, cfg.d, cfg.T)
    assert h["hist_present"][0, :3].all() and not h["hist_chain"][0].any()
    Q, Y = torch.randn(1, cfg.M_c, cfg.d), torch.cumsum(torch.ones(1, cfg.M_c, cfg.T, 2), 2)
    out = {}
    for st in ("command", "continuity"):
        model.ssmq.cfg.strategy = st
        out[st] = model.ssmq(Q, Y, torch.tensor([1]), h["hist_Q"], h["hist_Y"], h["hist_cmd"], h["hist_present"],
                             h["hist_chain"], h["rel"], K=4)
    model.ssmq.cfg.strategy = "full"
    assert float(out["command"][1]["n_valid"][0]) == 3 and float(out["continuity"][1]["n_valid"][0]) == 0
    assert torch.equal(out["continuity"][0], Q) and (out["command"][0] - Q).abs().max() > 1e-3


def test_alignment_retrieves_other_candidates_than_the_fixed_index(runs):
    cont, ali = runs("memory=continuity"), runs("memory=alignment")
    fixed = np.arange(6)[None]
    moved = [t for t, x in enumerate(ali) if x["n_valid"] > 0 and not (x["hstar"][:int(x["n_valid"])] == fixed).all()]
    assert moved, "alignment never picked another historical candidate than the same index"
    for t, x in enumerate(cont):
        if x["hstar"] is not None:
            assert (x["hstar"] == fixed).all()
    d = delta(cont, ali)
    assert max(d[t] for t in moved) > BIG
    for t in range(N_FRAMES):
        if t not in moved:  # the same retrieved queries and the same weights: the same output
            assert d[t] == 0.0, t


def test_full_memory_adds_similarity_weights_and_the_reliability_gate(runs):
    ali, full = runs("memory=alignment"), runs("")
    d = delta(ali, full)
    nv = n_valid(full)
    for t in range(N_FRAMES):
        assert (d[t] > BIG) if nv[t] > 0 else (d[t] == 0.0), (t, d[t])
    c = MomADv2Planner.from_spec(NET).model.cfg.ssmq
    decay = torch.exp(-torch.arange(1, 5, dtype=torch.float32) / c.beta)[:, None]
    for a, f in zip(ali, full):
        if a["n_valid"] == 0:
            continue
        ia, i_f = a["info"], f["info"]
        m = i_f["m"][0].float()[:, None]  # (K,1)
        r_cnt = min(f["n_valid"] / c.K0, 1.0)
        # alignment: weights = validity x temporal decay only, no distance gate (eqs. 5-7 without similarity)
        wa = m * decay
        assert torch.allclose(ia["w"][0], wa / (wa.sum(0) + c.eps), atol=1e-5)
        assert torch.allclose(ia["r"][0], torch.full((6,), r_cnt), atol=1e-6)
        # full: x exp(-d / alpha), and r = r_cnt x sigmoid((d0 - min_k d) / gamma_d) (eqs. 8-10)
        dd = torch.where(m > 0, i_f["d"][0], torch.full_like(i_f["d"][0], 1e4))
        wf = m * decay * torch.exp(-dd / c.alpha)
        assert torch.allclose(i_f["w"][0], wf / (wf.sum(0) + c.eps), atol=1e-5)
        assert torch.allclose(i_f["r"][0], r_cnt * torch.sigmoid((c.d0 - dd.min(0).values) / c.gamma_d), atol=1e-5)


@pytest.mark.parametrize("K", [1, 2, 6, 8])
def test_memory_length_K_is_the_number_of_entries_read(runs, K):
    r = runs(f"K={K}")
    want = [min(t, K) for t in range(CHANGE)] + [min(t, K) for t in range(N_FRAMES - CHANGE)]
    assert n_valid(r) == want
    d = delta(r, runs(""))
    assert d[0] == 0.0 and d[CHANGE] == 0.0  # no entry: identical whatever K
    t = CHANGE - 1  # max(K, 4) entries valid at frame 9 for both: the longer memory reads more of them
    assert d[t] > BIG * (0.2 if K == 6 else 1), d[t]


def test_K6_and_K8_differ_once_more_than_6_entries_exist(runs):
    d = delta(runs("K=6"), runs("K=8"))
    assert d[7] > d[5] and d[CHANGE - 1] > 0.01  # 7+ entries: K=8 reads frames K=6 no longer has


@pytest.mark.parametrize("temporal", ["mlp", "gru", "lstm", "transformer", "vssm"])
def test_each_temporal_model_variant_has_its_own_output(runs, temporal):
    d = delta(runs(f"temporal={temporal}"), runs(""))
    nv = n_valid(runs(""))
    for t in range(N_FRAMES):
        assert (d[t] > BIG) if nv[t] > 0 else (d[t] == 0.0), (t, d[t])


@pytest.mark.parametrize("temporal", ["mlp", "gru", "lstm", "transformer", "vssm"])
def test_temporal_variants_load_their_own_encoder(temporal):
    from planner.selective_ssm import ConcatMLPEncoder, RNNEncoder, SelectiveSSMEncoder, TransformerTemporalEncoder

    kind = {"mlp": ConcatMLPEncoder, "gru": RNNEncoder, "lstm": RNNEncoder, "transformer": TransformerTemporalEncoder,
            "vssm": SelectiveSSMEncoder}[temporal]
    p = MomADv2Planner.from_spec(f"temporal={temporal}")
    assert isinstance(p.model.ssmq.encoder, kind) and p.model.ssmq.cfg.temporal == temporal
    trained = torch.load(DEFAULT_CKPT, map_location="cpu", weights_only=True)["variants"][temporal]
    sd = p.model.ssmq.state_dict()
    assert sd.keys() == trained.keys() and all(torch.equal(sd[k], trained[k]) for k in sd)  # its own weights
    if temporal in ("gru", "lstm"):
        assert isinstance(p.model.ssmq.encoder.rnn, torch.nn.GRU if temporal == "gru" else torch.nn.LSTM)


def test_fixed_window_temporal_models_reject_a_longer_memory():
    for t in ("mlp", "transformer"):  # trained on K_max + 1 = 5 tokens (the transformer used to crash at K=6)
        with pytest.raises(InputError):
            MomADv2Planner.from_spec(f"temporal={t},K=6")
        MomADv2Planner.from_spec(f"temporal={t},K=2")
    MomADv2Planner.from_spec("temporal=gru,K=8")


@pytest.mark.parametrize("spec", ["solver=heun", "S=1", "S=4"])
def test_the_flow_solver_and_its_steps_change_the_refinement(runs, spec):
    d = delta(runs(spec), runs(""))
    assert (d > 2e-3).all() and (d < 0.2).all(), d  # the same field integrated differently: small, never zero
    off = runs(f"{spec},fmref=off")
    assert (delta(off, runs("fmref=off")) == 0.0).all()  # without FM-Ref the solver is irrelevant
