"""SimResult: the arrays of a closed-loop run, its metrics, and file output."""

from __future__ import annotations

import csv
import dataclasses
import math
from typing import Dict, List, Optional

import numpy as np

from . import _core, metrics as run_metrics
from .metrics import PARAM_NAMES
MODE_NAMES = tuple(m.name for m in sorted(_core.Mode.__members__.values(), key=int))


@dataclasses.dataclass
class SimResult:
    """One row per control step. Joints are columns 0 (joint 1) and 1 (joint 2).

    theta: the arm's true angle; theta_measured: what the controller was given
    (they differ only under a SensorFault event).

    estimate: the parameters the law used (c1, c2, c3, mu1, mu2); raw_p1, raw_p2:
    unfiltered P1, P2 (NaN where the step skipped them); mode: anmpc.Mode values;
    fault_kind: anmpc FaultKind values per joint (0 none, 1 partial, 2 total);
    statistic: the detector's statistic per joint (flagged above 1; V_i / V_i^s
    for the paper's detector); h_hat: the believed fault gain per joint;
    residual: the momentum residual (N m, momentum chain); fault_events: rows
    (t, joint, gain).
    """

    t: np.ndarray
    theta: np.ndarray
    theta_measured: np.ndarray
    theta_des: np.ndarray
    velocity: np.ndarray
    tau: np.ndarray
    estimate: np.ndarray
    true_params: np.ndarray
    gains: np.ndarray
    v: np.ndarray
    raw_p1: np.ndarray
    raw_p2: np.ndarray
    fault: np.ndarray
    fault_kind: np.ndarray
    statistic: np.ndarray
    h_hat: np.ndarray
    residual: np.ndarray
    mode: np.ndarray
    reason: np.ndarray
    fault_events: np.ndarray
    v_threshold: np.ndarray

    def __post_init__(self) -> None:
        self.fault = np.asarray(self.fault, dtype=bool)

    @property
    def dt(self) -> float:
        return float(self.t[1] - self.t[0]) if len(self.t) > 1 else math.nan

    @property
    def detection_statistic(self) -> np.ndarray:
        """The fault detector's statistic per joint, in units of its threshold
        (a joint is flagged when it exceeds 1), shape (n, 2)."""
        return self.statistic

    @property
    def error(self) -> np.ndarray:
        """Tracking error theta_s - theta, shape (n, 2)."""
        return self.theta_des - self.theta

    def fault_time(self, joint: int) -> Optional[float]:
        """The first time the controller flagged `joint` (1 or 2), or None."""
        if joint not in (1, 2):
            raise ValueError(f"joint: must be 1 or 2 (got {joint!r})")
        return run_metrics.flag_times(self.fault, self.t)[joint]

    def first_fault_event(self) -> Optional[float]:
        """The time of the first event that lowered a gain, or None."""
        faults = run_metrics.actuator_faults(self.fault_events)
        return min((t for t, _gain in faults.values()), default=None)

    def phases(self) -> List[tuple]:
        """(start, end) of the intervals with constant true parameters and healthy actuators."""
        healthy = np.all(self.gains == 1.0, axis=1)
        change = np.any(np.diff(self.true_params, axis=0) != 0, axis=1) | (np.diff(healthy) != 0)
        bounds = np.concatenate([[0], np.flatnonzero(change) + 1, [len(self.t)]])
        dt = self.t[1] - self.t[0] if len(self.t) > 1 else 0.0
        return [(float(self.t[a]), float(self.t[b - 1] + dt))
                for a, b in zip(bounds[:-1], bounds[1:]) if healthy[a]]

    def metrics(self, settle: float = 2.0) -> Dict[str, object]:
        """RMS tracking error before the first fault, detection delays, false
        alarms, and the median relative estimate error in each constant phase
        (from `settle` seconds after its start)."""
        first_fault = self.first_fault_event()
        before = self.t < first_fault if first_fault is not None else np.ones_like(self.t, bool)
        rms = np.sqrt(np.mean(self.error[before] ** 2, axis=0))
        per_joint = run_metrics.detection(self)
        detection: Dict[str, Optional[float]] = {
            f"joint{j}": None if math.isnan(row["delay_raw"]) else row["delay_raw"]
            for j, row in per_joint.items()}
        false_alarms = [j for j, row in per_joint.items() if row["false_alarm"]]
        isolation_errors = [j for j, row in per_joint.items() if row["isolation_error"]]
        phases = []
        for start, end in self.phases():
            window = (self.t >= start + settle) & (self.t < end)
            if not window.any():
                continue
            truth = self.true_params[window][0]
            median = np.median(self.estimate[window], axis=0)
            phases.append({
                "start": start, "end": end,
                "relative_error": {n: float(e) for n, e in zip(PARAM_NAMES, median / truth - 1)},
            })
        return {
            "rms_error_rad": {"joint1": float(rms[0]), "joint2": float(rms[1])},
            "rms_until_s": first_fault if first_fault is not None else float(self.t[-1]),
            "detection_delay_s": detection,
            "false_alarms": false_alarms,
            "isolation_errors": isolation_errors,
            "estimate_phases": phases,
            "max_abs_torque_after_flag": self._torque_after_flag(),
        }

    def _torque_after_flag(self) -> Optional[float]:
        flagged = np.flatnonzero(self.fault.any(axis=1))
        return float(np.abs(self.tau[flagged[0]:]).max()) if flagged.size else None

    def _columns(self) -> Dict[str, np.ndarray]:
        cols = {"t": self.t}
        pairs = {"theta": self.theta, "theta_des": self.theta_des, "velocity": self.velocity,
                 "tau": self.tau, "h": self.gains, "v": self.v, "fault": self.fault.astype(int)}
        for name, values in pairs.items():
            cols[f"{name}1"], cols[f"{name}2"] = values[:, 0], values[:, 1]
        for i, name in enumerate(PARAM_NAMES):
            cols[f"{name}_hat"] = self.estimate[:, i]
            cols[f"{name}_true"] = self.true_params[:, i]
        cols["mode"] = self.mode
        return cols

    def to_csv(self, path) -> None:
        cols = self._columns()
        with open(path, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(cols.keys())
            writer.writerows(zip(*(c.tolist() for c in cols.values())))

    def to_npz(self, path) -> None:
        """Writes to `path` as given (numpy would append .npz to a bare name)."""
        with open(path, "wb") as f:
            np.savez_compressed(f, **{f_.name: getattr(self, f_.name) for f_ in dataclasses.fields(self)})

    @classmethod
    def from_npz(cls, path) -> "SimResult":
        with np.load(path) as data:
            return cls(**{f.name: data[f.name] for f in dataclasses.fields(cls)})
