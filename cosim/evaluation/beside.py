"""The rollout scored beside it, in the expert reference's process (cosim.expert_reference), and its tail shared.

The child receives the rollout's log as it grows (cosim.log_stream) and plans each frame's EP reference once the
frame exists, then scores the expert's verdicts and both views once the frame's 4 s window is complete. Any batching
gives the in-process scoring's bits (every batched computation is row by row: cosim.arrays.row_product), so nothing
waits for a whole block. When the rollout ends, what is left is shared (`Split`): the child claims chunks from the
front, the rollout's process (`score_tail`) from the back, until they meet; `joined` puts the two parts together.
"""

from __future__ import annotations

import queue

import numpy as np

from cosim.forkshare import ForkLock, shared_ints
from cosim.scoring.config import ScorerConfig

# the scoring's modules are imported where they are used: the expert reference's process is forked (with a Split)
# before the rollout's process has imported them, and imports them itself while the rollout's process starts up

REF_MIN_FRAMES = 4  # EP reference plans beside the rollout, planned once this many frames wait (fewer: per-call cost)
CHUNK = 16  # frames planned or scored per call (per frame at 16: 8.2 ms of references, 4.3 of views; at 4: 12.8, 6.4)
MIN_CHUNK = 4  # near the meeting point claims shrink to a third of what is left, not below this


class Split:
    """Which process scores which frames once the rollout has ended: the child takes chunks from the front
    (`lo`: the frames whose EP references it plans), the rollout's process from the back (`hi`), under one
    lock, until they meet. With a cheap planner the child is the slower process (the expert's rollout, then
    every reference): the parent, which would only wait, takes half of what is left."""

    OPEN = 1 << 62  # hi before the rollout has ended

    def __init__(self):  # before the fork: the child shares both
        self._lock, self._v = ForkLock(), shared_ints([0, self.OPEN])  # lo, hi

    @staticmethod
    def _size(lo: int, hi: int) -> int:
        """A claim's frames: CHUNK, down to a third of what is left near the end (the two finish together)."""
        return CHUNK if hi == Split.OPEN else min(CHUNK, max(MIN_CHUNK, (hi - lo) // 3))

    def front(self, upto: int) -> int:
        """The child claims the next frames up to `upto` (never the parent's): the new front."""
        with self._lock:
            lo, hi = self._v
            self._v[0] = max(lo, min(upto, hi, lo + self._size(lo, hi)))
            return self._v[0]

    def back(self, n: int) -> tuple[int, int] | None:
        """The parent claims the last frames still free among the first n: (start, stop) or None."""
        with self._lock:
            hi = min(self._v[1], n)
            lo = max(self._v[0], hi - self._size(self._v[0], hi))
            self._v[1] = min(hi, lo)
            return (lo, hi) if lo < hi else None


def score_beside(m, inbox, expert, split: Split, defer: bool = False) -> dict | None:
    """Score the streamed rollout as it goes: each frame's EP reference once the frame exists (its inputs are the
    frame's own), its expert verdicts and both views once its 4 s window is complete; at the end, what is left
    shared with the rollout's process (`split`: this returns the frames before the meeting point, "split").
    None when the stream broke off. Any batching gives the scoring's own bits (every batched computation is row
    by row, see cosim.arrays.row_product). defer: nothing before the end (tests: the parent takes a share)."""
    from cosim.evaluation.frames import ExpertVerdicts, ReferencePlanner, concat_blocks, concat_verdicts, frame_inputs, score_frame_block
    from cosim.log_stream import apply_delta

    cfg = ScorerConfig()
    log = verdicts = layers = planner = None
    refs, parts, blocks = [], [], []
    n_views = 0  # frames whose views are scored (a prefix of the log's frames, as the scoring's)

    def plannable() -> int:
        """The log's frames early enough for a whole window within the nominal duration (a prefix): the later
        ones are never scored, so their references are not planned."""
        if not log.nominal_s:
            return len(log.frames)
        last = round(log.nominal_s / cfg.dt_s)
        return sum(f.step + cfg.n_samples - 1 <= last for f in log.frames)

    def plan_refs(upto: int) -> bool:
        """One chunk of references up to frame `upto`, claimed first (the parent may own the rest): any planned."""
        stop = split.front(upto) if len(refs) < upto else 0
        if stop <= len(refs):
            return False
        refs.extend(planner([frame_inputs(log, f, f.step) for f in log.frames[len(refs):stop]]))
        return True

    def score_views(upto: int) -> bool:
        """One chunk of verdicts and views up to frame `upto` (of the frames with references): any scored."""
        nonlocal n_views
        stop = min(upto, len(refs), n_views + CHUNK)
        if stop <= n_views:
            return False
        frames = log.frames[n_views:stop]
        parts.append(verdicts.at(np.asarray(log.progress_m, float)[[f.step for f in frames]]))
        blocks.append(score_frame_block(log, m, layers, frames, [f.plan_poses for f in frames], refs[n_views:stop], cfg))
        n_views = stop
        return True

    while True:
        msgs = [inbox.get()]  # and whatever else has arrived meanwhile: one batch for all of it
        while msgs[-1] is not None and msgs[-1][0] == "data":
            try:
                msgs.append(inbox.get_nowait())
            except queue.Empty:
                break
        for msg in msgs:
            if msg is None:  # the rollout's process closed the stream without an end: nothing to trust
                return None
            if msg[0] == "data":
                log = apply_delta(log, msg[1], msg[2])
        end = msg[0] == "end"
        if log is None or end and msg[1] is None:
            return None
        if defer and not end:
            continue
        if layers is None:
            planner, verdicts = ReferencePlanner(m, log.route, log.seed, cfg), ExpertVerdicts(expert, m, log.route, cfg)
            layers = planner.pdm.layers  # scoring_map(m, log.route), once for both
        # the frames with a whole window so far (at the end: the scored ones, as the rollout's process counts them)
        n_whole = msg[1] if end else sum(f.step + cfg.n_samples - 1 < len(log.ego) for f in log.frames)
        if n_whole < n_views or n_whole > len(log.frames):
            return None
        if end:  # chunk by chunk until the parent's share begins, views before the next claim (claims come late)
            while score_views(n_whole) or plan_refs(n_whole):
                pass
            cut = min(len(refs), n_whole)  # the parent scores [cut, n_whole)
            if n_views != cut:
                return None
            parts.append(verdicts.at(np.asarray(log.progress_m, float)[[f.step for f in log.frames[cut:n_whole]]]))
            return {"references": refs[:cut], "verdicts": concat_verdicts(parts), "split": cut,
                    "blocks": concat_blocks(blocks) if blocks else None}
        n_plan = plannable()
        while (n_whole - n_views >= 2 and score_views(n_whole)) or \
                ((n_plan - len(refs) >= REF_MIN_FRAMES or n_whole - n_views >= 2) and plan_refs(max(n_plan, n_whole))):
            pass


def joined(beside: dict, tail: list, n: int) -> dict | None:
    """The child's frames [0, split) and this process's [split, n) as one; None where they do not meet."""
    from cosim.evaluation.frames import concat_blocks

    starts = [beside["split"]] + [a + len(r) for a, r, _ in tail]
    if [a for a, _, _ in tail] != starts[:-1] or starts[-1] != n:
        return None
    blocks = ([beside["blocks"]] if beside["blocks"] is not None else []) + [b for _, _, b in tail]
    return {"references": beside["references"] + [r for _, rs, _ in tail for r in rs], "verdicts": beside["verdicts"],
            "blocks": concat_blocks(blocks) if blocks else None, "split": beside["split"]}


def score_tail(log, m, split: Split, share: tuple[int, int], n: int) -> list:
    """The rollout's process's share of the last frames of `log` (its first n scored), chunks claimed from the back
    while the child works from the front, starting with `share`: [(start, references, views block)] in frame order."""
    from cosim.evaluation.frames import ReferencePlanner, frame_inputs, score_frame_block

    cfg = ScorerConfig()
    plan, out = ReferencePlanner(m, log.route, log.seed, cfg), []
    layers = plan.pdm.layers  # scoring_map(m, log.route)
    while share is not None:
        frames = log.frames[share[0]:share[1]]
        refs = plan([frame_inputs(log, f, f.step) for f in frames])
        out.append((share[0], refs, score_frame_block(log, m, layers, frames, [f.plan_poses for f in frames], refs, cfg)))
        share = split.back(n)
    return out[::-1]
