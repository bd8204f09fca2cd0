"""The timed events of a scenario: a change of the plant's parameters, an
actuator fault, a sensor fault. Each checks its own fields; the scenario's
rules across events (times, order, overlaps) are the core's."""

from __future__ import annotations

import dataclasses
import math
from typing import Optional, Tuple, Union

from . import _core
from .config import _as_int, _as_pair, _is_number

ArmParams = _core.ArmParams


def _as_time(owner: str, name: str, value) -> float:
    if not _is_number(value):
        raise ValueError(f"events: {owner}.{name} needs a number, got {value!r}")
    return float(value)


@dataclasses.dataclass(frozen=True)
class ParamChange:
    """The plant's parameters become `params` at time `t` (a period boundary);
    with `gravity` (G1, G2) [N m], so does the plant's gravity of its tilted
    base (a payload's weight: PlantEffects.gravity_direction stays)."""

    t: float
    params: ArmParams
    gravity: Optional[Tuple[float, float]] = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "t", _as_time("ParamChange", "t", self.t))
        if not isinstance(self.params, ArmParams):
            raise ValueError("events: ParamChange.params must be an ArmParams")
        if self.gravity is not None:
            gravity = _as_pair("events: ParamChange.gravity", self.gravity)
            if not all(math.isfinite(g) for g in gravity):
                raise ValueError(f"events: ParamChange.gravity must be finite, got {gravity}")
            object.__setattr__(self, "gravity", gravity)


@dataclasses.dataclass(frozen=True)
class ActuatorFault:
    """The fault gain h of `joint` (1 or 2) becomes `gain` at time `t`."""

    t: float
    joint: int
    gain: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "t", _as_time("ActuatorFault", "t", self.t))
        object.__setattr__(self, "joint", _as_int("events: ActuatorFault.joint", self.joint))
        object.__setattr__(self, "gain", _as_time("ActuatorFault", "gain", self.gain))


@dataclasses.dataclass(frozen=True)
class SensorFault:
    """The encoder of `joint` (1 or 2) misreads over [t, t + duration):
    kind "stuck" reports the angle it read at t; "dropout" reports NaN."""

    t: float
    duration: float
    joint: int
    kind: str = "stuck"

    def __post_init__(self) -> None:
        object.__setattr__(self, "t", _as_time("SensorFault", "t", self.t))
        object.__setattr__(self, "duration", _as_time("SensorFault", "duration", self.duration))
        object.__setattr__(self, "joint", _as_int("events: SensorFault.joint", self.joint))
        if not isinstance(self.kind, str):
            raise ValueError(f"events: SensorFault.kind needs a string, got {self.kind!r}")


Event = Union[ParamChange, ActuatorFault, SensorFault]
