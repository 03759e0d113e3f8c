"""MomADv2Planner: the Planner protocol around the trained model, with its online SSM-Q memory.

`MomADv2Planner()` loads the shipped checkpoint planner/checkpoints/momadv2.pt;
`MomADv2Planner.from_spec('ssmq=off,fmref=off,memory=naive,temporal=gru,K=2,solver=heun')` selects ablations
('' = the full model). Per frame: network -> the command's M_c modes (each refined by FM-Ref) ->
closed-loop post-processing (re-timing from the ego's speed, route snapping) -> choice of one mode.
Options:
  ssmq=on|off          SSM-Q memory enhancement (off: single-frame planning through the same refinement head)
  fmref=on|off         FM-Ref flow residual refinement of the modes
  memory=none|naive|command|continuity|alignment|full   memory strategy (paper Table: memory strategy)
  temporal=ssm|vssm|mlp|gru|lstm|transformer            temporal model (trained variants in the checkpoint)
  K=1..8               memory length (temporal=mlp|transformer: K <= 4, their trained window);
                       solver=euler|heun;  S=steps (default 2)
  retime=on|off        re-time each mode from the ego's speed (planner.postprocess; off: the modes as predicted)
  snap=center|blend|lanes|off  put re-timed waypoints on the route centre line, starting from the ego's own
                       offset (default) / pull them onto it keeping a fading share of the network's offset
                       (blend, the earlier default) / onto the nearest on-route lane
  ramp=SECONDS         snap=center: the ego's offset fades out over this much of the plan (default SNAP_RAMP_S =
                       2.5; 1.5 as before 2026-12-16 15:00, when the tracker swung past the line after sharp turns)
  kinks=soft|raw       the route centre line the re-timed modes are snapped to and continued along: its kinks
                       (SUMO's internal lanes) rounded off, planner.postprocess.soften_kinks (default) / as in the net
  epnorm=kept|navsim   with select=rules: where every mode fails a map multiplier (off the road), EP is normalised by
                       the best progress among the modes passing the rest (default), not 1 for all as NAVSIM's is
  stops=lights|always|off  with select=rules: three comfortable stops (1.5 / 2.5 / 3.5 m/s^2, jerk-limited) along
                       the route centre line join the candidates where a red or stoppable yellow stop line is within
                       STOP_LIGHT_M ahead (lights) / every frame (always, default) / never (off); never one that
                       would stand closer than LEAD_GAP_M to where a braking lead will
  select=rules|learned choose with the NAVSIM rules + 0.3 p + a consistency bonus (PLUTO-style,
                       planner.select; default), or by the learned score alone (with `rescore`)
  rescore=on|off       with select=learned: SparseDrive's collision rescore (CV agent forecasts) + a route penalty
  forecast=brake|cv    with select=rules: agents braking harder than BRAKING_LEAD_MPS2 are forecast braking on to a
                       stop (default brake) / every agent at constant velocity (cv, PDM-Closed's view, as before
                       2026-12-16 15:10)
  detour=on|off        with select=rules: where a static object (a cone) stands on the route's lane ahead, two
                       candidates change into the lanes beside it (and one returns past it); each counts only where it
                       passes every multiplier (default on; off: as before 2026-12-16 16:00, waiting behind the cones)
  yellow=on|off        with select=rules: a yellow light the ego can stop for at 3 m/s^2 counts as red (default on;
                       off: the rules see red lights only, as before 2026-12-16)
  cones=avoid|touch    with select=rules: a plan that hits a static object (a cone) fails NC (default avoid) /
                       is only halved, as NAVSIM's NC 0.5 scores it (touch: as before 2026-12-16 11:30)
  redplan=on|off       with select=rules: a plan whose waypoints after the 4 s scoring horizon enter a red
                       on-route connector fails TLC too (default on; off: the 4 s horizon only, as before 2026-12-17)
  ckpt=PATH            another planner file
  engine=numpy|torch   run the network on numpy (planner.numpy_net; default: no torch import, the same outputs to
                       float32 rounding; temporal=mlp|gru|lstm|transformer run on torch) or on torch
  jit=on|off           engine=torch: run the network as frozen TorchScript traces (planner.traced; default on: the
                       same outputs to float32 rounding, ~2 ms faster per plan) or eagerly
Pure network output, as the paper evaluates it: `momadv2:select=learned,retime=off`.
"""

from __future__ import annotations

import json
import os
import time

import numpy as np

from cosim.errors import InputError
from cosim.map.polyline import Polyline
from cosim.vehicle import PACIFICA
from cosim.types import Observation, Plan
from cosim.cache import file_digest
from planner.features import DT, build_features, collate
from planner.memory import MEMORY_STRATEGIES, TEMPORAL_MODELS, MemoryEntry, PlanningMemory
from planner.numpy_net import NUMPY_TEMPORAL, NumpyNetwork, load_weights
from planner.postprocess import (SnapConfig, brake_along, comfort_stops, detour_paths, on_route_lines, retime,
                                 snap_to_center, snap_to_lanes, soften_kinks)
from planner.scene import braking_lead_stand_m, detour_offsets, light_ahead
from planner.select import RuleSelector, SelectConfig

DEFAULT_CKPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "checkpoints", "momadv2.pt")
_ONOFF = {"on": True, "off": False, "1": True, "0": False, "true": True, "false": False}
EGO_HALF_LEN, EGO_HALF_WID, EGO_CENTER_X = 2.6, 1.0, 1.4  # box around the rear axle (Pacifica-like)
ROUTE_W, ROUTE_FREE_M = 6.0, 0.5  # rescore: score -= ROUTE_W * max(mean deviation from the route - ROUTE_FREE_M, 0)


def load_model(path: str) -> tuple:
    """(torch MomADv2Model, {temporal: SSM-Q state dict}, meta) of a planner file (imports torch)."""
    if not os.path.isfile(path):
        raise InputError(f"MomADv2 checkpoint not found: {path} (train one with `make train`)")
    import torch

    from planner.model import ModelConfig, MomADv2Model

    try:
        obj = torch.load(path, map_location="cpu", weights_only=True)
        cfg = ModelConfig.from_dict(json.loads(obj["config"]))
        sd = obj["state_dict"]
        anchors = sd["anchors"].view(3, cfg.M_c, cfg.T, 2)
        model = MomADv2Model(cfg, anchors)
        model.load_state_dict(sd)
        meta = json.loads(obj.get("meta", "{}"))
        variants = obj.get("variants", {})
    except InputError:
        raise
    except Exception as e:
        raise InputError(f"MomADv2 checkpoint {path} is corrupt or incompatible ({type(e).__name__})") from None
    model.eval()
    return model, variants, meta


# snap=center: the ego's offset from the route line fades out over this many seconds of the plan. 1.5 s (the
# SnapConfig default, kept for snap=blend|lanes) returned it so steeply after sharp turns that the tracker swung
# past the line (tests/planner/test_postprocess_select.py::test_the_planners_snap_ramp_...)
SNAP_RAMP_S = 2.5
# forecast=brake: the rules forecast agents braking harder than this braking on to a stop (constant velocity else)
BRAKING_LEAD_MPS2 = 0.5

_CHOICES = {  # the options that take one of a few words
    "solver": ("euler", "heun"), "snap": ("center", "blend", "lanes", "off"), "cones": ("avoid", "touch"),
    "kinks": ("soft", "raw"), "select": ("rules", "learned"), "stops": ("lights", "always", "off"),
    "epnorm": ("kept", "navsim"), "forecast": ("cv", "brake"), "engine": ("numpy", "torch"),
}


def parse_opts(opts: str) -> dict:
    out = {}
    for part in filter(None, (p.strip() for p in (opts or "").split(","))):
        k, eq, v = part.partition("=")
        k, v = k.strip(), v.strip()
        if not eq or not v:
            raise InputError(f"bad momadv2 option '{part}' (expected key=value)")
        if k in ("ssmq", "fmref", "rescore", "retime", "jit", "yellow", "redplan", "detour"):
            if v.lower() not in _ONOFF:
                raise InputError(f"momadv2 option {k} must be on or off, not '{v}'")
            out[k] = _ONOFF[v.lower()]
        elif k == "memory":
            if v not in MEMORY_STRATEGIES:
                raise InputError(f"momadv2 memory must be one of {', '.join(MEMORY_STRATEGIES)}, not '{v}'")
            out[k] = v
        elif k == "temporal":
            if v not in TEMPORAL_MODELS:
                raise InputError(f"momadv2 temporal must be one of {', '.join(TEMPORAL_MODELS)}, not '{v}'")
            out[k] = v
        elif k in ("K", "S"):
            if not v.isdigit() or not (1 <= int(v) <= 8):
                raise InputError(f"momadv2 option {k} must be an integer in 1..8, not '{v}'")
            out[k] = int(v)
        elif k in _CHOICES:
            if v not in _CHOICES[k]:
                *head, last = _CHOICES[k]
                raise InputError(f"momadv2 {k} must be {', '.join(head)} or {last}, not '{v}'")
            out[k] = v
        elif k == "ramp":
            try:
                out[k] = float(v)
            except ValueError:
                out[k] = float("nan")
            if not 0.5 <= out[k] <= 6.0:
                raise InputError(f"momadv2 ramp must be a number of seconds in 0.5..6, not '{v}'")
        elif k == "ckpt":
            out[k] = v
        else:
            raise InputError(f"unknown momadv2 option '{k}' (ssmq, fmref, memory, temporal, K, solver, S, rescore, retime, snap, ramp, kinks, stops, epnorm, select, forecast, detour, yellow, redplan, cones, ckpt, engine, jit)")
    return out


STOP_DECELS_MPS2 = (1.5, 2.5, 3.5)  # stops=lights|always: the braking rates of the extra stop candidates ...
STOP_CRAWL_MPS = 3.0  # ... none of which may be slower than this with the ego's box inside a junction
LEAD_GAP_M = 2.0  # a stop stands this far behind where a braking lead will (planner.scene.braking_lead_stand_m)


def headings(xy: np.ndarray, min_step: float = 0.3) -> np.ndarray:
    """Yaw of each waypoint: the path's tangent there (kept from the previous waypoint when barely moving).

    xy (..., T, 2) -> (..., T); the start (the ego, yaw 0 in the ego frame) is the waypoint before the first.
    The tangent is the central difference (from the waypoint before to the one after; the last waypoint:
    its incoming chord). Why not the incoming chord everywhere: on a curve it is the heading half a segment
    back (10 m at 20 m/s in 0.5 s, 0.05 rad on a 100 m radius), and the LQR tracker, which weighs heading
    errors 10x lateral ones, then follows that lagging heading and drifts to the outside of every curve:
    measured 0.5-0.7 m on the highway ramp, off the drivable area in the rule scoring of every fast mode,
    so the planner braked and re-accelerated in turns (dev seeds 3000-3001: EPDMS 0.865 -> 0.894, DAC
    0.938 -> 0.956, highway_merge DAC 0.91 -> 1.00).
    """
    prev = np.concatenate([np.zeros_like(xy[..., :1, :]), xy[..., :-1, :]], -2)
    back = xy - prev
    d = np.concatenate([xy[..., 1:, :] - prev[..., :-1, :], back[..., -1:, :]], -2)
    yaw = np.arctan2(d[..., 1], d[..., 0])
    moving = np.hypot(back[..., 0], back[..., 1]) >= min_step
    T = xy.shape[-2]
    idx = np.where(moving, np.arange(T), -1)
    last = np.maximum.accumulate(idx, axis=-1)  # index of the last moving step so far
    out = np.take_along_axis(yaw, np.maximum(last, 0), -1)
    return np.where(last >= 0, out, 0.0)


def collision_free(cands: np.ndarray, feats: dict, n_steps: int = 8) -> np.ndarray:
    """(M,T,2) local candidates -> (M,) bool: no overlap with constant-velocity agents in the first n_steps."""
    a, mask = feats["agents"], feats["agent_mask"]
    if not mask.any():
        return np.ones(len(cands), bool)
    a = a[mask]
    t = DT * np.arange(1, n_steps + 1)
    ax = a[:, 0][None] + a[:, 4][None] * t[:, None]  # (n, A)
    ay = a[:, 1][None] + a[:, 5][None] * t[:, None]
    ar = np.hypot(a[:, 6], a[:, 7])[None] * 0.5 * 0.9
    c = cands[:, :n_steps]
    yaw = headings(c)  # (M,n)
    cx = c[..., 0] + EGO_CENTER_X * np.cos(yaw)
    cy = c[..., 1] + EGO_CENTER_X * np.sin(yaw)
    d = np.hypot(cx[..., None] - ax[None], cy[..., None] - ay[None])  # (M,n,A)
    # only agents ahead of the ego now (a follower's CV forecast would veto braking)
    ahead = (a[:, 0] > 0)[None, None]
    hit = (d < ar[None] + np.hypot(EGO_HALF_LEN, EGO_HALF_WID) * 0.75) & ahead
    return ~hit.any(axis=(1, 2))


def route_deviation(cands: np.ndarray, feats: dict, n_steps: int = 8) -> np.ndarray | None:
    """(M,) mean distance (m) of each candidate's first n_steps waypoints to the on-route centre lines
    (lane centres and connectors; point-to-segment); None when no on-route centre line is in view."""
    pm, at = feats["poly_mask"], feats["poly_attrs"]
    sel = pm & (at[:, 1] > 0.5) & ((at[:, 0] == 0) | (at[:, 0] == 3))
    if not sel.any():
        return None
    pts = feats["polys"][sel]  # (P,20,2)
    a = pts[:, :-1].reshape(-1, 2)
    ab = pts[:, 1:].reshape(-1, 2) - a
    c = cands[:, :n_steps].reshape(-1, 2)
    ac = c[:, None] - a[None]  # (C,S,2)
    t = np.clip((ac * ab[None]).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-9)[None], 0.0, 1.0)
    d2 = ((ac - t[..., None] * ab[None]) ** 2).sum(-1).min(1)
    return np.sqrt(d2).reshape(len(cands), -1).mean(1)


def compact(feats: dict) -> dict:
    """Drop the padding rows (a batch of one): the same plan, up to float rounding (padding is masked out
    of every attention), with fewer tokens and no mask (measured ~1.5 ms of the 8 ms)."""
    f = dict(feats)
    am, pm = np.asarray(f["agent_mask"], bool), np.asarray(f["poly_mask"], bool)
    f["agents"], f["agent_mask"] = f["agents"][am], am[am]
    f["polys"], f["poly_attrs"], f["poly_mask"] = f["polys"][pm], f["poly_attrs"][pm], pm[pm]
    return f


class MomADv2Planner:
    name = "momadv2"
    controls_ego = True

    def __init__(self, ckpt: str | None = None, ssmq: bool = True, fmref: bool = True, memory: str | None = None,
                 temporal: str | None = None, K: int | None = None, solver: str | None = None, S: int | None = None,
                 rescore: bool = True, retime: bool = True, snap: str = "center", select: str = "rules",
                 jit: bool = True, yellow: bool = True, redplan: bool = True, kinks: str = "soft",
                 cones: str = "avoid", stops: str = "always", epnorm: str = "kept",
                 ramp: float | None = None, forecast: str = "brake", detour: bool = True, engine: str = "numpy"):
        self.ckpt = ckpt or DEFAULT_CKPT
        if not os.path.isfile(self.ckpt):
            raise InputError(f"MomADv2 checkpoint not found: {self.ckpt} (train one with `make train`)")
        digest = file_digest(self.ckpt)
        # the file's arrays as numpy (converted once, through torch, then cached): config, weights, variants, meta
        cfg, sd, variants, self.meta = load_weights(self.ckpt, digest)
        self.cfg, scfg = cfg, cfg["ssmq"]
        self.temporal = temporal or scfg["temporal"]
        if self.temporal != scfg["temporal"] and self.temporal not in variants:
            raise InputError(f"the checkpoint has no trained temporal={self.temporal} variant")
        self.strategy = memory or scfg["strategy"]
        # concat+MLP and the transformer have a fixed window of K_max + 1 tokens (their trained input size /
        # positions): a longer memory would crash the transformer and be silently cut to K_max by the MLP
        if (K or 0) > scfg["K"] and self.temporal in ("mlp", "transformer"):
            raise InputError(f"temporal={self.temporal} was trained with K <= {scfg['K']} "
                             f"(a fixed window); K={K} needs the selective SSM, vssm, gru or lstm")
        # a stage-I file (baseline planner only) plans with the baseline heads
        self.baseline_only = self.meta.get("stage") == "I"
        self.use_ssmq = ssmq and self.strategy != "none" and not self.baseline_only
        self.use_fmref, self.rescore, self.retime = fmref and not self.baseline_only, rescore, retime
        self.select, self.selector, self.route, self.prev_plan = select, None, None, None
        self.snap, self.soft_kinks, self.stops = snap, kinks == "soft", stops
        self.snap_cfg = SnapConfig(ramp_s=SNAP_RAMP_S if ramp is None else ramp)
        self.detour, self.route_lane_width_m = detour, 3.2
        self.select_cfg = SelectConfig(yellow_stop_decel_mps2=SelectConfig.yellow_stop_decel_mps2 if yellow else None,
                                       red_whole_plan=redplan, static_fatal=cones == "avoid",
                                       renormalise_ep=epnorm == "kept",
                                       braking_mps2=BRAKING_LEAD_MPS2 if forecast == "brake" else None)
        self.K = K or scfg["K"]
        self.solver, self.S = solver or cfg["fmref"]["solver"], S or cfg["fmref"]["S"]
        # the numpy engine runs the (vanilla or selective) SSM; the other temporal models, and the ego-lane input,
        # run on torch
        self.engine = ("numpy" if engine == "numpy" and self.temporal in NUMPY_TEMPORAL and not cfg.get("lane_feat")
                       else "torch")
        self._jit, self._weights = jit, f"{digest}:{temporal or ''}"  # the file, with the temporal variant swapped in
        self._model = self.traced = self.net = None
        if self.engine == "numpy":
            vsd = variants.get(self.temporal) if self.temporal != scfg["temporal"] else None
            self.net = NumpyNetwork(cfg, sd, vsd, self.temporal, self.strategy)
        else:
            self._torch_engine()
        self.memory = self._new_memory()
        self.last_info: dict = {}
        self._trace = False
        self.last_trace: dict = {}
        self.timings_ms: list[float] = []  # whole plan() per frame
        self.network_ms: list[float] = []  # features + network (encoder to FM-Ref), before post-processing

    @classmethod
    def from_spec(cls, opts: str = "") -> "MomADv2Planner":
        return cls(**parse_opts(opts))

    def _new_memory(self) -> PlanningMemory:
        """The online memory; the torch engine's reads torch tensors (planner.ssmq.PlanningMemory)."""
        cls = PlanningMemory
        if self.engine == "torch":
            from planner.ssmq import PlanningMemory as cls
        return cls(self.K, self.cfg["ssmq"]["dt_frame"],
                   check_continuity=self.strategy in ("continuity", "alignment", "full"))

    @property
    def model(self):
        """The torch MomADv2Model with this planner's variant and strategy (loaded on first use by the numpy
        engine: the tests and the diagnostics look inside it)."""
        if self._model is None:
            import torch

            from planner.model import ModelConfig
            from planner.ssmq import SSMQ

            torch.set_num_threads(1)
            model, variants, _ = load_model(self.ckpt)
            cfg = model.cfg
            if self.temporal != cfg.ssmq.temporal:
                vc = ModelConfig.from_dict(cfg.to_dict()).ssmq
                vc.temporal = self.temporal
                model.ssmq = SSMQ(cfg.d, vc, K_max=cfg.ssmq.K)
                model.ssmq.load_state_dict(variants[self.temporal])
                model.ssmq.eval()
            model.ssmq.cfg.strategy = self.strategy
            model.freeze_queries()
            self._model = model
        return self._model

    def _torch_engine(self) -> None:
        self.engine = "torch"
        model = self.model
        if self._jit:
            from planner.traced import TracedNetwork

            self.traced = TracedNetwork(model, self.use_ssmq, self.K, self.S, self.solver, self._weights)

    @property
    def trace(self) -> bool:
        """True: plan_local keeps its intermediates in last_trace (planner.diagnose); they are SSM-Q's torch
        intermediates, so a numpy-engine planner switches to the torch engine (eager) for good."""
        return self._trace

    @trace.setter
    def trace(self, on: bool) -> None:
        if on and self.engine == "numpy":
            self.net = None
            self._torch_engine()
            self.memory = self._new_memory()
        self._trace = bool(on)

    def reset(self, m, route, seed: int) -> None:
        self.memory.reset()
        if self.engine == "torch":
            import torch

            torch.manual_seed(seed)
        # the rules need the map and route; without them (synthetic frames) the learned choice is used
        self.selector = (RuleSelector(m, route, cfg=self.select_cfg)
                         if self.select == "rules" and m is not None and route is not None else None)
        self.route, self.prev_plan = route, None
        if m is not None and route is not None:  # the detours' offset: the route's (normal) lanes' width
            lanes = np.flatnonzero(route.on_route_lane & ~m.lane_is_connector)
            self.route_lane_width_m = float(np.median(m.lane_width_m[lanes])) if len(lanes) else 3.2

    def _network_torch(self, feats: dict, frame_id: int, prev_id: int, time_s: float) -> tuple:
        """The torch engine (traced, or eager with the diagnostics' intermediates): (M, T, 2) cumulative modes,
        (M,) logits, n_valid; the memory written."""
        import torch

        from planner.fmref import cumsum

        with torch.inference_mode():
            model, cfg = self.model, self.model.cfg
            b = collate([compact(feats)])
            cmd = b["command"]
            net = None if self.trace else self.traced  # the diagnostics need SSM-Q's intermediates: eager
            Q, cls, Yb, st = (net or model).base(b)
            Qc, Ybc = model.cmd_slice(Q, cmd), model.cmd_slice(Yb, cmd)
            hist = None
            if self.use_ssmq:  # read before write
                hist = self.memory.read(frame_id, prev_id, time_s, feats["pose"], Q.shape[1], cfg.d, cfg.T)
            if self.baseline_only:
                Qt, cls_s, Ys, info = Qc, model.cmd_slice(cls, cmd), Ybc, {}
            elif net is not None and self.use_ssmq:
                Qt, cls_s, Ys, n_valid = net.stage2(Qc, Ybc, cmd, hist)
                info = {"n_valid": n_valid}
            else:
                Qt, cls_s, Ys, st_s, info = model.stage2(Qc, Ybc, cmd, hist, use_ssmq=self.use_ssmq, K=self.K)
            if self.use_fmref:  # refine every mode (one batched call), so the choice is among executable plans
                if net is not None:
                    yc = net.refine(Qt[0], Ys[0])
                else:
                    yc = model.fmref.refine(Qt[0], Ys[0], S=self.S, solver=self.solver)[1]
                cands = yc.numpy()
            else:
                cands = cumsum(Ys)[0].numpy()
            if self.trace:  # the command's modes before (f_ref) and after FM-Ref, SSM-Q's masks and gates
                self.last_trace = {"cmd": int(cmd[0]), "Q": Qc[0].clone(), "hist": hist, "info": info,
                                   "logits": cls_s[0].numpy().copy(), "unrefined": cumsum(Ys)[0].numpy().copy(),
                                   "network": cands.copy()}
            if self.use_ssmq:  # write the pre-enhancement query and baseline trajectories only
                self.memory.write(MemoryEntry(frame_id, prev_id, time_s, int(cmd[0]), Q[0].clone(),
                                              cumsum(Yb[0]).clone(), np.asarray(feats["pose"], float)))
            n_valid = float(info.get("n_valid", torch.zeros(1))[0]) if info else 0.0
            return cands, cls_s[0].numpy(), n_valid

    def _network_numpy(self, feats: dict, frame_id: int, prev_id: int, time_s: float) -> tuple:
        """The numpy engine (planner.numpy_net): what _network_torch gives, to float32 rounding."""
        net, f = self.net, compact(feats)
        cmd = int(f["command"])
        Q, cls, Yb = net.base(f)
        g = net.cmd_index(cmd)
        hist = None
        if self.use_ssmq:  # read before write
            hist = self.memory.read(frame_id, prev_id, time_s, feats["pose"], net.N, net.d, net.T)
        if self.baseline_only:
            cls_s, Ys, n_valid = cls[g], Yb[g], 0.0
            Qt = Q[g]
        else:
            Qt, cls_s, Ys, n_valid = net.stage2(Q[g], Yb[g], cmd, hist if self.use_ssmq else None, self.K)
        cands = net.refine(Qt, Ys, self.S, self.solver) if self.use_fmref else np.cumsum(Ys, -2)
        if self.use_ssmq:  # write the pre-enhancement query and baseline trajectories only
            self.memory.write(MemoryEntry(frame_id, prev_id, time_s, cmd, Q, np.cumsum(Yb, -2),
                                          np.asarray(feats["pose"], float)))
        return cands, cls_s, n_valid

    def plan_local(self, feats: dict, frame_id: int, prev_id: int, time_s: float,
                   select=None, center=None, off_road=None, junctions_m=None,
                   stops: bool = False, lead_stand_m: float | None = None,
                   detours: tuple[np.ndarray, float] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Ego-frame (T,2) plan and the (N,T,2) candidates it was chosen from, from one frame's features.

        select(cands (N,T,2), prob (N,), must_comply (N,) bool) -> (N,) ranking (<= 0 everywhere: brake) replaces the default
        choice (classification + SparseDrive collision rescore + route penalty); center: the route
        centre line ahead (ego-frame Polyline) along which re-timed plans continue past their end; junctions_m
        (J,2): the route's junctions as (entry, exit) arc lengths from the ego's rear axle, stops: add the stop
        candidates (the rules' view decides, plan()), lead_stand_m: where a braking lead will stand (its rear, arc length
        from the ego's rear axle; None: no braking lead), which no stop candidate may stand closer than
        LEAD_GAP_M to; detours: (lateral offsets (D,) m, shift time s) of detour candidates to add
        (planner.scene.detour_offsets; None: none)."""
        t_start = time.perf_counter()
        network = self._network_numpy if self.engine == "numpy" else self._network_torch
        cands, logits, n_valid = network(feats, frame_id, prev_id, time_s)
        self.network_ms.append((time.perf_counter() - t_start) * 1e3)
        logits = np.asarray(logits, float)
        prob = np.exp(logits - logits.max())
        prob /= prob.sum()
        v0, a0 = float(feats["ego"][0]), float(feats["ego"][2])
        if self.retime:  # each mode re-timed from the ego's speed, then pulled onto the route's lanes
            cands = retime(cands, v0, a0, center=center)
            if self.snap == "center" and center is not None:
                cands = snap_to_center(cands, center, self.snap_cfg, off_road=off_road)
            elif self.snap == "blend" and center is not None:
                cands = snap_to_lanes(cands, center.points[None])
            elif self.snap == "lanes":
                cands = snap_to_lanes(cands, on_route_lines(feats))
        n_comply = 0  # the last n_comply candidates (stops, detours) count only where they pass every multiplier
        if select is not None and stops and self.retime and center is not None:
            # comfortable stops along the route centre line, joined from the ego's offset as the modes are: the
            # rules can then brake for a light or a queue at 1.5-3.5 m/s^2 where the modes offer only going on
            # or a hard stop (their learned p: 0)
            prof = comfort_stops(v0, a0, STOP_DECELS_MPS2, cands.shape[1])
            if lead_stand_m is not None:
                # the rules forecast agents at constant velocity, so behind a lead that keeps braking a gentle stop
                # looked safe and was not (hard suite, junction cut-in: the lead braking at 4 m/s^2, the ego chose
                # 2.5 and hit it); a stop must stand LEAD_GAP_M short of where the lead will, braking as it is now
                prof = prof[prof[:, -1] + PACIFICA.front_length_m + LEAD_GAP_M <= lead_stand_m]
            if junctions_m is not None and len(junctions_m):
                # never one that slows to a crawl with the ego's box inside a junction: standing there, in the
                # crossing traffic's path, it was hit (measured: unseen_spider, seed 2016, a left turn)
                slow = np.diff(np.concatenate([np.zeros((len(prof), 1)), prof], 1), axis=1) < STOP_CRAWL_MPS * DT
                lo, hi = prof - PACIFICA.rear_length_m, prof + PACIFICA.front_length_m  # (D,T) the box on the route
                inside = ((junctions_m[:, 0][None, None] < hi[..., None]) & (junctions_m[:, 1][None, None] > lo[..., None])).any(-1)
                prof = prof[~(slow & inside).any(1)]
            if len(prof):
                s_ego = center.origin[0]
                stop_plans = snap_to_center(center.interpolate(s_ego + prof)[..., :2], center, self.snap_cfg, off_road=off_road)
                cands = np.concatenate([cands, stop_plans])
                prob = np.concatenate([prob, np.zeros(len(stop_plans))])
                n_comply = len(stop_plans)
        if select is not None and detours is not None and self.retime and center is not None:
            # around a static obstacle in the route's lane (cones): into the lanes beside it, each counting only where
            # it passes every multiplier (on the road, the right direction, clear of the cones and the traffic)
            way = retime(detour_paths(center, detours[0], v0, cands.shape[1], shift_s=detours[1]), v0, a0, center=center)
            cands = np.concatenate([cands, way])
            prob = np.concatenate([prob, np.zeros(len(way))])
            n_comply += len(way)
        if select is not None:
            # the stop and detour candidates count only where they pass every multiplier (RuleSelector.rank)
            score = select(cands, prob, np.arange(len(cands)) >= len(cands) - n_comply)
        else:
            score = logits.copy()
            if self.rescore:  # SparseDrive collision rescore + a route (drivable-corridor) penalty
                dev = route_deviation(cands, feats)
                if dev is not None:
                    score = score - ROUTE_W * np.maximum(dev - ROUTE_FREE_M, 0.0)
                ok = collision_free(cands, feats)
                if ok.any():
                    score[~ok] = -1e9
        j = int(np.argmax(score))
        if select is not None and score[j] <= 0.0:
            plan, j = brake_along(cands[int(np.argmax(prob))], v0), -1
        else:
            plan = cands[j]
        if self.trace:
            self.last_trace.update(final=np.array(cands, copy=True), score=np.asarray(score, float).copy(), choice=j,
                                   plan=np.array(plan, copy=True))
        self.last_info = {"n_valid": n_valid, "choice": j}
        return plan, cands

    def plan(self, obs: Observation) -> Plan:
        t0 = time.perf_counter()
        feats = build_features(obs)
        t_feat = (time.perf_counter() - t0) * 1e3
        ranked = []  # (candidates, their headings) the rules ranked: the same headings the plan's poses need
        def select(c, p, comply=None):  # (N,T,2) local candidates -> the rules' ranking
            ranked[:] = [c, headings(c)]
            return self.selector.rank(obs, obs.to_world(np.concatenate([c, ranked[1][..., None]], -1)), p,
                                      self.prev_plan, comply)[0]
        center = None
        if self.route is not None:
            s0 = obs.route_progress_m
            ahead = self.route.centerline.interpolate(s0 - 5.0 + 2.0 * np.arange(130))[:, :2]
            if self.soft_kinks:  # the line the plans are snapped to and continued along, not the one they are scored on
                ahead = soften_kinks(ahead)
            center = Polyline.from_points(obs.to_local(ahead))
        off_road = None if self.selector is None else (  # (...,2) local waypoints -> (...) outside the road
            lambda c: self.selector.off_road(obs.to_world(np.concatenate([c, np.zeros_like(c[..., :1])], -1))))
        junctions = None if self.route is None else self.route.junction_s_m - obs.route_progress_m
        xy, cands = self.plan_local(feats, obs.frame_id, obs.prev_frame_id, obs.time_s,
                                    None if self.selector is None else select, center, off_road,
                                    junctions, self.stops == "always" or (self.stops == "lights" and light_ahead(
                                        self.route, obs, self.select_cfg.yellow_stop_decel_mps2)),
                                    braking_lead_stand_m(self.route, obs) if self.stops != "off" else None,
                                    detour_offsets(self.route, obs, self.route_lane_width_m) if self.detour else None)
        self.network_ms[-1] += t_feat
        # a row's headings are its own (per-row operations), so the ranked candidates' serve the chosen one
        yaw = ranked[1] if ranked and ranked[0] is cands else headings(cands)
        j = self.last_info["choice"]
        poses = np.column_stack([xy, yaw[j] if j >= 0 else headings(xy)])
        cp = np.concatenate([cands, yaw[..., None]], -1)
        self.timings_ms.append((time.perf_counter() - t0) * 1e3)
        world = obs.to_world(poses)
        self.prev_plan = (obs.time_s, world)
        return Plan(world, DT, candidates=obs.to_world(cp), info=dict(self.last_info))
