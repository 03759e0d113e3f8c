"""Two-stage training: `python -m planner.train --data data/ --out planner/checkpoints/`.

Stage I trains the baseline anchor planner (encoders, planning decoder, cls/reg/status heads) with
PlanTF-style ego-state perturbation (re-framed scene, target blended back onto the expert path:
recovery) and state dropout. Stage II (the paper's protocol) freezes the baseline, caches its raw
queries and candidates for every frame, and trains SSM-Q, its gates, the refinement head, the
trajectory residual head and FM-Ref on temporal windows of K+1 planning frames (0.5 s apart).
Checkpoints every few minutes (`last.pt`, resumable with the same command), the best by validation
L2 as `best.pt`, and the small weights-only planner file `momadv2.pt`; curves in `curves.png`.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import sys
import time

import numpy as np
import torch

from planner.anchors import fit_anchors
from planner.data import load_split
from planner.features import reframe, reframe_poses
from planner.fmref import cumsum, diff
from planner.model import ModelConfig, MomADv2Model, planning_loss
from planner.selective_ssm import TEMPORAL_MODELS
from planner.ssmq import relative_pose

STRIDE = 5  # 0.1 s frames -> 0.5 s planning interval
KEYS = ("ego", "agents", "agent_mask", "polys", "poly_attrs", "poly_mask", "command")
PERTURB = torch.tensor([1.0, 0.75, 0.35, 1.0, 0.5, 0.2, 0.1])  # x y yaw v a steer yaw_rate (PlanTF)
# --speed-recovery (not the shipped recipe, see planner/README.md): v perturbed by +-2 m/s, the target's speed
# starting at the perturbed speed (converging with SPEED_TAU_S), and the speed never dropped
SPEED_PERTURB_MPS, SPEED_TAU_S = 2.0, 0.5


class Dataset:
    def __init__(self, scen: list[dict]):
        self.a = {k: torch.from_numpy(np.concatenate([s[k] for s in scen])) for k in KEYS}
        self.future = torch.from_numpy(np.concatenate([s["future"] for s in scen])).float()
        self.pose = torch.from_numpy(np.concatenate([s["pose"] for s in scen])).float()
        lens = [len(s["future"]) for s in scen]
        self.start = torch.from_numpy(np.repeat(np.cumsum([0] + lens[:-1]), lens))  # rollout start per frame
        # frames per 0.5 s planning interval: 5 for the expert's 0.1 s frames, 1 for DAgger's planning frames
        self.stride = torch.from_numpy(np.repeat([int(s.get("frame_stride", STRIDE)) for s in scen], lens))
        fid = np.concatenate([s["frame_id"] for s in scen])
        self.fid = torch.from_numpy(fid)
        self.n = len(self.future)

    def batch(self, idx):
        b = {k: v[idx] for k, v in self.a.items()}
        b["ego"] = b["ego"].float()
        b["agents"] = b["agents"].float()
        b["polys"] = b["polys"].float()
        b["poly_attrs"] = b["poly_attrs"].float()
        return b, self.future[idx]


def smoothstep(x):
    x = x.clamp(0, 1)
    return x * x * (3 - 2 * x)


def augment(b, fut, gen, p=0.5, drop=0.5, speed_recovery=False, lateral_m=None, return_u=False):
    """Ego-state perturbation (recovery targets) and ego state dropout. lateral_m: the lateral displacement's
    range (m; None: PERTURB's 0.75). return_u: also return the (B, 7) perturbation (the new ego frame sits at
    u[:, :3] = (dx, dy, dyaw) in the old one)."""
    B = fut.shape[0]
    on = (torch.rand(B, generator=gen) < p).float()
    rng = PERTURB.clone()
    if lateral_m is not None:
        rng[1] = lateral_m
    if speed_recovery:
        rng[3] = SPEED_PERTURB_MPS
    u = (torch.rand(B, 7, generator=gen) * 2 - 1) * rng * on[:, None]
    b = reframe(b, u[:, 0], u[:, 1], u[:, 2])
    fut = reframe_poses(fut, u[:, 0], u[:, 1], u[:, 2])
    # recovery target: blend the first 2 s from the perturbed ego back onto the expert path
    c, s = torch.cos(u[:, 2]), torch.sin(u[:, 2])
    ox = c * (-u[:, 0]) + s * (-u[:, 1])
    oy = -s * (-u[:, 0]) + c * (-u[:, 1])  # old origin in the new frame
    t = torch.arange(1, fut.shape[1] + 1) * 0.5
    wgt = (1 - smoothstep(t / 2.0))[None]
    fut = fut.clone()
    fut[..., 0] = fut[..., 0] - wgt * ox[:, None]
    fut[..., 1] = fut[..., 1] - wgt * oy[:, None]
    ego = b["ego"].clone()
    ego[:, 1] = 0.0  # v_lat and steer carry no information (always 0 for the SUMO expert)
    ego[:, 3] = 0.0
    v_new = (ego[:, 0] + u[:, 3]).clamp(min=0)
    if speed_recovery:  # shift the target along its own heading: its speed starts at the perturbed speed
        ds = (v_new - ego[:, 0])[:, None] * SPEED_TAU_S * (1 - torch.exp(-t / SPEED_TAU_S))[None]
        fut[..., 0] = fut[..., 0] + ds * torch.cos(fut[..., 2])
        fut[..., 1] = fut[..., 1] + ds * torch.sin(fut[..., 2])
    ego[:, 0] = v_new
    ego[:, 2] += u[:, 4]
    ego[:, 4] += u[:, 6]
    b["ego"] = ego
    keep = (torch.rand(B, ego.shape[1], generator=gen) >= drop).float()
    if speed_recovery:
        keep[:, 0] = 1.0  # the speed is always seen
    return (b, fut, keep, ego, u) if return_u else (b, fut, keep, ego)


def disp(fut):
    return diff(fut[..., :2])


@torch.no_grad()
def evaluate_stage1(model, ds, idx, bs=512):
    model.eval()
    errs = []
    for i in range(0, len(idx), bs):
        b, fut = ds.batch(idx[i:i + bs])
        Q, cls, Y, st = model.base(b)
        cmd = b["command"]
        cls_c, Y_c = model.cmd_slice(cls, cmd), model.cmd_slice(Y, cmd)
        j = cls_c.argmax(1)
        yc = cumsum(Y_c[torch.arange(len(j)), j])
        errs.append(torch.linalg.norm(yc - fut[..., :2], dim=-1))
    e = torch.cat(errs)
    model.train()
    return {"L2@1s": e[:, 1].mean().item(), "L2@2s": e[:, 3].mean().item(), "L2@3s": e[:, 5].mean().item(),
            "L2@6s": e[:, 11].mean().item(), "L2avg": e.mean().item()}


def save_planner(model, path, variants=None, meta=None):
    """The shipped file: config, anchors, weights (weights_only-loadable, float32)."""
    sd = {k: v.detach().clone() for k, v in model.state_dict().items()}
    obj = {"format": "momadv2-v1", "config": json.dumps(model.cfg.to_dict()), "state_dict": sd,
           "variants": variants or {}, "meta": json.dumps(meta or {})}
    tmp = path + ".tmp"
    torch.save(obj, tmp)
    os.replace(tmp, path)


def plot_curves(hist, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for stage, a in (("I", ax[0]), ("II", ax[1])):
        h = [r for r in hist if r["stage"] == stage]
        if not h:
            continue
        x = [r["step"] for r in h]
        for k in ("L2@1s", "L2@2s", "L2@3s", "L2avg"):
            a.plot(x, [r[k] for r in h], label=f"val {k}")
        a.plot(x, [r["train_loss"] for r in h], "k--", label="train loss")
        if any("cl_epdms" in r for r in h):  # the closed-loop criterion (planner.closed_loop), right axis
            b = a.twinx()
            c = [r for r in h if "cl_epdms" in r]
            b.plot([r["step"] for r in c], [r["cl_epdms"] for r in c], "o-", color="tab:red", label="closed-loop EPDMS")
            b.set_ylabel("closed-loop EPDMS (network alone)")
            b.legend(loc="upper center")
        a.set_title(f"stage {stage}")
        a.set_xlabel("step")
        a.legend()
        a.grid(alpha=.3)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


# ------------------------------------------------------------------------------------------------
def cache_base(model, ds, bs=512):
    """Frozen baseline outputs per frame: Q_raw (n,N,d), Y_base (n,N,T,2) displacements."""
    model.eval()
    Qs, Ys = [], []
    from tqdm import tqdm

    with torch.no_grad():
        for i in tqdm(range(0, ds.n, bs), desc="cache baseline", leave=False):
            b, _ = ds.batch(torch.arange(i, min(i + bs, ds.n)))
            Q, cls, Y, st = model.base(b)
            Qs.append(Q)
            Ys.append(Y)
    return torch.cat(Qs), torch.cat(Ys)


def window(ds, cache, idx, K, gen, trunc_p=0.3, cur_pose=None):
    """History tensors for frames idx from the cache: slot k-1 = the frame k planning intervals (0.5 s) before.
    cur_pose (B, 3): the current frames' world poses (default: the recorded ones; a perturbed frame's own)."""
    Q, Y = cache
    B = len(idx)
    k = torch.arange(1, K + 1)
    hidx = idx[:, None] - ds.stride[idx][:, None] * k[None]
    present = hidx >= ds.start[idx][:, None]
    # simulated resets / sequence starts: keep only the first n_keep slots
    n_keep = torch.randint(0, K + 1, (B,), generator=gen)
    trunc = torch.rand(B, generator=gen) < trunc_p
    present &= ~trunc[:, None] | (k[None] <= n_keep[:, None])
    hc = hidx.clamp(min=0)
    hist = dict(hist_Q=Q[hc] * present[..., None, None], hist_Y=cumsum(Y[hc]) * present[..., None, None, None],
                hist_cmd=torch.where(present, ds.a["command"][hc], torch.full_like(hc, -1)),
                hist_present=present, hist_chain=present.clone(),
                rel=relative_pose(ds.pose[hc], (ds.pose[idx] if cur_pose is None else cur_pose)[:, None].expand(B, K, 3)))
    return hist


def displaced_pose(pose, d):
    """World poses (B, 3) of frames displaced by d (B, 3) = (dx, dy, dyaw) in their own frames (reframe's convention)."""
    c, s = torch.cos(pose[:, 2]), torch.sin(pose[:, 2])
    return torch.stack([pose[:, 0] + c * d[:, 0] - s * d[:, 1], pose[:, 1] + s * d[:, 0] + c * d[:, 1],
                        pose[:, 2] + d[:, 2]], -1)


def stage2_forward(model, ds, cache, idx, gen, K, train=True, aug=None):
    """Stage II's loss on frames idx. aug (augment's options, or None): the current frames perturbed as in stage I
    (recovery targets), their baseline outputs computed by the frozen stage-I network instead of read from the
    cache; the memory keeps the recorded past frames, seen from the perturbed pose. Why: without it SSM-Q, f_ref
    and FM-Ref only ever learn from the expert's own states, which in closed loop the ego soon leaves."""
    Q, Y = cache
    b_cmd = ds.a["command"][idx]
    fut = ds.future[idx]
    ego = ds.a["ego"][idx].float()
    cur_pose = None
    if aug is not None:
        b, fut = ds.batch(idx)
        b, fut, keep, ego, u = augment(b, fut, gen, return_u=True, **aug)
        cur_pose = displaced_pose(ds.pose[idx], u[:, :3])
        with torch.no_grad():
            Qa, _, Ya, _ = model.base(b, keep)
        Qc, Yc = model.cmd_slice(Qa, b_cmd), model.cmd_slice(Ya, b_cmd)
    else:
        Qc, Yc = model.cmd_slice(Q[idx], b_cmd), model.cmd_slice(Y[idx], b_cmd)
    hist = window(ds, cache, idx, K, gen, trunc_p=0.3 if train else 0.0, cur_pose=cur_pose)
    Qt, cls, Ys, st, info = model.stage2(Qc, Yc, b_cmd, hist, use_ssmq=True, K=K)
    y_gt = disp(fut)
    l_ssm, win, parts = planning_loss(cls, Ys, st, y_gt, ego)
    r = torch.arange(len(idx))
    pick = win if train else cls.argmax(1)
    fm = model.fmref.losses(Qt[r, pick], Ys[r, pick], y_gt)
    c = model.cfg.fmref
    loss = l_ssm + c.lambda_flow * fm["flow"] + c.lambda_fm * fm["fm"]
    return loss, dict(parts, fm=fm["fm"].item(), flow=fm["flow"].item()), (cumsum(Ys[r, pick]), cumsum(fm["y_flow"]), fut)


@torch.no_grad()
def evaluate_stage2(model, ds, cache, idx, K, bs=512):
    model.eval()
    gen = torch.Generator().manual_seed(0)
    e_ssm, e_flow = [], []
    for i in range(0, len(idx), bs):
        torch.manual_seed(0)
        _, _, (ys, yf, fut) = stage2_forward(model, ds, cache, idx[i:i + bs], gen, K, train=False)
        e_ssm.append(torch.linalg.norm(ys - fut[..., :2], dim=-1))
        e_flow.append(torch.linalg.norm(yf - fut[..., :2], dim=-1))
    model.train()
    e, es = torch.cat(e_flow), torch.cat(e_ssm)
    return {"L2@1s": e[:, 1].mean().item(), "L2@2s": e[:, 3].mean().item(), "L2@3s": e[:, 5].mean().item(),
            "L2@6s": e[:, 11].mean().item(), "L2avg": e.mean().item(), "L2avg_ssm": es.mean().item()}


def set_trainable(model, stage, temporal_only=False):
    for n, p in model.named_parameters():
        if stage == "I":
            p.requires_grad = not n.startswith(("ssmq.", "ref_heads.", "traj_res.", "fmref."))
        elif temporal_only:
            p.requires_grad = n.startswith("ssmq.")
        else:
            p.requires_grad = n.startswith(("ssmq.", "ref_heads.", "traj_res.", "fmref."))


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", default="data")
    ap.add_argument("--out", default="planner/checkpoints")
    ap.add_argument("--steps1", type=int, default=12000)
    ap.add_argument("--steps2", type=int, default=3000)
    ap.add_argument("--variant-steps", type=int, default=600, help="stage II steps per temporal-model ablation")
    ap.add_argument("--bs", type=int, default=128)
    ap.add_argument("--lr", type=float, default=1e-3)
    ap.add_argument("--lr2", type=float, default=5e-4)
    ap.add_argument("--d", type=int, default=64)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--eval-every", type=int, default=500)
    ap.add_argument("--ckpt-minutes", type=float, default=3.0)
    ap.add_argument("--speed-recovery", action="store_true",
                    help="speed-perturbation recovery targets and no speed dropout (an experiment; not the shipped recipe)")
    ap.add_argument("--lateral-perturb-m", type=float, default=None,
                    help="range of the ego's lateral displacement in the recovery augmentation (default 0.75 m; an "
                         "experiment: the network alone drifts out of its lane in closed loop)")
    ap.add_argument("--stage2-augment", action="store_true",
                    help="train stage II (SSM-Q, f_ref, FM-Ref) on perturbed frames with recovery targets too, as "
                         "stage I (default: on the expert's recorded frames only)")
    ap.add_argument("--max-minutes", type=float, default=0,
                    help="stage I time budget in minutes, across resumes; the LR schedule follows it (0: no limit)")
    ap.add_argument("--lane-feature", action="store_true",
                    help="give the ego token its offset and heading in its route lane (planner.model.lane_frame); "
                         "with --init, the new input starts at zero so the fine-tune starts from that planner")
    ap.add_argument("--init", default="",
                    help="start from this planner file's weights (e.g. planner/checkpoints/momadv2.pt for a DAgger round)")
    ap.add_argument("--no-dagger", action="store_true", help="leave out the aggregated rounds in DATA/dagger/r*/")
    ap.add_argument("--cl-suite", default="",
                    help="choose checkpoints closed loop: every evaluation point's candidate drives this suite's "
                         "scenarios as the network alone (planner.closed_loop; e.g. suites/dev.toml) and the best "
                         "mean EPDMS is kept, instead of the lowest validation L2 (default: the L2)")
    ap.add_argument("--cl-workers", type=int, default=2, help="processes for the closed-loop runs (default 2)")
    ap.add_argument("--budget-minutes", type=float, default=0,
                    help="this call's time budget (stages I and II): checkpoint and stop, resume by running again (0: none)")
    ap.add_argument("--budget-steps", type=int, default=0,
                    help="this call's budget in optimisation steps (stages I and II), as --budget-minutes (0: none)")
    return ap


class BudgetReached(Exception):
    """This call's budget is spent; the state is checkpointed and the next call resumes from it."""


def lr_at(s, total, base, warm=300, frac_time=0.0):
    """Linear warm-up, then cosine to 2 %; progress is the larger of step and time fractions."""
    if s < warm:
        return base * (s + 1) / warm
    prog = max((s - warm) / max(1, total - warm), frac_time)
    return base * (0.02 + 0.98 * 0.5 * (1 + math.cos(math.pi * min(1.0, prog))))


class Trainer:
    """Stage I (the anchor planner), stage II (SSM-Q and FM-Ref), then the temporal-model ablations;
    resumable from out/last.pt (model, optimiser, stage, step, history, elapsed time budget)."""

    def __init__(self, a, ds: "Dataset", dv: "Dataset"):
        self.a, self.ds, self.dv = a, ds, dv
        self.last = os.path.join(a.out, "last.pt")
        self.vidx = torch.arange(0, dv.n, 3)  # validation subset
        cfg = ModelConfig(d=a.d, lane_feat=a.lane_feature)
        state = None
        if os.path.isfile(self.last):
            state = torch.load(self.last, weights_only=True)
            cfg = ModelConfig.from_dict(json.loads(state["config"]))
            anchors = state["model"]["anchors"].view(3, cfg.M_c, cfg.T, 2)
            print(f"resuming from {self.last}: stage {state['stage']} step {state['step']}", flush=True)
        elif a.init:  # fine-tune a planner file (a DAgger round): its config, anchors and weights
            from planner.agent import load_model

            init_model = load_model(a.init)[0]
            cfg, anchors = init_model.cfg, init_model.anchors.detach().clone().view(3, init_model.cfg.M_c, init_model.cfg.T, 2)
            if a.lane_feature:
                cfg = dataclasses.replace(cfg, lane_feat=True)
            print(f"fine-tuning {a.init}", flush=True)
        else:
            anchors = torch.from_numpy(fit_anchors(ds.future.numpy(), ds.a["command"].numpy(), cfg.M_c, seed=a.seed))
        self.cfg, self.state = cfg, state
        self.model = MomADv2Model(cfg, anchors)
        if state is None and a.init:
            missing, unexpected = self.model.load_state_dict(init_model.state_dict(), strict=False)
            if unexpected or any(not k.startswith("lane_enc.") for k in missing):
                raise SystemExit(f"--init {a.init}: its weights do not fit this model (missing {missing}, "
                                 f"unexpected {unexpected})")
        self.hist, self.stage, self.step, self.variants = [], "I", 0, {}
        if state:
            self.model.load_state_dict(state["model"])
            self.hist, self.stage, self.step = json.loads(state["hist"]), state["stage"], int(state["step"])
            self.variants = state.get("variants", {})
        self.gen = torch.Generator().manual_seed(a.seed + self.step)
        # resumable to the step: the sampler's and torch's RNG and the losses since the last evaluation
        self.recent_losses: list[float] = []
        if state and "rng" in state:
            self.gen.set_state(state["rng"])
            torch.set_rng_state(state["torch_rng"])
            self.recent_losses = [float(x) for x in state["recent_losses"].tolist()]
        self.t_call = time.time()
        self.steps_this_call = 0
        self.elapsed1 = float(state.get("elapsed1", 0.0)) if state else 0.0
        self.t_resume = time.time()
        self.best = self._best_so_far(self.stage)
        self.aug2 = dict(speed_recovery=a.speed_recovery, lateral_m=a.lateral_perturb_m) if a.stage2_augment else None

    def _best_so_far(self, stage: str) -> float:
        """The stage's best criterion so far, as a loss (lower is better): the validation L2, or minus the
        closed-loop EPDMS with --cl-suite."""
        rows = [r for r in self.hist if r["stage"] == stage]
        if self.a.cl_suite:
            return min([-r["cl_epdms"] for r in rows if "cl_epdms" in r] or [float("inf")])
        return min([r["L2avg"] for r in rows] or [float("inf")])

    def _criterion(self, m: dict, stage: str, step: int, variants=None) -> float:
        """Add the closed-loop score of the current weights to the evaluation row m (with --cl-suite) and
        return the criterion to minimise."""
        if not self.a.cl_suite:
            return m["L2avg"]
        from planner.closed_loop import score_checkpoint

        path = os.path.join(self.a.out, "cl", f"stage{stage}_{step:05d}.pt")
        os.makedirs(os.path.dirname(path), exist_ok=True)
        save_planner(self.model, path, variants, meta=dict(stage=stage, step=step, **m))
        s = score_checkpoint(path, self.a.cl_suite, None, self.a.cl_workers)
        m.update(s.as_dict())
        return -s.epdms

    def score_init(self) -> None:
        """With --init and --cl-suite: the starting planner's closed-loop score, once, as the row to beat."""
        if not (self.a.cl_suite and self.a.init) or any(r["stage"] == "init" for r in self.hist):
            return
        from planner.closed_loop import score_checkpoint

        s = score_checkpoint(self.a.init, self.a.cl_suite, None, self.a.cl_workers)
        self.hist.append(dict(stage="init", step=0, **s.as_dict()))
        print(f"[init] closed-loop EPDMS {s.epdms:.3f} ({s.ended_early} of {s.runs} runs ended early)", flush=True)

    def make_opt(self, stage, lr, temporal_only=False):
        set_trainable(self.model, stage, temporal_only)
        params = [p for p in self.model.parameters() if p.requires_grad]
        return torch.optim.AdamW(params, lr=lr, weight_decay=1e-4)

    def checkpoint(self, opt, stage, step):
        obj = {"elapsed1": self.elapsed1 + (time.time() - self.t_resume if stage == "I" else 0.0),
               "config": json.dumps(self.cfg.to_dict()), "model": self.model.state_dict(), "opt": opt.state_dict(),
               "stage": stage, "step": step, "hist": json.dumps(self.hist), "variants": self.variants,
               "rng": self.gen.get_state(), "torch_rng": torch.get_rng_state(),
               "recent_losses": torch.tensor(self.recent_losses, dtype=torch.float64)}
        torch.save(obj, self.last + ".tmp")
        os.replace(self.last + ".tmp", self.last)

    def _spent(self) -> bool:
        """This call's budget (--budget-steps / --budget-minutes) is used up."""
        self.steps_this_call += 1
        a = self.a
        return bool((a.budget_steps and self.steps_this_call >= a.budget_steps)
                    or (a.budget_minutes and time.time() - self.t_call > a.budget_minutes * 60))

    def stage1(self) -> None:
        from tqdm import tqdm

        a, model, ds = self.a, self.model, self.ds
        opt = self.make_opt("I", a.lr)
        if self.state and self.state["stage"] == "I":
            opt.load_state_dict(self.state["opt"])
        t_ck = time.time()
        run_loss = self.recent_losses
        bar = tqdm(range(self.step, a.steps1), initial=self.step, total=a.steps1, desc="stage I")
        for step in bar:
            el = self.elapsed1 + time.time() - self.t_resume
            for g in opt.param_groups:
                g["lr"] = lr_at(step, a.steps1, a.lr, frac_time=el / (a.max_minutes * 60) if a.max_minutes else 0.0)
            idx = torch.randint(0, ds.n, (a.bs,), generator=self.gen)
            b, fut = ds.batch(idx)
            b, fut, keep, ego_true = augment(b, fut, self.gen, speed_recovery=a.speed_recovery,
                                             lateral_m=a.lateral_perturb_m)
            Q, cls, Y, st = model.base(b, keep)
            cmd = b["command"]
            loss, _, parts = planning_loss(model.cmd_slice(cls, cmd), model.cmd_slice(Y, cmd), st, disp(fut), ego_true)
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), 10.0)
            opt.step()
            run_loss.append(loss.item())
            bar.set_postfix(loss=f"{np.mean(run_loss[-50:]):.3f}", reg=f"{parts['reg']:.2f}")
            done = step + 1
            if done % a.eval_every == 0 or done == a.steps1:
                m = evaluate_stage1(model, self.dv, self.vidx)
                crit = self._criterion(m, "I", done)
                self.hist.append(dict(stage="I", step=done, train_loss=float(np.mean(run_loss[-a.eval_every:])), **m))
                run_loss.clear()
                bar.write(f"[stage I {done}] " + " ".join(f"{k}={v:.3f}" for k, v in m.items()))
                if crit < self.best:
                    self.best = crit
                    save_planner(model, os.path.join(a.out, "best_stage1.pt"), meta=dict(stage="I", step=done, **m))
                plot_curves(self.hist, os.path.join(a.out, "curves.png"))
            if time.time() - t_ck > a.ckpt_minutes * 60 or done == a.steps1:
                self.checkpoint(opt, "I", done)
                t_ck = time.time()
            if a.max_minutes and self.elapsed1 + time.time() - self.t_resume > a.max_minutes * 60:
                bar.write("stage I: time budget reached")
                self.checkpoint(opt, "I", done)
                break
            if self._spent() and done < a.steps1:
                self.checkpoint(opt, "I", done)
                raise BudgetReached(f"stage I step {done}")
        self.stage, self.step = "II", 0
        self.recent_losses.clear()
        best_path = os.path.join(a.out, "best_stage1.pt")
        if os.path.isfile(best_path):  # stage II starts from the best baseline
            model.load_state_dict(torch.load(best_path, weights_only=True)["state_dict"])
        model.ref_heads.load_state_dict(model.heads.state_dict())  # f_ref initialised from the baseline heads
        self.best = float("inf")
        self.checkpoint(self.make_opt("II", a.lr2), "II", 0)

    def stage2(self) -> None:
        from tqdm import tqdm

        a, model, ds = self.a, self.model, self.ds
        K = self.cfg.ssmq.K
        self.cache_tr, self.cache_va = cache_base(model, ds), cache_base(model, self.dv)
        if self.step >= a.steps2:
            return
        opt = self.make_opt("II", a.lr2)
        if self.state and self.state["stage"] == "II" and self.step > 0:
            opt.load_state_dict(self.state["opt"])
        t_ck = time.time()
        run_loss = self.recent_losses
        bar = tqdm(range(self.step, a.steps2), initial=self.step, total=a.steps2, desc="stage II")
        for step in bar:
            for g in opt.param_groups:
                g["lr"] = lr_at(step, a.steps2, a.lr2, warm=100)
            idx = torch.randint(0, ds.n, (a.bs,), generator=self.gen)
            loss, parts, _ = stage2_forward(model, ds, self.cache_tr, idx, self.gen, K, aug=self.aug2)
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_([p for p in model.parameters() if p.requires_grad], 10.0)
            opt.step()
            run_loss.append(loss.item())
            bar.set_postfix(loss=f"{np.mean(run_loss[-50:]):.3f}", fm=f"{parts['fm']:.3f}")
            done = step + 1
            if done % a.eval_every == 0 or done == a.steps2:
                m = evaluate_stage2(model, self.dv, self.cache_va, self.vidx, K)
                crit = self._criterion(m, "II", done, self.variants)
                self.hist.append(dict(stage="II", step=done, train_loss=float(np.mean(run_loss[-a.eval_every:])), **m))
                run_loss.clear()
                bar.write(f"[stage II {done}] " + " ".join(f"{k}={v:.3f}" for k, v in m.items()))
                plot_curves(self.hist, os.path.join(a.out, "curves.png"))
                if crit < self.best:
                    self.best = crit
                    save_planner(model, os.path.join(a.out, "momadv2.pt"), self.variants,
                                 meta=dict(stage="II", step=done, **m))
            if time.time() - t_ck > a.ckpt_minutes * 60 or done == a.steps2:
                self.checkpoint(opt, "II", done)
                t_ck = time.time()
            if self._spent() and done < a.steps2:
                self.checkpoint(opt, "II", done)
                raise BudgetReached(f"stage II step {done}")
        self.step = a.steps2

    def temporal_variants(self) -> None:
        """Each other temporal model of SSM-Q trained on the best stage-II weights (the paper's ablation)."""
        from tqdm import tqdm

        from planner.ssmq import SSMQ

        a, model, cfg = self.a, self.model, self.cfg
        K = cfg.ssmq.K
        model.load_state_dict(torch.load(os.path.join(a.out, "momadv2.pt"), weights_only=True)["state_dict"])
        main_ssmq = {k: v.clone() for k, v in model.ssmq.state_dict().items()}
        for kind in TEMPORAL_MODELS:
            if kind == cfg.ssmq.temporal or kind in self.variants or a.variant_steps <= 0:
                continue
            vcfg = ModelConfig.from_dict(cfg.to_dict()).ssmq
            vcfg.temporal = kind
            model.ssmq = SSMQ(cfg.d, vcfg, K_max=cfg.ssmq.K)
            opt = self.make_opt("II", a.lr2, temporal_only=True)
            for s in tqdm(range(a.variant_steps), desc=f"temporal={kind}"):
                for g in opt.param_groups:
                    g["lr"] = lr_at(s, a.variant_steps, a.lr2, warm=50)
                idx = torch.randint(0, self.ds.n, (a.bs,), generator=self.gen)
                loss, _, _ = stage2_forward(model, self.ds, self.cache_tr, idx, self.gen, K, aug=self.aug2)
                opt.zero_grad()
                loss.backward()
                opt.step()
            m = evaluate_stage2(model, self.dv, self.cache_va, self.vidx, K)
            print(f"[temporal={kind}] " + " ".join(f"{k}={v:.3f}" for k, v in m.items()), flush=True)
            self.variants[kind] = {k: v.detach().clone() for k, v in model.ssmq.state_dict().items()}
            model.ssmq = SSMQ(cfg.d, cfg.ssmq, K_max=cfg.ssmq.K)
            model.ssmq.load_state_dict(main_ssmq)
            self.checkpoint(opt, "II", self.step)

    def finish(self) -> None:
        out = self.a.out
        meta = torch.load(os.path.join(out, "momadv2.pt"), weights_only=True)["meta"]
        save_planner(self.model, os.path.join(out, "momadv2.pt"), self.variants, meta=json.loads(meta))
        with open(os.path.join(out, "history.json"), "w") as f:
            json.dump(self.hist, f, indent=1)


def main(argv=None) -> int:
    a = _parser().parse_args(argv)
    if a.cl_suite:  # a bad suite is one line now, not a crash at the first evaluation minutes into training
        from cosim.batch.suite import load_suite
        from cosim.errors import InputError

        try:
            load_suite(a.cl_suite)
        except InputError as e:
            print(f"planner.train: --cl-suite: {e}", file=sys.stderr)
            return 2
    torch.set_num_threads(a.threads)
    torch.manual_seed(a.seed)
    np.random.seed(a.seed)
    os.makedirs(a.out, exist_ok=True)
    t_start = time.time()
    tr, va = load_split(a.data, "train"), load_split(a.data, "val")
    if tr and not a.no_dagger:
        from planner.dagger import load_rounds

        agg = load_rounds(a.data)
        if agg:
            print(f"+ {sum(len(s['future']) for s in agg)} aggregated (DAgger) frames from {a.data}/dagger/", flush=True)
        tr += agg
    if not tr or not va:
        print(f"planner.train: no data in {a.data}/train or {a.data}/val (run `make data` first)", file=sys.stderr)
        return 2
    ds, dv = Dataset(tr), Dataset(va)
    del tr, va
    print(f"train frames {ds.n}, val frames {dv.n}", flush=True)
    t = Trainer(a, ds, dv)
    try:
        t.score_init()
        if t.stage == "I":
            t.stage1()
        t.stage2()
    except BudgetReached as e:
        print(f"planner.train: this call's budget is spent at {e}; checkpointed in {t.last}, run again to resume")
        return 0
    t.temporal_variants()
    t.finish()
    print(f"done in {(time.time() - t_start) / 60:.1f} min; planner file {os.path.join(a.out, 'momadv2.pt')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
