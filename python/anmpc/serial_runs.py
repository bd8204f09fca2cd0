"""The n-joint chain's runs (docs/nlink.md, "The chain"): a random scenario
on any serial arm (`anmpc.Robot`), its closed loop on the simulated arm
(`_core.run_serial_loop`), and the run's metrics."""
from __future__ import annotations

import dataclasses
from typing import Any, Dict, Optional

import numpy as np

from . import _core
from .config import ControllerConfig

# What a random scenario draws (docs/nlink.md, "The chain's runs").
PAYLOAD_MASS = (0.0, 3.0)    # kg, gripped on the last link
PAYLOAD_OFFSET = 0.1         # m, its centre's largest distance from the last link's frame on each axis
FAULT_GAIN_PARTIAL = (0.2, 0.7)
EFFECTS = ("none", "realistic")
# The n-joint chain's own defaults where they differ from the two-link
# controller's (anmpc/serial_chain.hpp says why): its horizon, its t_max and
# its law through the actuator, as ControllerConfig changes.
_CHAIN = _core.serial_chain_defaults()
CONFIG_CHANGES = dict(t_max=(_CHAIN["t_max"],) * 2, horizon=_CHAIN["horizon"], law_actuator=_CHAIN["law_actuator"])


@dataclasses.dataclass(frozen=True)
class SerialScenario:
    """One run: the path q0 + a (sin(2 pi f t + phi) - sin phi) per joint, a
    payload gripped and released on the last link, an actuator fault (or
    none), the encoders and the arm's effects."""
    robot: str
    seed: int
    duration: float
    q0: np.ndarray
    amplitude: np.ndarray
    frequency: np.ndarray
    phase: np.ndarray
    truth: np.ndarray                  # the arm's parameters (the chain is given the same)
    payload_mass: float
    payload_offset: np.ndarray
    grip_time: float
    release_time: float
    fault_joint: int                   # -1: a healthy run
    fault_gain: float
    fault_time: float
    counts_per_rev: float = 2.0 ** 17
    actuator_lag: float = 0.0
    torque_delay: int = 0
    torque_noise: float = 0.0
    # The actuator as the chain knows it: None, ideal; f >= 0, the arm's
    # delay and f times its lag (1: identified right, 2 or 0.5: misjudged 2x).
    known_actuator: Optional[float] = 1.0
    dt: float = dataclasses.field(default_factory=lambda: _core.CoreConfig().dt)

    @property
    def model_actuator(self) -> Dict[str, Any]:
        """The chain's actuator_lag and torque_delay (run_serial_loop's keywords)."""
        if self.known_actuator is None:
            return dict(actuator_lag=0.0, torque_delay=0)
        return dict(actuator_lag=self.known_actuator * self.actuator_lag, torque_delay=self.torque_delay)

    def path(self, periods: int) -> np.ndarray:
        t = np.arange(periods)[:, None] * self.dt
        return self.q0 + self.amplitude * (np.sin(2 * np.pi * self.frequency * t + self.phase) - np.sin(self.phase))


def random_scenario(robot, seed: int, *, duration: float = 12.0, effects: str = "none",
                    counts_per_rev: float = 2.0 ** 17, healthy_share: float = 0.25,
                    known_actuator: Optional[float] = 1.0) -> SerialScenario:
    """A random run of `robot` (an anmpc.Robot): a path within its joint
    limits, a payload of PAYLOAD_MASS gripped at 2-4 s and released at 5-7 s,
    and with probability 1 - healthy_share a fault at 8-10 s on a random
    joint, half of them total and half partial (gain FAULT_GAIN_PARTIAL).
    effects="realistic": viscous and Coulomb friction and rotor inertia in
    the arm (known to the chain), an actuator lag of up to 2 ms, a delay of
    0 or 1 period (known to it as `known_actuator` says: SerialScenario's
    field) and torque noise (not known to it). The actuators saturate at the
    robot's torque_limit, which the chain's law clips to as well."""
    if effects not in EFFECTS:
        raise ValueError(f"effects: one of {EFFECTS}, got {effects!r}")
    if known_actuator is not None and not (np.isfinite(known_actuator) and known_actuator >= 0.0):
        raise ValueError(f"known_actuator: needs None or a finite number >= 0, got {known_actuator!r}")
    if not duration >= 11.0:
        raise ValueError(f"duration: must be >= 11 s (the fault comes at 8-10 s), got {duration!r}")
    rng = np.random.default_rng(seed)
    n = robot.dof
    lower, upper = (np.clip(x, -np.pi, np.pi) for x in (robot.model.lowerPositionLimit, robot.model.upperPositionLimit))
    middle, half = 0.5 * (lower + upper), 0.5 * (upper - lower)
    amplitude = rng.uniform(0.1, 0.4, n) * np.minimum(1.0, half / 2.0)
    q0 = middle + rng.uniform(-0.5, 0.5, n) * (half - 2.0 * amplitude)
    truth = robot.parameters().copy()
    extra: Dict[str, Any] = {}
    if effects == "realistic":
        joints = truth[10 * n:].reshape(n, 3)
        joints[:, 0] = rng.uniform(0.1, 0.5, n)    # N m s/rad
        joints[:, 1] = rng.uniform(0.05, 0.3, n)   # N m
        joints[:, 2] = rng.uniform(0.0, 0.05, n)   # kg m^2
        extra = dict(actuator_lag=float(rng.uniform(0.0, 2e-3)), torque_delay=int(rng.integers(0, 2)),
                     torque_noise=float(rng.uniform(0.0, 0.02)))
    healthy = rng.uniform() < healthy_share
    return SerialScenario(
        robot=robot.name, seed=seed, duration=duration, q0=q0, amplitude=amplitude,
        frequency=rng.uniform(0.1, 0.4, n), phase=rng.uniform(0, 2 * np.pi, n), truth=truth,
        payload_mass=float(rng.uniform(*PAYLOAD_MASS)),
        payload_offset=rng.uniform(-PAYLOAD_OFFSET, PAYLOAD_OFFSET, 3),
        grip_time=float(rng.uniform(2.0, 4.0)), release_time=float(rng.uniform(5.0, 7.0)),
        fault_joint=-1 if healthy else int(rng.integers(n)),
        fault_gain=0.0 if rng.uniform() < 0.5 else float(rng.uniform(*FAULT_GAIN_PARTIAL)),
        fault_time=float(rng.uniform(8.0, 10.0)), counts_per_rev=counts_per_rev, known_actuator=known_actuator,
        **extra)


def with_point_mass(parameters: np.ndarray, n: int, mass: float, offset: np.ndarray) -> np.ndarray:
    """`parameters` with a point mass at `offset` (in the last link's frame) added to the last link."""
    out = np.array(parameters, dtype=float)
    c = np.asarray(offset, dtype=float)
    inertia = mass * (c @ c * np.eye(3) - np.outer(c, c))
    out[10 * (n - 1):10 * n] += [mass, *(mass * c), inertia[0, 0], inertia[0, 1], inertia[1, 1],
                                 inertia[0, 2], inertia[1, 2], inertia[2, 2]]
    return out


def simulate(robot, scenario: SerialScenario, config: Optional[ControllerConfig] = None,
             substeps: int = 2) -> Dict[str, np.ndarray]:
    """The closed loop of `scenario` on `robot` (the same arm it was drawn
    for): the log of _core.run_serial_loop. `config`: the two-link
    controller's settings the chain shares (ControllerConfig.momentum_chain()
    by default)."""
    config = config or ControllerConfig.momentum_chain(**CONFIG_CHANGES)
    n = robot.dof
    periods = int(round(scenario.duration / scenario.dt))
    horizon = config.to_core().horizon
    path = scenario.path(periods + horizon)
    period = lambda t: int(round(t / scenario.dt))  # noqa: E731 - the events' periods
    gripped = with_point_mass(scenario.truth, n, scenario.payload_mass, scenario.payload_offset)
    events = [(period(scenario.grip_time), True, gripped), (period(scenario.release_time), True, scenario.truth)]
    if scenario.fault_joint >= 0:
        gains = np.ones(n)
        gains[scenario.fault_joint] = scenario.fault_gain
        events.append((period(scenario.fault_time), False, gains))
    plant = _core.SerialPlant(robot.serial_arm(), scenario.truth, scenario.dt, substeps=substeps,
                              actuator_lag=scenario.actuator_lag, torque_delay=scenario.torque_delay,
                              torque_noise=scenario.torque_noise, torque_limit=robot.torque_limit,
                              seed=scenario.seed)
    plant.reset(scenario.q0, np.zeros(n))
    return _core.run_serial_loop(plant, scenario.truth, config.to_core(), path[:periods], path[horizon:],
                                 counts_per_rev=scenario.counts_per_rev, torque_limit=robot.torque_limit,
                                 events=events, **scenario.model_actuator)


def run_metrics(scenario: SerialScenario, log: Dict[str, np.ndarray]) -> Dict[str, Any]:
    """One table row: the verdict against the truth and the tracking."""
    dt = scenario.dt
    flagged = np.flatnonzero(log["fault"].any(axis=1))
    first = int(flagged[0]) if flagged.size else -1
    fault_period = int(round(scenario.fault_time / dt)) if scenario.fault_joint >= 0 else log["fault"].shape[0]
    error = log["theta"] - scenario.path(log["theta"].shape[0])
    healthy_error = error[int(round(1.0 / dt)):fault_period]
    row: Dict[str, Any] = dict(
        robot=scenario.robot, seed=scenario.seed, fault_joint=scenario.fault_joint, fault_gain=scenario.fault_gain,
        payload_mass=scenario.payload_mass, false_alarm=0 <= first < fault_period,
        tracking_rms=float(np.sqrt(np.mean(healthy_error ** 2))),
        tracking_max=float(np.abs(error[:fault_period]).max()),
        payload_changes=int(log["payload_changes"][-1]))
    if scenario.fault_joint >= 0 and not row["false_alarm"]:
        row["detected"] = first >= 0
        if first >= 0:
            joint = int(np.flatnonzero(log["fault"][first])[0])
            row["isolation_error"] = joint != scenario.fault_joint
            row["delay"] = (first - fault_period) * dt
            later = min(first + int(round(1.0 / dt)), log["h_hat"].shape[0] - 1)
            row["h_error"] = float(abs(log["h_hat"][later, joint] - scenario.fault_gain))
    return row
