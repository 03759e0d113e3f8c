"""The controller for one ego: LQR tracker + kinematic bicycle on Python floats.

The closed loop tracks one plan at 10 Hz; numpy's per-call overhead on arrays of one vehicle cost
~0.2 ms a step. :class:`SingleTracker` holds one plan's reference (fitted once per plan by the
batched :func:`~cosim.control.lqr.fit_reference_profiles`, its per-step share by
:class:`~cosim.control.lqr.TrackingReference`, or for a plan its planner has just tracked among its proposals that
proposal's share: :meth:`SingleTracker.for_plan`) as floats and steps it with the float loop the rule
selection tracks small batches with (:func:`~cosim.control.simulate.track_float_steps`: the batched
tracker's operations in its order), so its states are bit-identical to the batched tracker's
(tests/control/test_single.py). The state it returned last is carried on as floats (its tangent of the
steering angle included): a step reads nothing back from the array it is handed when that is the one it made.
"""

from __future__ import annotations

import numpy as np

from cosim.control.bicycle import BicycleConfig
from cosim.control.lqr import LQRConfig, ReferenceProfiles, TrackingReference, fit_reference_profiles
from cosim.control.simulate import float_constants, float_state, recent_tracking, track_float_steps


class SingleTracker:
    """One plan's reference (T+1 poses at dt_s) and its fitted profiles, tracked step by step.

    chunk_steps: steps computed together when a step is asked for (the rollout's steps per plan). The states
    along a plan depend on nothing but the plan and the state it starts from, so the next chunk_steps - 1 are
    handed out as asked, as long as each step is asked with the state returned before it: one warm pass of the
    loop per plan instead of one pass a step with SUMO's step in between, which leaves it cold (the rollout's
    controller 42-55 -> 26-33 us a step, measured; ~16 us for one warm step in process). The same bits either
    way (tests/control/test_single.py)."""

    def __init__(self, ref_poses: np.ndarray, profiles: ReferenceProfiles | None, lqr: LQRConfig = LQRConfig(),
                 bicycle: BicycleConfig = BicycleConfig(), chunk_steps: int = 1,
                 tracking: tuple[TrackingReference, int] | None = None):
        ref = np.asarray(ref_poses, dtype=np.float64).reshape(-1, 3)
        # the reference's share, as the batched tracker has it: its own, or (share, column) of a batch that has it
        tr, j = (TrackingReference(ref[None], profiles, lqr), 0) if tracking is None else tracking
        self._tr = tr
        self._ref = [a[:, j].tolist() for a in (tr.x, tr.y, tr.heading, tr.sin, tr.cos, tr.v_ref, tr.k0, tr.k1,
                                                 tr.ka, tr.kb, tr.kc)]
        self._k_max = ref.shape[0] - 2  # the last reference step; later steps track it again, as the rollout asks
        self.lqr, self.bic = lqr, bicycle
        self._chunk = max(int(chunk_steps), 1)
        self._consts: dict[float, tuple] = {}  # per bicycle step
        self._ahead: list = []  # [(k, dt_s, state), ...] computed, not yet asked for (in order)
        self._last: np.ndarray | None = None  # the state returned last
        self._end: np.ndarray | None = None  # the last state computed; self._fs are its floats

    @classmethod
    def for_plan(cls, ref_poses: np.ndarray, dt_s: float, lqr: LQRConfig = LQRConfig(),
                 bicycle: BicycleConfig = BicycleConfig(), chunk_steps: int = 1) -> "SingleTracker":
        """The tracker of a plan's reference (T+1, 3) at dt_s: the share the planner's own tracking of it prepared
        where it has one (cosim.control.simulate.recent_tracking), else fitted now; the same bits either way."""
        found = recent_tracking(ref_poses, dt_s, lqr)
        if found is not None:
            return cls(ref_poses, None, lqr, bicycle, chunk_steps, tracking=found)
        ref = np.asarray(ref_poses, dtype=np.float64).reshape(1, -1, 3)
        return cls(ref[0], fit_reference_profiles(ref, dt_s, lqr), lqr, bicycle, chunk_steps)

    def step(self, state: np.ndarray, k: int, dt_s: float) -> np.ndarray:
        """The state (11,) after one step of dt_s tracking reference step k (read-only: the rollout's log and
        the planner's observation hold it as it is, and the states computed ahead start from it)."""
        if self._ahead and state is self._last and self._ahead[0][:2] == (k, dt_s):
            out = self._ahead.pop(0)[2]
            self._last = out
            return out
        consts = self._consts.get(dt_s)
        if consts is None:
            consts = self._consts[dt_s] = float_constants(self._tr, dt_s, self.lqr, self.bic)
        if state is not self._end:
            self._fs = float_state(np.asarray(state, dtype=np.float64).tolist())
        ks = [min(k + j, self._k_max) if k <= self._k_max else k for j in range(self._chunk)]
        outs = []
        for row in track_float_steps(consts, self._ref, self._fs, ks):
            out = np.array(row)
            out.flags.writeable = False  # the states ahead and the floats carried on are this array's
            outs.append(out)
        self._ahead = [(kk, dt_s, o) for kk, o in zip(ks[1:], outs[1:])]
        self._last, self._end = outs[0], outs[-1]
        return outs[0]
