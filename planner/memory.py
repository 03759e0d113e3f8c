"""SSM-Q's online planning memory (paper eq. 1): a token-keyed FIFO of K frames, read before write, with the
paper's reset rules. Torch-free: `read` gives numpy arrays (the numpy engine's input); planner.ssmq's
subclass gives the same as torch tensors (training, the torch engine, the diagnostics)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# SSM-Q's two ablation axes (the paper's memory-strategy and temporal-model tables)
MEMORY_STRATEGIES = ("none", "naive", "command", "continuity", "alignment", "full")
TEMPORAL_MODELS = ("mlp", "gru", "lstm", "transformer", "vssm", "ssm")


@dataclass
class MemoryEntry:
    chi: int
    prev: int
    time_s: float
    cmd: int
    Q_raw: object  # (N, d) raw planning queries (numpy or torch)
    Y_base: object  # (N, T, 2) baseline trajectories, cumulative, own ego frame
    pose: np.ndarray  # (3,) world


def relative_pose(pose_hist: np.ndarray, pose_cur: np.ndarray) -> np.ndarray:
    """T_{t<-t-k}: historical ego poses (..., 3) expressed in the current ego frame, float32 (as the torch
    engine computes it: planner.ssmq.relative_pose)."""
    ph, pc = np.asarray(pose_hist, np.float32), np.asarray(pose_cur, np.float32)
    d = ph[..., :2] - pc[..., :2]
    c, s = np.cos(pc[..., 2]), np.sin(pc[..., 2])
    dh = ph[..., 2] - pc[..., 2]
    dyaw = np.arctan2(np.sin(dh), np.cos(dh))
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1], dyaw], -1).astype(np.float32)


class PlanningMemory:
    """Token-keyed FIFO of K entries (eq. 1), read before write, with the paper's reset rules."""

    def __init__(self, K: int = 4, dt_frame: float = 0.5, check_continuity: bool = True, tol_s: float = 0.05):
        self.K, self.dt_frame, self.check, self.tol = K, dt_frame, check_continuity, tol_s
        self.entries: list[MemoryEntry] = []  # newest first
        self.resets = 0

    def reset(self) -> None:
        self.entries.clear()
        self.resets += 1

    def _slots(self, chi: int, prev: int, time_s: float) -> tuple[list, list, list]:
        """Apply the reset rules for the current frame, then (slots, entries, chain links) to read."""
        if prev < 0:  # sequence start
            self.reset()
        elif self.check and self.entries:
            last = self.entries[0]
            if last.chi != prev or abs((time_s - last.time_s) - self.dt_frame) > self.tol:
                self.reset()  # missing predecessor / wrong frame interval
        want = prev  # prev^k(chi_t)
        ok = True
        slots, used, links = [], [], []
        for i, e in enumerate(self.entries[:self.K]):
            if e.chi == chi:  # the current frame never retrieves itself
                ok = False
                continue
            ok = ok and e.chi == want
            want = e.prev
            slots.append(i)
            used.append(e)
            links.append(ok)
        return slots, used, links

    def read(self, chi: int, prev: int, time_s: float, pose: np.ndarray, N: int, d: int, T: int) -> dict:
        """Arrays for SSM-Q at batch 1 (numpy, float32): hist_Q (1, K, N, d), hist_Y (1, K, N, T, 2), hist_cmd,
        hist_present, hist_chain (1, K), rel (1, K, 3)."""
        slots, used, links = self._slots(chi, prev, time_s)
        K = self.K
        out = dict(hist_Q=np.zeros((1, K, N, d), np.float32), hist_Y=np.zeros((1, K, N, T, 2), np.float32),
                   hist_cmd=np.full((1, K), -1, np.int64), hist_present=np.zeros((1, K), bool),
                   hist_chain=np.zeros((1, K), bool), rel=np.zeros((1, K, 3), np.float32))
        if slots:
            out["hist_Q"][0, slots] = np.stack([np.asarray(e.Q_raw) for e in used])
            out["hist_Y"][0, slots] = np.stack([np.asarray(e.Y_base) for e in used])
            out["hist_cmd"][0, slots] = [e.cmd for e in used]
            out["hist_present"][0, slots] = True
            out["hist_chain"][0, slots] = links
            out["rel"][0, slots] = self._relative(np.stack([np.asarray(e.pose, float) for e in used]), pose)
        return out

    def _relative(self, poses: np.ndarray, pose: np.ndarray) -> np.ndarray:
        """(n, 3) historical world poses in the current ego frame (float32)."""
        return relative_pose(poses, pose)

    def write(self, entry: MemoryEntry) -> None:
        self.entries.insert(0, entry)
        del self.entries[self.K:]
