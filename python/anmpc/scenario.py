"""Scenario: everything a closed-loop run needs, validated; and simulate()."""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core
from .config import ControllerConfig, _is_number
from .results import SimResult
from .sensor import Encoder

ArmParams = _core.ArmParams
CosineTrajectory = _core.CosineTrajectory
SampledTrajectory = _core.SampledTrajectory
WaypointTrajectory = _core.WaypointTrajectory
SineSumTrajectory = _core.SineSumTrajectory


@dataclasses.dataclass(frozen=True)
class ParamChange:
    """The plant's parameters become `params` at time `t` (a period boundary)."""

    t: float
    params: ArmParams


@dataclasses.dataclass(frozen=True)
class ActuatorFault:
    """The fault gain h of `joint` (1 or 2) becomes `gain` at time `t`."""

    t: float
    joint: int
    gain: float = 0.0


@dataclasses.dataclass(frozen=True)
class SensorFault:
    """The encoder of `joint` (1 or 2) misreads over [t, t + duration):
    kind "stuck" reports the angle it read at t; "dropout" reports NaN."""

    t: float
    duration: float
    joint: int
    kind: str = "stuck"


Event = Union[ParamChange, ActuatorFault, SensorFault]


def _steps(duration: float, dt: float) -> int:
    steps = round(duration / dt)
    if steps < 1 or abs(steps * dt - duration) > 1e-9 * max(1.0, duration):
        raise ValueError(f"duration: must be a whole number of periods dt={dt} (got {duration})")
    return steps


def _check_event(event: Event, duration: float) -> None:
    if not isinstance(event, (ParamChange, ActuatorFault, SensorFault)):
        raise ValueError(
            f"events: needs ParamChange, ActuatorFault or SensorFault, got {type(event).__name__}")
    if not (math.isfinite(event.t) and 0.0 <= event.t < duration):
        raise ValueError(f"events: time must be in [0, duration={duration}) (got {event.t})")
    if isinstance(event, ParamChange) and not isinstance(event.params, ArmParams):
        raise ValueError("events: ParamChange.params must be an ArmParams")
    if isinstance(event, (ActuatorFault, SensorFault)):
        if event.joint not in (1, 2) or isinstance(event.joint, bool):
            name = type(event).__name__
            raise ValueError(f"events: {name}.joint must be 1 or 2 (got {event.joint!r})")
    if isinstance(event, SensorFault):
        if not (math.isfinite(event.duration) and event.duration > 0):
            raise ValueError(f"events: SensorFault.duration must be > 0 (got {event.duration})")
        if event.kind not in ("stuck", "dropout"):
            raise ValueError(f"events: SensorFault.kind must be 'stuck' or 'dropout' (got {event.kind!r})")
    if isinstance(event, ActuatorFault):
        if not 0.0 <= event.gain <= 1.0:
            raise ValueError(f"events: ActuatorFault.gain must be in [0, 1] (got {event.gain})")


@dataclasses.dataclass(frozen=True)
class Scenario:
    """A closed-loop run: plant, controller, desired trajectory and timed events.

    `controller=None` means ControllerConfig(dt=dt); `sensor=None` gives the
    controller the exact angle, an `Encoder` what a real encoder would read.
    Events must be sorted by time; two events of one kind (same joint for
    faults) may not share a time. `meta` is a plain dict of whatever the
    scenario's author wants carried along (`scenarios.random` puts its draws
    there); it takes no part in the run.
    """

    duration: float
    dt: float = 0.001
    substeps: int = 4
    plant_params: ArmParams = dataclasses.field(default_factory=ArmParams.nominal)
    initial_estimate: ArmParams = dataclasses.field(default_factory=ArmParams.nominal)
    controller: Optional[ControllerConfig] = None
    desired: _core.Trajectory = dataclasses.field(default_factory=CosineTrajectory)
    events: Sequence[Event] = ()
    sensor: Optional[Encoder] = None
    meta: Mapping[str, Any] = dataclasses.field(default_factory=dict, hash=False)

    def __post_init__(self) -> None:
        if not (_is_number(self.dt) and math.isfinite(self.dt) and self.dt > 0):
            raise ValueError(f"dt: must be finite and > 0 (got {self.dt!r})")
        if not (_is_number(self.duration) and math.isfinite(self.duration)):
            raise ValueError(f"duration: must be a finite number (got {self.duration!r})")
        _steps(self.duration, self.dt)
        if isinstance(self.substeps, bool) or not isinstance(self.substeps, int) or self.substeps < 1:
            raise ValueError(f"substeps: must be a whole number >= 1 (got {self.substeps!r})")
        for name in ("plant_params", "initial_estimate"):
            if not isinstance(getattr(self, name), ArmParams):
                raise ValueError(f"{name}: needs an anmpc.ArmParams")
        controller = self.controller if self.controller is not None else ControllerConfig(dt=self.dt)
        if not isinstance(controller, ControllerConfig):
            raise ValueError("controller: needs an anmpc.ControllerConfig")
        if controller.dt != self.dt:
            raise ValueError(f"controller.dt: must equal dt={self.dt} (got {controller.dt})")
        object.__setattr__(self, "controller", controller)
        if not isinstance(self.desired, _core.Trajectory):
            raise ValueError("desired: needs an anmpc trajectory (CosineTrajectory, SampledTrajectory, "
                             "WaypointTrajectory or SineSumTrajectory)")
        if self.sensor is not None and not isinstance(self.sensor, Encoder):
            raise ValueError("sensor: needs an anmpc.Encoder or None")
        if not isinstance(self.meta, Mapping):
            raise ValueError("meta: needs a dict")
        object.__setattr__(self, "meta", dict(self.meta))
        events = tuple(self.events)
        previous: dict = {}
        sensor_end: dict = {}
        for event in events:
            _check_event(event, self.duration)
            key = (type(event), getattr(event, "joint", None))
            if key in previous and event.t <= previous[key]:
                raise ValueError(
                    f"events: must be sorted by time, without two of a kind at once (t={event.t})")
            previous[key] = event.t
            if isinstance(event, SensorFault):
                if event.t + event.duration > self.duration + 1e-12:
                    raise ValueError(f"events: SensorFault must end by duration={self.duration}")
                if key in sensor_end and event.t < sensor_end[key]:
                    raise ValueError(
                        f"events: SensorFault on joint {event.joint} at t={event.t} overlaps the previous one")
                sensor_end[key] = event.t + event.duration
        times = [e.t for e in events]
        if times != sorted(times):
            raise ValueError("events: must be sorted by time")
        object.__setattr__(self, "events", events)

    @property
    def steps(self) -> int:
        return _steps(self.duration, self.dt)

    def to_dict(self) -> dict:
        """Plain data (numbers, strings, lists, tables): TOML or JSON as it is (anmpc.scenario_file)."""
        from .scenario_file import to_dict
        return to_dict(self)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> "Scenario":
        """The inverse of to_dict; a partial dict takes the defaults. ValueError names a bad key."""
        from .scenario_file import from_dict
        return from_dict(data)

    @classmethod
    def from_toml(cls, path) -> "Scenario":
        from .scenario_file import load
        return load(path)

    def to_toml(self, path) -> None:
        """Writes the TOML file that from_toml reads back to the same scenario."""
        from .scenario_file import dumps
        text = dumps(self.to_dict())
        with open(path, "w") as f:
            f.write(text)


def simulate(scenario: Scenario) -> SimResult:
    """Run the whole scenario in C++ (GIL released); one row per control step."""
    if not isinstance(scenario, Scenario):
        raise ValueError("scenario: needs an anmpc.Scenario")
    changes = [(e.t, e.params) for e in scenario.events if isinstance(e, ParamChange)]
    faults = [(e.t, e.joint, e.gain) for e in scenario.events if isinstance(e, ActuatorFault)]
    sensors = [(e.t, e.duration, e.joint, e.kind) for e in scenario.events if isinstance(e, SensorFault)]
    arrays = _core.simulate(
        scenario.steps, scenario.dt, scenario.substeps, scenario.plant_params,
        scenario.initial_estimate, scenario.controller.to_core(),
        (scenario.sensor or Encoder()).to_core(), scenario.desired,
        changes, faults, sensors)
    return SimResult(
        **arrays,
        fault_events=np.array(faults, dtype=float).reshape(-1, 3),
        v_threshold=np.array(scenario.controller.v_threshold),
        scenario=scenario,
    )


