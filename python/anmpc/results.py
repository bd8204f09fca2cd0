"""SimResult: the arrays of a closed-loop run, its metrics, and file output."""

from __future__ import annotations

import dataclasses
import json
import math
from typing import Any, Dict, List, Optional

import numpy as np

from . import metrics as run_metrics, result_table
from ._core import __version__
from .metrics import PARAM_NAMES
from .plotting import overview
from .scenario import Scenario

@dataclasses.dataclass
class SimResult:
    """One row per control step. Joints are columns 0 (joint 1) and 1 (joint 2).

    theta: the arm's true angle; theta_measured: what the controller was given
    (they differ only under a SensorFault event).

    estimate: the parameters the law used (c1, c2, c3, mu1, mu2); armature2:
    joint 2's rotor inertia a2 the chain fitted (zero for the paper's chain); gravity: the
    tilted base's gravity coefficients G and each joint's Coulomb friction
    coulomb [N m] the law fed forward (zero unless fitted, docs/design.md §12); raw_p1, raw_p2:
    unfiltered P1, P2 (NaN where the step skipped them); mode: anmpc.Mode values;
    fault_kind: anmpc FaultKind values per joint (0 none, 1 partial, 2 total);
    statistic: the detector's statistic per joint (flagged above 1; V_i / V_i^s
    for the paper's detector); h_hat: the believed fault gain per joint;
    v: the paper chain's V per joint; residual: the momentum residual (N m),
    residual_spread its expected spread (the residual test's unit),
    tested_gain the gain the fault hypothesis fits (NaN where untested): a
    chain's own output, None in the other chain's runs; fault_events: rows
    (t, joint, gain). `scenario` and `version` say how the result was made
    (anmpc.result_table lists every column with its unit).
    """

    t: np.ndarray
    theta: np.ndarray
    theta_measured: np.ndarray
    theta_des: np.ndarray
    velocity: np.ndarray
    tau: np.ndarray
    tau_applied: np.ndarray
    estimate: np.ndarray
    armature2: np.ndarray
    gravity: np.ndarray
    coulomb: np.ndarray
    true_params: np.ndarray
    gains: np.ndarray
    v: Optional[np.ndarray]
    raw_p1: np.ndarray
    raw_p2: np.ndarray
    fault: np.ndarray
    fault_kind: np.ndarray
    statistic: np.ndarray
    h_hat: np.ndarray
    residual: Optional[np.ndarray]
    residual_spread: Optional[np.ndarray]
    tested_gain: Optional[np.ndarray]
    mode: np.ndarray
    reason: np.ndarray
    fault_events: np.ndarray
    v_threshold: np.ndarray
    scenario: Optional[Scenario] = None
    version: str = __version__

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
            "stop": self._stop(),
        }

    def _stop(self) -> Dict[str, Dict[str, Optional[float]]]:
        """Per joint, the stopping time [s] and distance [rad] from the first
        SAFE_STOP period (None without a stop, or still moving at the end)."""
        row = run_metrics.stopping(self)
        return {f"joint{j}": {name: None if math.isnan(row[f"stop_{name}_j{j}"]) else row[f"stop_{name}_j{j}"]
                              for name in ("time", "distance")} for j in (1, 2)}

    def _torque_after_flag(self) -> Optional[float]:
        flagged = np.flatnonzero(self.fault.any(axis=1))
        return float(np.abs(self.tau[flagged[0]:]).max()) if flagged.size else None

    @classmethod
    def _array_fields(cls) -> List[str]:
        return [f.name for f in dataclasses.fields(cls) if f.name not in ("scenario", "version")]

    def to_pandas(self):
        """A DataFrame indexed by time: every series, one column per joint or
        parameter; mode, reason and fault kind as categoricals; units in
        `attrs["units"]`, the scenario (JSON) and version in `attrs`. Needs pandas."""
        return result_table.to_pandas(self)

    def to_xarray(self):
        """A Dataset with time, joint and parameter dimensions; units and
        meanings in each variable's attrs; the scenario and version in the
        Dataset's. Needs xarray."""
        return result_table.to_xarray(self)

    def to_csv(self, path) -> None:
        """The to_pandas columns, streamed (bounded memory for any length)."""
        with open(path, "w", newline="") as f:
            result_table.write_csv(self, f)

    def to_npz(self, path) -> None:
        """Writes to `path` as given (numpy would append .npz to a bare name),
        with the scenario (JSON) and version beside the arrays."""
        arrays = {name: getattr(self, name) for name in self._array_fields() if getattr(self, name) is not None}
        provenance = result_table.provenance(self)
        with open(path, "wb") as f:
            np.savez_compressed(f, **arrays, **{k: np.array(v) for k, v in provenance.items()})

    @classmethod
    def from_npz(cls, path) -> "SimResult":
        with np.load(path) as data:
            # Another chain's own arrays are not in the file: None.
            arrays: Dict[str, Any] = {name: data[name] if name in data.files else None for name in cls._array_fields()}
            scenario_json = str(data["scenario"]) if "scenario" in data.files else ""
            version = str(data["anmpc_version"]) if "anmpc_version" in data.files else ""
        scenario = None
        if scenario_json:
            scenario = Scenario.from_dict(json.loads(scenario_json))
        return cls(**arrays, scenario=scenario, version=version)

    def plot(self, fig=None):
        """The overview figure (anmpc.plotting.overview): angles, errors,
        torques, the detector's statistic and the mode. Returns the Figure."""
        return overview(self, fig=fig)
