"""simulate(): a Scenario run in the C++ simulator, into a SimResult."""

from __future__ import annotations

import numpy as np

from . import _core
from .config import _as_int
from .events import ActuatorFault
from .results import SimResult
from .scenario import Scenario, core_setup


def simulate(scenario: Scenario, *, max_log_bytes: int = _core.default_max_log_bytes) -> SimResult:
    """Run the whole scenario in C++ (GIL released); one row per control step.

    A run whose log would exceed `max_log_bytes` (4 GiB by default: 12.6 M
    periods) is refused before anything is allocated; Ctrl-C stops a run
    within milliseconds with KeyboardInterrupt.
    """
    if not isinstance(scenario, Scenario):
        raise ValueError("scenario: needs an anmpc.Scenario")
    max_log_bytes = _as_int("max_log_bytes", max_log_bytes)
    arrays = _core.simulate(core_setup(scenario, scenario.steps, max(0, min(max_log_bytes, 2**63 - 1))))
    faults = [(e.t, e.joint, e.gain) for e in scenario.events if isinstance(e, ActuatorFault)]
    return SimResult(
        **arrays,
        fault_events=np.array(faults, dtype=float).reshape(-1, 3),
        v_threshold=np.array(scenario.controller.v_threshold),
        scenario=scenario,
    )
