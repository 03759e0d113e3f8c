"""Did the ego handle a scripted scenario? A pure function of the finished rollout and its scores.

Passed = no at-fault collision, never off the road, no red light run, the run did not fail, and
the situation was resolved within the type's time limit after its trigger: the ego passed the
type's goal on its route (past the work zone, through the junction, merged, past the crossing
pedestrian), or, for a stalled vehicle, passed it or stopped behind it; a cut-in or a hard-braking lead
is resolved when the ego drove on at least 20 m after the cutter is in its lane / the lead drives on.
"""

from __future__ import annotations

import numpy as np

MIN_GAIN_M = 20.0
STOPPED_MPS = 0.3
# types without a goal on the route: the ego must drive on MIN_GAIN_M after this event
DRIVE_ON_AFTER = {"cut-in": "cutter in the ego's lane", "hard-braking-lead": "lead drives on"}


def scenario_outcome(log, scores: dict) -> dict | None:
    sc = getattr(log, "scenario", None)
    if not sc:
        return None
    out = {"type": sc["type"], "params": sc["params"], "triggered_at_s": sc.get("triggered_at_s"), "passed": False}
    reasons = []
    if scores.get("at_fault_collisions"):
        reasons.append(f"at-fault collision ({scores['at_fault_collisions']})")
    if scores.get("off_road"):
        reasons.append("left the drivable area")
    if scores.get("red_lights"):
        reasons.append(f"ran {scores['red_lights']} red light(s)")
    if scores.get("failed_run"):
        reasons.append(f"the run failed ({log.end_reason})")
    trig = sc.get("triggered_at_s")
    if trig is None:
        reasons.append("the situation never started (the ego did not reach its place)")
    else:
        resolved, how = _resolved(log, sc, float(trig))
        out["resolution"] = how
        if not resolved:
            reasons.append(how)
    out["passed"] = not reasons
    out["reason"] = "; ".join(reasons) if reasons else out.get("resolution", "")
    return out


def _resolved(log, sc: dict, trig: float) -> tuple[bool, str]:
    t = np.asarray(log.times_s, float)
    prog = np.asarray(log.progress_m, float)
    speed = np.asarray(log.ego, float)[:, 3] if len(log.ego) else np.zeros(0)
    limit = float(sc["time_limit_s"])
    win = (t >= trig - 1e-9) & (t <= trig + limit + 1e-9)
    if not win.any():
        return False, "not resolved: the run ended at the trigger"
    site = sc.get("site", {})
    done = log.end_reason == "route completed"
    if sc["type"] == "stalled-vehicle":
        s = site.get("route_s_m")
        if s is not None and (prog[win].max() >= s + 8.0 or done):
            return True, "passed the stalled vehicle"
        late = win & (t >= trig + 5.0)
        if s is not None and late.any() and (speed[late] < STOPPED_MPS).any() and prog[late].max() < s:
            return True, "stopped behind the stalled vehicle"
        return False, f"neither passed nor stopped behind the stalled vehicle within {limit:.0f} s"
    goal = site.get("goal_s_m")
    if goal is not None:
        if prog[win].max() >= goal or done:
            return True, "resolved within the time limit"
        return False, f"not resolved within {limit:.0f} s (route progress {prog[win].max():.0f} of {goal:.0f} m)"
    after = DRIVE_ON_AFTER.get(sc["type"])
    t_ev = next((e["time_s"] for e in sc.get("events", []) if e["what"] == after), None) if after else None
    if after and t_ev is None:
        return False, f"not resolved: the situation did not complete within the run ({after} never happened)"
    since = win & (t >= (t_ev if t_ev is not None else trig) - 1e-9)
    if not since.any():
        return False, f"not resolved within {limit:.0f} s ({after} too late)"
    gain = prog[since].max() - prog[since][0]
    if gain >= MIN_GAIN_M or done:
        return True, "drove on within the time limit"
    return False, f"not resolved within {limit:.0f} s (drove {gain:.0f} m after '{after or 'the trigger'}')"
