"""Every constant of the NAVSIM PDMS (v1.1) / EPDMS (v2.2) scorer, in one frozen dataclass.

Section numbers (§) refer to ``/work/shared/spec/navsim-metrics.md``. Units are in the field names.
The defaults reproduce NAVSIM; change a field only to run a deliberate variant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cosim.vehicle import PACIFICA


@dataclass(frozen=True)
class ScorerConfig:
    # --- time base (§2.1): 41 samples at 0.1 s ---------------------------------------------------
    dt_s: float = 0.1
    horizon_steps: int = 40  # samples t = 0..horizon_steps

    # --- ego footprint (§2.2, Pacifica); rear axle -> box centre along the heading ---------------
    ego_length_m: float = PACIFICA.length_m  # 5.176
    ego_width_m: float = PACIFICA.width_m  # 2.297
    ego_rear_axle_to_center_m: float = PACIFICA.rear_axle_to_center_m  # 1.461

    # --- NC (§4.1) -------------------------------------------------------------------------------
    nc_stopped_speed_mps: float = 0.05  # ego (get_collision_type) and track (is_track_stopped), <=
    nc_agent_value: float = 0.0  # at-fault collision with VEHICLE / PEDESTRIAN / BICYCLE
    nc_static_object_value: float = 0.5  # at-fault collision with any other object type
    behind_angle_deg: float = 150.0  # nuPlan is_agent_behind: relative angle > this (NC, TTC)
    ahead_angle_deg: float = 30.0  # nuPlan is_agent_ahead: relative angle < this (TTC)
    collision_narrow_phase: str = "fcl"  # box-box decider (cosim.geometry.collision): "fcl" or "sat"

    # --- EP (§4.3) -------------------------------------------------------------------------------
    ep_min_progress_m: float = 5.0  # normaliser must exceed this, else EP = 1 (v1.1: 0 where M = 0)

    # --- TTC (§4.4) ------------------------------------------------------------------------------
    ttc_horizon_window_s: float = 1.0  # future_collision_horizon_window
    ttc_offset_stride_steps: int = 3  # offsets arange(0, window/0.1, 3) = 0, 3, 6, 9 steps
    ttc_stopped_speed_mps: float = 0.005  # ego speed < this: the pair is skipped (strict)

    # --- comfort C (§4.5, v1.1) and HC (§5.4, v2) ------------------------------------------------
    comfort_min_lon_accel_mps2: float = -4.05  # strict: -4.05 < a_lon < 2.40
    comfort_max_lon_accel_mps2: float = 2.40
    comfort_max_abs_lat_accel_mps2: float = 4.89
    comfort_max_abs_jerk_mps3: float = 8.37
    comfort_max_abs_lon_jerk_mps3: float = 4.13
    comfort_max_abs_yaw_accel_radps2: float = 1.93
    comfort_max_abs_yaw_rate_radps: float = 0.95
    comfort_round_decimals: int = 8  # every signal is rounded before comparing
    sg_polyorder: int = 2  # Savitzky-Golay polynomial order (acc, jerk, yaw rate)
    sg_yaw_window: int = 5  # yaw rate / yaw accel derivative window (the passed n is not forwarded)
    sg_yaw_accel_polyorder: int = 3  # comfort (C, HC) yaw acceleration
    sg_accel_window: int = 8  # v2 acceleration smoothing; also the jerk pre-smoothing in v1.1 and v2
    sg_v2_jerk_window: int = 15  # v2 jerk derivative window (min(15, n)); v1.1 uses n
    # v1.1 uses window = n (whole sequence) for acc smoothing and the jerk derivative (§4.5 table).

    # --- DDC (§5.1; v1 variant §4.6 without the intersection exclusion) -------------------------
    ddc_horizon_s: float = 1.0  # window of int(1.0/0.1) = 10 steps -> 11 increments
    ddc_compliance_m: float = 2.0  # D < 2 -> 1
    ddc_violation_m: float = 6.0  # 2 <= D < 6 -> 0.5, else 0

    # --- LK (§5.3) -------------------------------------------------------------------------------
    lk_max_deviation_m: float = 0.5  # dev > this counts
    lk_window_s: float = 2.0  # ceil(2.0/0.1) = 20 consecutive samples fail

    # --- EC (§5.5) -------------------------------------------------------------------------------
    ec_max_rms_accel_mps2: float = 0.7  # non-strict: RMS <= threshold
    ec_max_rms_jerk_mps3: float = 0.5
    ec_max_rms_yaw_rate_radps: float = 0.1
    ec_max_rms_yaw_accel_radps2: float = 0.1
    ec_yaw_accel_polyorder: int = 2  # EC uses poly 2 (HC uses 3)
    ec_max_frame_offset_s: float = 0.55  # 0 < offset < 0.55 s (SceneAggregator assert)

    # --- weights: PDMS v1.1 (§4) and EPDMS v2.2 (§5) ----------------------------------------------
    v1_weight_ep: float = 5.0
    v1_weight_ttc: float = 5.0
    v1_weight_c: float = 2.0
    v1_weight_ddc: float = 0.0  # DDC is computed but unweighted in v1.1
    v2_weight_ep: float = 5.0
    v2_weight_ttc: float = 5.0
    v2_weight_lk: float = 2.0
    v2_weight_hc: float = 2.0
    v2_weight_ec: float = 2.0  # dropped (denominator 14) when there is no previous frame (§5.5)

    # --- human penalty filter (§5.8, v2.2 semantics incl. recompute) ----------------------------
    human_filter: bool = True

    def __post_init__(self) -> None:
        if self.collision_narrow_phase not in ("fcl", "sat"):
            raise ValueError(f"collision_narrow_phase must be 'fcl' or 'sat', got {self.collision_narrow_phase!r}")
        if self.dt_s <= 0 or self.horizon_steps < max(self.ttc_offsets_steps, default=0):
            raise ValueError("dt_s must be > 0 and horizon_steps must cover the TTC offsets")

    # ----------------------------------------------------------------------------- derived values
    @property
    def n_samples(self) -> int:
        return self.horizon_steps + 1

    @property
    def ttc_offsets_steps(self) -> tuple[int, ...]:
        """(0, 3, 6, 9): ``np.arange(0, int(window * 10), stride)`` as in NAVSIM."""
        return tuple(range(0, int(self.ttc_horizon_window_s * 10), self.ttc_offset_stride_steps))

    @property
    def ttc_v2_last_step(self) -> int:
        """Last ego step evaluated by v2 TTC: 40 - 9 = 31."""
        return self.horizon_steps - max(self.ttc_offsets_steps)

    @property
    def ddc_horizon_steps(self) -> int:
        return int(self.ddc_horizon_s / self.dt_s)

    @property
    def lk_steps(self) -> int:
        """ceil(2.0 / 0.1) = 20 consecutive samples (NAVSIM ``np.ceil``)."""
        return int(math.ceil(self.lk_window_s / self.dt_s))
