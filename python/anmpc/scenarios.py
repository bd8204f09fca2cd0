"""Ready-made scenarios. `paper()` is section IV of the paper as SPEC.md §9 fixes it."""

from __future__ import annotations

from typing import Optional, Tuple

from . import _core
from .config import ControllerConfig
from .scenario import ActuatorFault, ParamChange, Scenario

ArmParams = _core.ArmParams


def paper(
    fault_joint: int = 2,
    fault_time: Optional[float] = 25.0,
    payload_interval: Optional[Tuple[float, float]] = (10.0, 20.0),
    horizon: int = 10,
    duration: float = 30.0,
    desired: Optional[_core.Trajectory] = None,
    controller: Optional[ControllerConfig] = None,
    dt: float = 0.001,
) -> Scenario:
    """The paper scenario: nominal arm, 1 kg payload over `payload_interval`,
    actuator `fault_joint` failing (h: 1 -> 0) at `fault_time` (None: no fault).

    `controller` replaces the whole config; `horizon` and `dt` are applied to it.
    """
    config = (controller or ControllerConfig()).replace(horizon=horizon, dt=dt)
    events = []
    if payload_interval is not None:
        start, end = payload_interval
        if not start < end:
            raise ValueError(f"payload_interval: start must be before end (got {payload_interval})")
        if start < duration:  # a shortened run may end before the payload
            events.append(ParamChange(start, ArmParams.payload()))
        if end < duration:
            events.append(ParamChange(end, ArmParams.nominal()))
    if fault_time is not None:
        events.append(ActuatorFault(fault_time, fault_joint, 0.0))
    events.sort(key=lambda e: e.t)
    return Scenario(
        duration=duration,
        dt=dt,
        controller=config,
        desired=desired if desired is not None else _core.CosineTrajectory((0.5, 0.4), (0.5, 0.7)),
        events=tuple(events),
    )
