"""Fault-detection and tracking metrics of one run, shared by SimResult.metrics
and the sweeps' table rows.

Definitions (docs/design.md, "Metrics"):
- a fault is an ActuatorFault event that lowers a joint's gain below 1; the
  first such event per joint counts;
- a joint is "driven" from the first period at or after its fault at which
  its commanded |tau| reaches DRIVEN_TORQUE: a fault at rest cannot be seen,
  and does no harm, before that; `delay` counts from there, `delay_raw` from
  the fault;
- a false alarm is a flag raised before any fault of the run (on a healthy
  arm) or, on a joint that never failed, before the other joint's fault; a
  flag on the healthy joint after the other joint failed and before that
  joint was flagged is an isolation error; a missed fault has no flag of its
  joint by the end;
- the arm is "at rest" where the desired path has not moved for REST_SETTLE
  seconds (the first moments of a rest are the end of the move);
- a stop starts at the run's first SAFE_STOP period; a joint has stopped
  at the first period from which its true angle moves slower than
  STOPPED_SPEED for STOPPED_FOR seconds; its stopping distance is how far
  it got from the stop's start until then.
"""

from __future__ import annotations

import math
from typing import Dict, List, Optional, Tuple

import numpy as np

from . import _core

PARAM_NAMES = ("c1", "c2", "c3", "mu1", "mu2")
DRIVEN_TORQUE = 0.1  # N m
REST_SETTLE = 0.1  # s
ESTIMATE_SETTLE = 2.0  # s after each change of the true parameters
SIZE_DELAY = 1.0  # s after a flag at which the fault size is read
LOST_PATH = 0.5  # rad: a healthy run further from its path than this has lost the arm
TRACKED = 1e-3  # rad: the tracking error a grip's transient must come back under
LATE_TRACKING = 2.0  # s: the start-up a run's late tracking RMS leaves out
STOPPED_SPEED = 0.01  # rad/s
STOPPED_FOR = 0.5  # s
# Thresholds, as multiples of the configured one, at which the ROC is sampled.
ROC_SCALES = tuple(float(s) for s in np.geomspace(0.25, 4.0, 9))


def actuator_faults(fault_events: np.ndarray) -> Dict[int, Tuple[float, float]]:
    """joint -> (time, gain) of its first event that lowers the gain below 1."""
    faults: Dict[int, Tuple[float, float]] = {}
    for t, joint, gain in sorted(map(tuple, np.asarray(fault_events).reshape(-1, 3))):
        if gain < 1.0 and int(joint) not in faults:
            faults[int(joint)] = (float(t), float(gain))
    return faults


def flag_times(fault: np.ndarray, t: np.ndarray) -> Dict[int, Optional[float]]:
    """joint -> the first time it was flagged, or None."""
    out: Dict[int, Optional[float]] = {}
    for joint in (1, 2):
        flagged = np.flatnonzero(fault[:, joint - 1])
        out[joint] = float(t[flagged[0]]) if flagged.size else None
    return out


def _nan(value: Optional[float]) -> float:
    return math.nan if value is None else float(value)


def _first_index(mask: np.ndarray) -> Optional[int]:
    hits = np.flatnonzero(mask)
    return int(hits[0]) if hits.size else None


def detection_start(result, joint: int, failed_at: float) -> float:
    """The later of the fault and the first period after it at which the
    joint's commanded |tau| reaches DRIVEN_TORQUE (the fault time if never)."""
    driven = _first_index((result.t >= failed_at) & (np.abs(result.tau[:, joint - 1]) >= DRIVEN_TORQUE))
    return failed_at if driven is None else max(failed_at, float(result.t[driven]))


def detection(result) -> Dict[int, Dict[str, object]]:
    """Per joint: flagged, flag_time, delay_raw, delay, false_alarm,
    isolation_error, missed (see the module's definitions)."""
    faults = actuator_faults(result.fault_events)
    flags = flag_times(result.fault, result.t)
    first_fault = min((f[0] for f in faults.values()), default=math.inf)
    out: Dict[int, Dict[str, object]] = {}
    for joint in (1, 2):
        other = 3 - joint
        flag = flags[joint]
        row: Dict[str, object] = dict(flagged=flag is not None, flag_time=_nan(flag), delay_raw=math.nan,
                                      delay=math.nan, false_alarm=False, isolation_error=False,
                                      missed=False)
        if joint in faults:
            failed_at = faults[joint][0]
            row["missed"] = flag is None
            row["false_alarm"] = flag is not None and flag < first_fault
            if flag is not None and flag >= failed_at:
                row.update(delay_raw=flag - failed_at,
                           delay=max(0.0, flag - detection_start(result, joint, failed_at)))
        elif flag is not None:
            other_failed = faults.get(other, (math.inf,))[0]
            other_flag = _nan(flags[other]) if flags[other] is not None else math.inf
            isolation = other_failed <= flag < other_flag
            row["isolation_error"] = isolation
            row["false_alarm"] = not isolation
        out[joint] = row
    return out


def at_rest(theta_des: np.ndarray, dt: float, settle: float = REST_SETTLE) -> np.ndarray:
    """True where the desired path has been still for `settle` seconds."""
    moved = np.concatenate([[True], np.any(np.diff(theta_des, axis=0) != 0, axis=1)])
    last_move = np.maximum.accumulate(np.where(moved, np.arange(len(moved)), 0))
    return (np.arange(len(moved)) - last_move) * dt >= settle - 1e-12


def _grip_recovery(result, healthy: np.ndarray) -> float:
    """The median over the run's payload grips (the true c1 rising) in its
    healthy part of the time from the grip until the tracking error, past
    its peak, is back under TRACKED; NaN without a grip, or when one's error
    stays above until its phase ends."""
    t, error = result.t, np.abs(result.error).max(axis=1)
    grips = np.flatnonzero(np.diff(result.true_params[:, 0]) > 0) + 1
    times = []
    for k in grips:
        if not healthy[k]:
            continue
        # The phase ends where c1 changes again, or the healthy part does.
        leaves = np.flatnonzero((result.true_params[k:, 0] != result.true_params[k, 0]) | ~healthy[k:])
        end = k + int(leaves[0]) if leaves.size else len(t)
        if error[k:end].max() < TRACKED:
            times.append(0.0)
            continue
        peak = k + int(np.argmax(error[k:end]))
        back = np.flatnonzero(error[peak:end] < TRACKED)
        times.append(t[peak + back[0]] - t[k] if back.size else math.nan)
    return float(np.median(times)) if times else math.nan


def stopping(result) -> Dict[str, float]:
    """`stop_time_j{i}` [s] and `stop_distance_j{i}` [rad] per joint (see the
    module's definitions): NaN without a stop, or for a joint that has not
    stopped by the end of the run."""
    row = {f"stop_{name}_j{i}": math.nan for i in (1, 2) for name in ("time", "distance")}
    start = _first_index(result.mode == int(_core.Mode.SAFE_STOP))
    if start is None:
        return row
    theta = result.theta[start:]
    speed = np.abs(np.diff(theta, axis=0)) / result.dt
    quiet_needed = int(round(STOPPED_FOR / result.dt))
    periods = np.arange(len(speed))
    for i in (0, 1):
        moving = np.flatnonzero(speed[:, i] >= STOPPED_SPEED)
        # Periods from each one to the next that moves (or to the end).
        next_move = np.append(moving, len(speed))[np.searchsorted(moving, periods)]
        rest = _first_index(next_move - periods >= quiet_needed)
        if rest is None:
            continue
        row[f"stop_time_j{i + 1}"] = rest * result.dt
        row[f"stop_distance_j{i + 1}"] = float(np.abs(theta[:rest + 1, i] - theta[0, i]).max())
    return row


def run_row(result, *, settle: float = ESTIMATE_SETTLE) -> Dict[str, float]:
    """One flat row of the sweep table for a finished run."""
    t, dt = result.t, result.dt
    faults = actuator_faults(result.fault_events)
    flags = flag_times(result.fault, t)
    first_fault = min((f[0] for f in faults.values()), default=math.inf)
    first_flag = min((f for f in flags.values() if f is not None), default=math.inf)
    row: Dict[str, float] = {}
    for joint, values in detection(result).items():
        row.update({f"j{joint}_{name}": value for name, value in values.items()})
        # The believed fault gain one second after the flag (the fault size).
        later = None if flags[joint] is None else _first_index(t >= flags[joint] + SIZE_DELAY)
        row[f"j{joint}_h_hat"] = math.nan if later is None else float(result.h_hat[later, joint - 1])

    healthy = (t < first_fault) & (t < first_flag)
    # The operation a false alarm could come in: up to the first fault (a
    # false alarm ends a run, but a higher threshold would have run on).
    row["healthy_time"] = float(min(first_fault, t[-1] + dt) - t[0]) if len(t) else 0.0
    error = result.error
    for i in (0, 1):
        row[f"rms_error_j{i + 1}"] = float(np.sqrt(np.mean(error[healthy, i] ** 2))) if healthy.any() else math.nan
    late = healthy & (t >= LATE_TRACKING)
    for i in (0, 1):
        row[f"rms_error_late_j{i + 1}"] = float(np.sqrt(np.mean(error[late, i] ** 2))) if late.any() else math.nan
    row["grip_recovery_s"] = _grip_recovery(result, healthy)
    # Lost the path: how far from it the arm got before any fault and flag,
    # and whether the controller stopped for it (on_lost_tracking = stop).
    row["max_error_healthy"] = float(np.abs(error[healthy]).max()) if healthy.any() else math.nan
    row["stopped_lost"] = bool((result.reason[healthy] == _core.StopReason.tracking_lost).any())
    if faults:
        joint, (failed_at, _gain) = min(faults.items(), key=lambda item: item[1][0])
        until = flags[joint] if flags[joint] is not None else math.inf
        window = (t >= failed_at) & (t < until)
        row["max_error_fault_to_flag"] = float(np.abs(error[window]).max()) if window.any() else math.nan
    else:
        row["max_error_fault_to_flag"] = math.nan
    rest = at_rest(result.theta_des, dt) & healthy
    for i in (0, 1):
        row[f"rest_torque_rms_j{i + 1}"] = (
            float(np.sqrt(np.mean(result.tau[rest, i] ** 2))) if rest.any() else math.nan)
    row["rest_time"] = float(rest.sum() * dt)

    settled = np.zeros_like(t, dtype=bool)
    for start, end in result.phases():
        settled |= (t >= start + settle) & (t < end)
    settled &= t < first_flag
    relative = result.estimate[settled] / result.true_params[settled] - 1.0
    for i, name in enumerate(PARAM_NAMES):
        row[f"est_err_{name}"] = float(np.median(relative[:, i])) if settled.any() else math.nan
    row.update(stopping(result))
    row.update(roc_row(result, faults, first_fault, first_flag))
    return row


def roc_row(result, faults, first_fault: float, first_flag: float) -> Dict[str, float]:
    """What a ROC curve needs, from the detector's statistic (1 = its threshold).

    `stat_peak_j{i}`: the largest statistic of joint i on the healthy arm
    (before any fault, up to the first flag): a threshold scaled by s
    false-alarms iff the peak exceeds s. `roc_delay_x{s}`: the delay (counted as `delay`) at
    which the failed joint's statistic first exceeded s, NaN where a healthy
    peak exceeded s first. Up to the first flag
    the loop does not depend on the threshold, so both are exact for s <= 1;
    above 1 they use the run's trace after its flag, where the arm was
    stopped, and read as lower bounds of what a higher threshold would detect.
    """
    t = result.t
    stat = result.detection_statistic
    healthy = (t < first_fault) & (t <= first_flag)  # the flag's own period shows the crossing
    row: Dict[str, float] = {}
    for i in (0, 1):
        row[f"stat_peak_j{i + 1}"] = float(stat[healthy, i].max()) if healthy.any() else math.nan
    faulted = min(faults.items(), key=lambda item: item[1][0]) if faults else None
    healthy_peak = float(np.fmax(row["stat_peak_j1"], row["stat_peak_j2"]))
    for scale in ROC_SCALES:
        delay = math.nan
        if faulted is not None and not healthy_peak > scale:  # else it false-alarmed first
            joint, (failed_at, _gain) = faulted
            crossing = _first_index((t >= failed_at) & (stat[:, joint - 1] > scale))
            if crossing is not None:
                delay = max(0.0, float(t[crossing]) - detection_start(result, joint, failed_at))
        row[f"roc_delay_x{scale:.3g}"] = delay
    return row


def roc(table) -> List[Dict[str, float]]:
    """False alarms (per run and per hour of healthy operation), the
    detection rate and the delay's median and p95 against the threshold
    scale (1 = the configured threshold), from the per-run columns that
    metrics.roc_row writes; no run is repeated.

    A run that false-alarmed at scale 1 is counted as false-alarming at every
    higher scale too: its healthy trace after the flag does not exist. The
    hours are the runs' `healthy_time` (each up to its first fault), so a
    run that false-alarmed counts all of its healthy time: the rate a higher
    threshold would see there, a slight underestimate at this one."""
    points = []
    peak = np.fmax(table["stat_peak_j1"].to_numpy(float), table["stat_peak_j2"].to_numpy(float))
    flagged_falsely = (table["j1_false_alarm"] | table["j2_false_alarm"]).to_numpy(bool)
    faulted = (table["fault"] != "none").to_numpy(bool)
    hours = float(table["healthy_time"].sum()) / 3600.0
    for scale in ROC_SCALES:
        false_alarm = (peak > scale) | (flagged_falsely & (scale >= 1.0))
        delays = table[f"roc_delay_x{scale:.3g}"].to_numpy(float)[faulted]
        detected = delays[np.isfinite(delays)]
        points.append({
            "scale": scale,
            "false_alarm_rate": float(false_alarm.mean()) if len(table) else math.nan,
            "false_alarms_per_hour": float(false_alarm.sum()) / hours if hours > 0.0 else math.nan,
            "detection_rate": float(len(detected) / faulted.sum()) if faulted.any() else math.nan,
            "median_delay": float(np.median(detected)) if len(detected) else math.nan,
            "p95_delay": float(np.quantile(detected, 0.95)) if len(detected) else math.nan,
        })
    return points
