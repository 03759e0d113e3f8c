"""MomADv2's inference path as frozen TorchScript traces: the same network, without Python's per-module cost.

At batch 1 the eager network spends most of its ~6.5 ms in Python (module calls, attribute lookups,
small-tensor glue), not in arithmetic. Tracing the three inference pieces once per planner and freezing
them (weights folded in as constants) removes that share; the arithmetic is the same, so the outputs
equal the eager ones to float32 rounding (tests/planner/test_traced.py).

- ``base``: encoder + planning decoder on a compacted frame (no padding, so no attention mask). Traced on
  a small synthetic frame; every size (agents, polylines) stays symbolic, so any frame runs through it.
- ``stage2``: SSM-Q + f_ref on the command's block with the planner's fixed memory length K.
- ``refine``: FM-Ref with the planner's solver and step count.
Every data-dependent branch of these paths depends only on constants (K, T, the strategy, the solver),
which is what makes a trace exact here. Training and the diagnostics (which need SSM-Q's intermediates)
stay eager.

Tracing costs ~0.5 s, once: the frozen traces are kept per process and on disk (``$COSIM_CACHE_DIR``, else
``~/.cache/cosim``; unwritable: traced again each time), keyed by the checkpoint's bytes, the options, the
torch version and the source of every module traced, so an edit to the model code never runs a stale trace.
They run with TorchScript's optimising executor off: at these sizes it only adds two slow profiling runs.
"""

from __future__ import annotations

import hashlib
import os
import warnings

import torch
from torch import nn

from cosim.cache import cache_dir, file_digest  # noqa: F401 (file_digest: re-exported)
from planner.features import AGENT_DIM, EGO_DIM, N_PTS, POLY_ATTR
from planner.model import MomADv2Model

_BATCH_KEYS = ("agents", "agent_mask", "polys", "poly_mask", "poly_attrs", "ego", "command")
_HIST_KEYS = ("hist_Q", "hist_Y", "hist_cmd", "hist_present", "hist_chain", "rel")


class _Base(nn.Module):
    def __init__(self, model: MomADv2Model):
        super().__init__()
        self.model = model

    def forward(self, agents, agent_mask, polys, poly_mask, poly_attrs, ego, command):
        b = dict(agents=agents, agent_mask=agent_mask, polys=polys, poly_mask=poly_mask, poly_attrs=poly_attrs,
                 ego=ego, command=command)
        return self.model.base(b)


class _Stage2(nn.Module):
    def __init__(self, model: MomADv2Model, use_ssmq: bool, K: int):
        super().__init__()
        self.model, self.use_ssmq, self.K = model, use_ssmq, K

    def forward(self, Qc, Ybc, cmd, hist_Q, hist_Y, hist_cmd, hist_present, hist_chain, rel):
        hist = dict(hist_Q=hist_Q, hist_Y=hist_Y, hist_cmd=hist_cmd, hist_present=hist_present,
                    hist_chain=hist_chain, rel=rel)
        Qt, cls, Y, _, info = self.model.stage2(Qc, Ybc, cmd, hist, use_ssmq=self.use_ssmq, K=self.K)
        return Qt, cls, Y, info.get("n_valid", torch.zeros(Qc.shape[0]))


class _Refine(nn.Module):
    def __init__(self, model: MomADv2Model, S: int, solver: str):
        super().__init__()
        self.model, self.S, self.solver = model, S, solver

    def forward(self, q, y):
        return self.model.fmref.refine(q, y, S=self.S, solver=self.solver)[1]


_SOURCES = ("model.py", "ssmq.py", "selective_ssm.py", "fmref.py", "traced.py")
_MEMO: dict[str, torch.jit.ScriptModule] = {}  # key -> trace, for every planner of this process


def trace_key(ckpt_digest: str, *options) -> str:
    """What a trace depends on: the weights, the options, torch, and the code that was traced."""
    h = hashlib.sha256(f"{ckpt_digest}|{torch.__version__}|{options!r}".encode())
    here = os.path.dirname(os.path.abspath(__file__))
    for name in _SOURCES:
        with open(os.path.join(here, name), "rb") as f:
            h.update(f.read())
    return h.hexdigest()[:24]


def _trace(module: nn.Module, example: tuple, key: str | None = None) -> torch.jit.ScriptModule:
    if key is not None and key in _MEMO:
        return _MEMO[key]
    path = os.path.join(cache_dir(), "traced", f"{key}.pt") if key is not None else None
    out = None
    if path is not None and os.path.isfile(path):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                out = torch.jit.load(path)
        except Exception:  # noqa: BLE001 - a damaged cache entry is traced again
            out = None
    if out is None:
        try:
            with warnings.catch_warnings(), torch.no_grad():
                warnings.simplefilter("ignore")  # TracerWarnings on the constant-only branches named above
                out = torch.jit.freeze(torch.jit.trace(module.eval(), example, check_trace=False))
        except Exception:  # noqa: BLE001 - a torch without TorchScript: the same module, eagerly
            return module
        if path is not None:
            try:
                os.makedirs(os.path.dirname(path), exist_ok=True)
                tmp = f"{path}.{os.getpid()}.tmp"
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")  # torch.jit's deprecation notice (torch is pinned)
                    torch.jit.save(out, tmp)
                os.replace(tmp, path)  # atomic: parallel workers never read half a file
            except OSError:
                pass
    if key is not None:
        _MEMO[key] = out
    return out


def synthetic_batch(n_agents: int, n_polys: int) -> dict:
    """A compacted batch of one with the given sizes (values are irrelevant to a trace)."""
    g = torch.Generator().manual_seed(0)
    return dict(agents=torch.rand(1, n_agents, AGENT_DIM, generator=g),
                agent_mask=torch.ones(1, n_agents, dtype=torch.bool),
                polys=10 * torch.rand(1, n_polys, N_PTS, 2, generator=g),
                poly_mask=torch.ones(1, n_polys, dtype=torch.bool), poly_attrs=torch.zeros(1, n_polys, POLY_ATTR),
                ego=torch.rand(1, EGO_DIM, generator=g), command=torch.ones(1, dtype=torch.long))


class TracedNetwork:
    """The planner's network pieces, each traced (or taken from the cache) on its first call.

    weights: what identifies the model's parameters (the checkpoint's digest, with the variant swapped
    in); None: no caching beyond this object."""

    def __init__(self, model: MomADv2Model, use_ssmq: bool, K: int, S: int, solver: str, weights: str | None = None):
        self.model, self.use_ssmq, self.K, self.S, self.solver = model, use_ssmq, K, S, solver
        self.weights = weights
        self._base = self._stage2 = self._refine = None

    def _key(self, *options) -> str | None:
        return None if self.weights is None else trace_key(self.weights, *options)

    def base(self, b: dict):
        """(Q, cls, Y, status) as model.base(b) on a compacted batch of one."""
        if self._base is None:
            ex = synthetic_batch(3, 5)
            self._base = _trace(_Base(self.model), tuple(ex[k] for k in _BATCH_KEYS), self._key("base"))
        with torch.jit.optimized_execution(False):
            return self._base(*(b[k] for k in _BATCH_KEYS))

    def stage2(self, Qc, Ybc, cmd, hist: dict):
        """(Q~, cls, Y, n_valid) as model.stage2 with the planner's K (hist: PlanningMemory.read)."""
        args = (Qc, Ybc, cmd) + tuple(hist[k] for k in _HIST_KEYS)
        if self._stage2 is None:
            ssmq = self.model.ssmq.cfg
            key = self._key("stage2", self.use_ssmq, self.K, ssmq.strategy, ssmq.temporal, tuple(Qc.shape),
                            tuple(hist["hist_Q"].shape))
            self._stage2 = _trace(_Stage2(self.model, self.use_ssmq, self.K), args, key)
        with torch.jit.optimized_execution(False):
            return self._stage2(*args)

    def refine(self, q, y):
        """FM-Ref's refined cumulative modes (M, T, 2) as model.fmref.refine(q, y)[1]."""
        if self._refine is None:
            self._refine = _trace(_Refine(self.model, self.S, self.solver), (q, y),
                                  self._key("refine", self.S, self.solver, tuple(q.shape), tuple(y.shape)))
        with torch.jit.optimized_execution(False):
            return self._refine(q, y)
