"""NAVSIM's two-stage ego controller (LQR tracker + kinematic bicycle), batched numpy."""

from cosim.control.bicycle import BicycleConfig, propagate
from cosim.control.lqr import LQRConfig, ReferenceProfiles, fit_reference_profiles, lqr_control
from cosim.control.simulate import bicycle_step_s, interpolate_poses, plan_to_reference, plans_to_reference, simulate
from cosim.control.state import N_STATE, StateIndex, make_state, make_states

__all__ = [
    "BicycleConfig",
    "bicycle_step_s",
    "LQRConfig",
    "N_STATE",
    "ReferenceProfiles",
    "StateIndex",
    "fit_reference_profiles",
    "interpolate_poses",
    "lqr_control",
    "make_state",
    "make_states",
    "plan_to_reference",
    "plans_to_reference",
    "propagate",
    "simulate",
]
