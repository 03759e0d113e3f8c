"""The controller for one ego: LQR tracker + kinematic bicycle on Python floats.

The closed loop tracks one plan at 10 Hz; numpy's per-call overhead on arrays of one vehicle cost
~0.2 ms a step. :class:`SingleTracker` holds one plan's reference (fitted once per plan by the
batched :func:`~cosim.control.lqr.fit_reference_profiles`, its per-step share by
:class:`~cosim.control.lqr.TrackingReference`) as floats and steps it with the float loop the rule
selection tracks small batches with (:func:`~cosim.control.simulate.track_float_steps`: the batched
tracker's operations in its order), so its states are bit-identical to the batched tracker's
(tests/control/test_single.py). The state it returned last is carried on as floats (its tangent of the
steering angle included): a step reads nothing back from the array it is handed when that is the one it made.
"""

from __future__ import annotations

import numpy as np

from cosim.control.bicycle import BicycleConfig
from cosim.control.lqr import LQRConfig, ReferenceProfiles, TrackingReference
from cosim.control.simulate import float_constants, float_state, track_float_steps


class SingleTracker:
    """One plan's reference (T+1 poses at dt_s) and its fitted profiles, tracked step by step."""

    def __init__(self, ref_poses: np.ndarray, profiles: ReferenceProfiles, lqr: LQRConfig = LQRConfig(),
                 bicycle: BicycleConfig = BicycleConfig()):
        ref = np.asarray(ref_poses, dtype=np.float64).reshape(-1, 3)
        self._tr = TrackingReference(ref[None], profiles, lqr)  # the reference's share, as the batched tracker has it
        tr = self._tr
        self._ref = [a[:, 0].tolist() for a in (tr.x, tr.y, tr.heading, tr.sin, tr.cos, tr.v_ref, tr.k0, tr.k1,
                                                 tr.ka, tr.kb, tr.kc)]
        self.lqr, self.bic = lqr, bicycle
        self._consts: dict[float, tuple] = {}  # per bicycle step
        self._last: np.ndarray | None = None  # the state returned last, and its floats
        self._fs: list = []

    def step(self, state: np.ndarray, k: int, dt_s: float) -> np.ndarray:
        """The state (11,) after one step of dt_s tracking reference step k (read-only: the rollout's log and
        the planner's observation hold it as it is)."""
        consts = self._consts.get(dt_s)
        if consts is None:
            consts = self._consts[dt_s] = float_constants(self._tr, dt_s, self.lqr, self.bic)
        if state is not self._last:
            self._fs = float_state(np.asarray(state, dtype=np.float64).tolist())
        out = np.array(track_float_steps(consts, self._ref, self._fs, (k,))[0])
        out.flags.writeable = False  # the floats carried on are this array's: nobody may change it behind them
        self._last = out
        return out
