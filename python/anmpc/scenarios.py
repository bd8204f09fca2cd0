"""Ready-made scenarios: `paper()`, section IV of the paper (docs/design.md,
"The paper scenario"), and `random()`, the seeded families the sweeps run."""

from __future__ import annotations

from typing import Optional, Tuple, Union

import numpy as np

from . import _core
from .arm_model import ArmModel
from .config import ControllerConfig, Pair, _as_int, _is_number
from .metrics import PARAM_NAMES
from .scenario import ActuatorFault, ParamChange, Scenario
from .plant import G, TABLE_II, PlantEffects
from .sensor import Encoder

ArmParams = _core.ArmParams


def paper(
    fault_joint: int = 2,
    fault_time: Optional[float] = 25.0,
    payload_interval: Optional[Tuple[float, float]] = (10.0, 20.0),
    horizon: Optional[int] = None,
    duration: float = 30.0,
    desired: Optional[_core.Trajectory] = None,
    controller: Optional[ControllerConfig] = None,
    dt: float = 0.001,
) -> Scenario:
    """The paper scenario: nominal arm, 1 kg payload over `payload_interval`,
    actuator `fault_joint` failing (h: 1 -> 0) at `fault_time` (None: no fault).

    `controller` replaces the whole config (default: ControllerConfig(dt=dt));
    `horizon`, when given, overrides its horizon; its dt must equal `dt`.
    A `duration` shorter than the paper's drops the events past its end.
    """
    config = controller if controller is not None else ControllerConfig(dt=dt)
    if horizon is not None:
        config = config.replace(horizon=horizon)
    events = []
    if payload_interval is not None:
        start, end = payload_interval
        if not start < end:
            raise ValueError(f"payload_interval: start must be before end (got {payload_interval})")
        if start < duration:  # a shortened run may end before the payload
            events.append(ParamChange(start, ArmParams.payload()))
        if end < duration:
            events.append(ParamChange(end, ArmParams.nominal()))
    if fault_time is not None and fault_time < duration:
        events.append(ActuatorFault(fault_time, fault_joint, 0.0))
    events.sort(key=lambda e: e.t)
    return Scenario(
        duration=duration,
        dt=dt,
        controller=config,
        desired=desired if desired is not None else _core.CosineTrajectory((0.5, 0.4), (0.5, 0.7)),
        events=tuple(events),
    )



FAMILIES = ("cosine", "sines", "point_to_point")
FAULT_KINDS = ("none", "total", "partial")
PAYLOAD_KINDS = ("none", "paper", "point_mass")
# The earliest fault time, and how long before the end the last one may come.
FAULT_WINDOW = (5.0, 2.0)


def with_point_mass(mass: float, position: float) -> ArmParams:
    """The arm of Table II holding a point mass `mass` (kg) on link 2 at
    `position` (m) from joint 2: link 2's mass, centre of mass and inertia
    about it are combined, then mapped by ArmParams.from_physical."""
    p = TABLE_II
    m2 = p["m2"] + mass
    lc2 = (p["m2"] * p["lc2"] + mass * position) / m2
    I2 = p["I2"] + p["m2"] * (p["lc2"] - lc2) ** 2 + mass * (position - lc2) ** 2
    return ArmParams.from_physical(p["m1"], m2, p["l1"], p["l2"], p["lc1"], lc2, p["I1"], I2,
                                   p["mu1"], p["mu2"])


def _cosine(rng: np.random.Generator, duration: float) -> _core.Trajectory:
    return _core.CosineTrajectory(rng.uniform(0.2, 1.0, 2), rng.uniform(0.2, 1.0, 2), (0.0, 0.0))


def _sines(rng: np.random.Generator, duration: float) -> _core.Trajectory:
    shape = (3, 2)
    return _core.SineSumTrajectory(rng.uniform(-0.5, 0.5, 2), rng.uniform(0.05, 0.3, shape),
                                   rng.uniform(0.1, 1.0, shape), rng.uniform(0, 2 * np.pi, shape),
                                   ramp_time=1.0)


def _point_to_point(rng: np.random.Generator, duration: float) -> _core.Trajectory:
    target = rng.uniform(-1.0, 1.0, 2)
    times, targets = [0.0], [target]
    t = 0.0
    while t < duration:
        t += rng.uniform(0.2, 2.0)  # rest
        times.append(t)
        targets.append(target)
        t += rng.uniform(0.4, 2.0)  # move
        target = rng.uniform(-1.0, 1.0, 2)
        times.append(t)
        targets.append(target)
    return _core.WaypointTrajectory(np.array(times), np.array(targets))


_TRAJECTORIES = {"cosine": _cosine, "sines": _sines, "point_to_point": _point_to_point}


def _choice(name: str, value: str, options: Tuple[str, ...]) -> None:
    if value not in options:
        raise ValueError(f"{name}: must be one of {options}, got {value!r}")


def random(
    seed: int,
    family: str = "mixed",
    fault: str = "any",
    sensor: Optional[Encoder] = None,
    duration: float = 30.0,
    controller: Optional[ControllerConfig] = None,
    initial_error: float = 0.0,
    effects: Union[str, PlantEffects] = "none",
    known_actuator: Optional[float] = None,
) -> Scenario:
    """A random scenario, a pure function of its arguments; `scenario.meta`
    records what was drawn.

    family: "cosine" (A_i in [0.2, 1] rad, f_i in [0.2, 1] Hz), "sines" (3
    sines per joint, ramped in from rest over 1 s), "point_to_point"
    (minimum-jerk moves of 0.4-2 s between targets in +-1 rad, rests of
    0.2-2 s, starting at rest) or "mixed" (one of them, equally likely).
    Payload, equally likely: none, the paper's, or a point mass of 0.2-1.5 kg
    on link 2, on over a random interval. fault: "none", "total" (h = 0),
    "partial" (h in [0.1, 0.9]) or "any" (one of them, equally likely), on a
    random joint at a random time in [5, duration - 2] s. initial_error: the
    controller starts from the nominal parameters each scaled by a factor
    uniform in [1 - e, 1 + e], redrawn until the set is physical (an
    adaptive controller judged from a model that is not the truth); drawn
    from a stream of its own, so the other draws are those of e = 0.
    effects: "none" (the ideal arm), a PlantEffects, or "realistic": drawn per
    run (a stream of its own too) Coulomb friction 0-0.2 N m and rotor
    inertia 0-0.02 kg m^2 per joint, a base tilted 0-3 degrees in a uniform
    direction (Table II's masses, and a payload's weight while it is held), an
    actuator lag of 0-3 ms, a delay of 0 or 1 period and torque noise of
    0-0.02 N m; the draws in meta (effect_*). known_actuator: None (the
    controller's model holds an ideal actuator), or f >= 0: its model
    (`ArmModel`) holds the plant's torque delay and f times its actuator lag,
    1 for an actuator identified right, 2 or 0.5 for a lag misjudged 2x; in
    meta (model_actuator_lag, model_torque_delay).
    """
    seed = _as_int("seed", seed)
    if seed < 0:
        raise ValueError(f"seed: must be >= 0 (got {seed})")
    _choice("family", family, FAMILIES + ("mixed",))
    _choice("fault", fault, FAULT_KINDS + ("any",))
    earliest, margin = FAULT_WINDOW
    if fault != "none" and not duration - margin > earliest:
        raise ValueError(f"duration: a fault needs duration > {earliest + margin} s (got {duration})")
    if not (_is_number(initial_error) and 0.0 <= initial_error <= 0.9):
        raise ValueError(f"initial_error: must be in [0, 0.9] (got {initial_error!r})")
    if known_actuator is not None and not (_is_number(known_actuator) and known_actuator >= 0.0):
        raise ValueError(f"known_actuator: needs None or a number >= 0 (got {known_actuator!r})")
    config = controller if controller is not None else ControllerConfig()
    initial = _initial_estimate(seed, float(initial_error))
    plant_effects, pull = _plant_effects(seed, effects)
    model = _model_of(plant_effects, known_actuator)
    rng = np.random.default_rng(seed)
    if family == "mixed":
        family = FAMILIES[rng.integers(len(FAMILIES))]
    desired = _TRAJECTORIES[family](rng, duration)
    meta = dict(seed=seed, family=family, payload="none", payload_mass=0.0, payload_position=0.0,
                payload_start=None, payload_end=None,
                fault="none", fault_joint=0, fault_time=None, fault_gain=1.0,
                initial_error=float(initial_error), effects=effects if isinstance(effects, str) else "given",
                **{f"effect_{k}": v for k, v in _effect_draws(plant_effects).items()},
                model_actuator_lag=model.actuator_lag, model_torque_delay=model.torque_delay,
                **{f"initial_{name}": float(v) for name, v in zip(PARAM_NAMES, initial.to_array())})

    events = _payload_events(rng, duration, meta, lambda m, r: _payload_gravity(plant_effects, pull, m, r))
    kind = FAULT_KINDS[rng.integers(len(FAULT_KINDS))] if fault == "any" else fault
    joint = int(rng.integers(1, 3))
    fault_time = rng.uniform(earliest, duration - margin) if duration - margin > earliest else np.nan
    gain = 0.0 if kind == "total" else rng.uniform(0.1, 0.9)
    if kind != "none":
        events.append(ActuatorFault(fault_time, joint, gain))
        meta.update(fault=kind, fault_joint=joint, fault_time=fault_time, fault_gain=gain)
    events.sort(key=lambda e: e.t)
    return Scenario(duration=duration, dt=config.dt, controller=config, desired=desired,
                    events=tuple(events), sensor=sensor, initial_estimate=initial,
                    effects=None if plant_effects == PlantEffects() else plant_effects,
                    model=None if model == ArmModel() else model, meta=meta)


def _model_of(effects: PlantEffects, known_actuator: Optional[float]) -> ArmModel:
    """The controller's arm model: Table II's, with the plant's actuator
    (its lag times `known_actuator`) where it is known."""
    if known_actuator is None:
        return ArmModel()
    return ArmModel(actuator_lag=known_actuator * effects.actuator_lag, torque_delay=effects.torque_delay)


def _initial_estimate(seed: int, error: float) -> ArmParams:
    """The nominal parameters, each scaled by U[1 - error, 1 + error], physical."""
    if error == 0.0:
        return ArmParams.nominal()
    rng = np.random.default_rng([seed, 0x1E57])  # a stream apart from the scenario's draws
    nominal = ArmParams.nominal().to_array()
    while True:
        c1, c2, c3, mu1, mu2 = nominal * rng.uniform(1.0 - error, 1.0 + error, 5)
        if c1 * c2 - c2 * c2 - c3 * c3 > 0.0:
            return ArmParams(c1, c2, c3, mu1, mu2)


EFFECTS = ("none", "realistic")


def _plant_effects(seed: int, effects) -> Tuple[PlantEffects, float]:
    """The run's plant effects (given, none, or drawn from realistic ranges)
    and the drawn tilt's in-plane pull g sin(tilt) [m/s^2] (0 unless drawn)."""
    if isinstance(effects, PlantEffects):
        return effects, 0.0
    _choice("effects", effects, EFFECTS)
    if effects == "none":
        return PlantEffects(), 0.0
    rng = np.random.default_rng([seed, 0xEFFEC7])  # a stream apart from the scenario's draws
    coulomb, armature = rng.uniform(0.0, 0.2, 2), rng.uniform(0.0, 0.02, 2)
    tilt, direction = np.radians(rng.uniform(0.0, 3.0)), rng.uniform(-np.pi, np.pi)
    drawn = PlantEffects.tilted(tilt, direction, coulomb=tuple(coulomb), armature=tuple(armature),
                                actuator_lag=rng.uniform(0.0, 0.003), torque_delay=int(rng.integers(0, 2)),
                                torque_noise=rng.uniform(0.0, 0.02), seed=seed)
    return drawn, G * np.sin(tilt)


def _payload_gravity(effects: PlantEffects, pull: float, mass: float, position: float) -> Optional[Pair]:
    """The plant's gravity while link 2 holds a point mass `mass` [kg] at
    `position` [m] from joint 2: the tilt's, plus the mass's weight; None
    when no tilt was drawn."""
    if pull == 0.0:
        return None
    g1, g2 = effects.gravity
    return (g1 + pull * mass * TABLE_II["l1"], g2 + pull * mass * position)


def _paper_payload_as_point_mass() -> Pair:
    """The point mass (m, r) on link 2 that turns the paper's nominal arm into
    its payload arm: dc2 = m r^2 and dc3 = m l1 r (0.923 kg at 0.148 m)."""
    change = ArmParams.payload().to_array() - ArmParams.nominal().to_array()
    position = TABLE_II["l1"] * change[1] / change[2]
    return change[2] / (TABLE_II["l1"] * position), position


def _effect_draws(effects: PlantEffects) -> dict:
    """The effects as flat meta entries (a sweep row's columns)."""
    draws = {}
    for name in ("coulomb", "armature", "gravity"):
        draws.update({f"{name}_j{j}": float(v) for j, v in enumerate(getattr(effects, name), 1)})
    draws.update(gravity_direction=effects.gravity_direction, actuator_lag=effects.actuator_lag,
                 torque_delay=effects.torque_delay, torque_noise=effects.torque_noise)
    return draws


def _payload_events(rng, duration: float, meta: dict, gravity_holding) -> list:
    """The payload's draws (always made, so the fault's draws after them do
    not depend on whether there is one) and its events, the plant's gravity
    `gravity_holding(mass, position)` with it; meta records them."""
    events = []
    payload = PAYLOAD_KINDS[rng.integers(len(PAYLOAD_KINDS))]
    start = rng.uniform(0.05, 0.8) * duration
    end = min(start + rng.uniform(2.0, 10.0), duration)
    mass, position = rng.uniform(0.2, 1.5), rng.uniform(0.1, TABLE_II["l2"])
    if payload != "none":
        held = ArmParams.payload() if payload == "paper" else with_point_mass(mass, position)
        point = _paper_payload_as_point_mass() if payload == "paper" else (mass, position)
        events.append(ParamChange(start, held, gravity_holding(*point)))
        if end < duration:
            events.append(ParamChange(end, ArmParams.nominal(), gravity_holding(0.0, 0.0)))
        meta.update(payload=payload, payload_start=start, payload_end=end)
        if payload == "point_mass":
            meta.update(payload_mass=mass, payload_position=position)
    return events
