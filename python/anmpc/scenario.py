"""Scenario: everything a closed-loop run needs, validated (by the core's
rules), and its conversions to plain data and TOML (anmpc.scenario_file)."""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Mapping, Optional, Sequence

from . import _core, scenario_file
from .arm_model import ArmModel
from .config import ControllerConfig, _as_int, _is_number
from .events import ActuatorFault, Event, ParamChange, SensorFault
from .plant import PlantEffects
from .sensor import Encoder

ArmParams = _core.ArmParams
CosineTrajectory = _core.CosineTrajectory
SampledTrajectory = _core.SampledTrajectory
WaypointTrajectory = _core.WaypointTrajectory
SineSumTrajectory = _core.SineSumTrajectory


# Periods beyond this cannot be passed to the core (int64); the log limit refuses far fewer.
_MAX_STEPS = 2**62


def _steps(duration: float, dt: float) -> int:
    steps = round(duration / dt)
    if steps < 1 or abs(steps * dt - duration) > 1e-9 * max(1.0, duration):
        raise ValueError(f"duration: must be a whole number of periods dt={dt} (got {duration})")
    if steps > _MAX_STEPS:
        raise ValueError(f"duration: {steps} periods of dt={dt} is more than any run can log")
    return steps


def _check_desired(desired) -> None:
    """The trajectory is evaluated in C++: a Python override of its methods would be ignored."""
    if not isinstance(desired, _core.Trajectory):
        raise ValueError("desired: needs an anmpc trajectory (CosineTrajectory, SampledTrajectory, "
                         "WaypointTrajectory or SineSumTrajectory)")
    for cls in type(desired).__mro__:
        if cls.__module__ == _core.__name__:
            break
        overridden = sorted({"__call__", "sample"} & set(vars(cls)))
        if overridden:
            raise ValueError(
                f"desired: {cls.__name__} overrides {', '.join(overridden)}, which simulate() would not "
                "call (the trajectory runs in C++); sample it into a SampledTrajectory instead")


@dataclasses.dataclass(frozen=True)
class Scenario:
    """A closed-loop run: plant, controller, desired trajectory and timed events.

    `controller=None` means ControllerConfig(dt=dt); `sensor=None` gives the
    controller the exact angle, an `Encoder` what a real encoder would read;
    `effects=None` is the ideal arm (the controller's own model), a
    `PlantEffects` a real arm's friction, rotor inertia, gravity and actuator;
    `model=None` gives the controller Table II's arm model (`ArmModel`: link
    1's length), which the plant's lumped parameters do not hold.
    Events of one kind must be sorted by time, and two of one kind (same
    joint for faults) may not share a time; a joint's sensor faults may not
    overlap. The rules are the core's (`_core.SimulationSetup.validation_error`).
    `meta` is a plain dict of whatever the scenario's author wants carried
    along (`scenarios.random` puts its draws there); it takes no part in the run.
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
    effects: Optional[PlantEffects] = None
    model: Optional[ArmModel] = None
    meta: Mapping[str, Any] = dataclasses.field(default_factory=dict, hash=False)

    def __post_init__(self) -> None:
        if not (_is_number(self.dt) and math.isfinite(self.dt) and self.dt > 0):
            raise ValueError(f"dt: must be finite and > 0 (got {self.dt!r})")
        if not (_is_number(self.duration) and math.isfinite(self.duration)):
            raise ValueError(f"duration: must be a finite number (got {self.duration!r})")
        _steps(self.duration, self.dt)
        object.__setattr__(self, "substeps", _as_int("substeps", self.substeps))
        for name in ("plant_params", "initial_estimate"):
            if not isinstance(getattr(self, name), ArmParams):
                raise ValueError(f"{name}: needs an anmpc.ArmParams")
        controller = self.controller if self.controller is not None else ControllerConfig(dt=self.dt)
        if not isinstance(controller, ControllerConfig):
            raise ValueError("controller: needs an anmpc.ControllerConfig")
        object.__setattr__(self, "controller", controller)
        _check_desired(self.desired)
        if self.sensor is not None and not isinstance(self.sensor, Encoder):
            raise ValueError("sensor: needs an anmpc.Encoder or None")
        if self.effects is not None and not isinstance(self.effects, PlantEffects):
            raise ValueError("effects: needs an anmpc.PlantEffects or None")
        if self.model is not None and not isinstance(self.model, ArmModel):
            raise ValueError("model: needs an anmpc.ArmModel or None")
        if not isinstance(self.meta, Mapping):
            raise ValueError("meta: needs a dict")
        object.__setattr__(self, "meta", dict(self.meta))
        events = tuple(self.events)
        for event in events:
            if not isinstance(event, (ParamChange, ActuatorFault, SensorFault)):
                raise ValueError(
                    f"events: needs ParamChange, ActuatorFault or SensorFault, got {type(event).__name__}")
        object.__setattr__(self, "events", events)
        # Every other rule is the core's, checked where the run checks it; the
        # log size is left to simulate(), whose limit the caller may raise.
        error = core_setup(self, _steps(self.duration, self.dt), 2**63 - 1).validation_error()
        if error:
            raise ValueError(error)

    @property
    def steps(self) -> int:
        return _steps(self.duration, self.dt)

    def to_dict(self) -> dict:
        """Plain data (numbers, strings, lists, tables): TOML or JSON as it is (anmpc.scenario_file)."""
        return scenario_file.to_dict(self)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> "Scenario":
        """The inverse of to_dict; a partial dict takes the defaults. ValueError names a bad key."""
        return cls(**scenario_file.scenario_arguments(data))

    @classmethod
    def from_toml(cls, path) -> "Scenario":
        """The scenario of a TOML file; ValueError names a bad key or value."""
        return cls.from_dict(scenario_file.read_toml(path))

    def to_toml(self, path) -> None:
        """Writes the TOML file that from_toml reads back to the same scenario."""
        text = scenario_file.dumps(self.to_dict())
        with open(path, "w") as f:
            f.write(text)


def core_setup(scenario: Scenario, steps: int, max_log_bytes: int) -> _core.SimulationSetup:
    """The run as the core takes it (_core.simulate), every field by name."""
    changes = [(e.t, e.params, e.gravity) for e in scenario.events if isinstance(e, ParamChange)]
    faults = [(e.t, e.joint, e.gain) for e in scenario.events if isinstance(e, ActuatorFault)]
    sensors = [(e.t, e.duration, e.joint, e.kind) for e in scenario.events if isinstance(e, SensorFault)]
    # Out-of-range whole numbers reach the core clamped, to be refused there with its message.
    clamp = lambda n: max(-2**62, min(2**62, n))  # noqa: E731
    return _core.SimulationSetup(
        steps=steps, dt=scenario.dt, substeps=clamp(scenario.substeps), plant_params=scenario.plant_params,
        initial_estimate=scenario.initial_estimate, model=(scenario.model or ArmModel()).to_core(),
        controller=scenario.controller.to_core(),
        sensor=(scenario.sensor or Encoder()).to_core(), effects=(scenario.effects or PlantEffects()).to_core(),
        desired=scenario.desired, param_changes=changes,
        faults=[(t, clamp(j), g) for t, j, g in faults], sensor_faults=[(t, d, clamp(j), k) for t, d, j, k in sensors],
        max_log_bytes=max_log_bytes)
