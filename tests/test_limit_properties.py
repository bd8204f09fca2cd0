"""Limits that hold (docs/design.md §7, "Limits"), as properties of long
closed-loop runs against the simulated arm: random references (steps,
ramps beyond the position and velocity limits, NaN bursts), 10^5 control
periods per config. The controller is reset a second into each stop, so a
run crosses many stops. Never, in any period: a commanded angle (the
reference the law steered toward) beyond the position limits or moving
faster than the velocity limit, a torque beyond tau_max, or the arm outside
the position limits while the excitation drives it."""

import math

import numpy as np
import pytest

import anmpc

DT = 1e-3
PERIODS = 100_000
CONFIGS = {
    "momentum": anmpc.ControllerConfig.momentum_chain(on_lost_tracking="excite"),
    "paper": anmpc.ControllerConfig(theta_min=(-1.5, -2.0), theta_max=(1.5, 2.0), velocity_max=(3.0, 4.0),
                                    tau_max=(10.0, 6.0), stop="controlled"),
}


def random_references(rng: np.random.Generator, periods: int, limit: np.ndarray, speed: float) -> np.ndarray:
    """Desired angles per period: holds, jumps to targets up to 1.3 times
    the position limit `limit`, ramps at up to 3 times `speed`, and bursts
    of NaN."""
    out = np.empty((periods, 2))
    k, current = 0, np.zeros(2)
    while k < periods:
        n = int(rng.integers(50, 1500))
        kind = rng.choice(["hold", "step", "ramp", "nan"], p=[0.3, 0.3, 0.3, 0.1])
        if kind == "step":
            current = rng.uniform(-1.3, 1.3, 2) * limit
        if kind == "ramp":
            n = min(n, 400)
            segment = current + np.outer(np.arange(1, n + 1) * DT, rng.uniform(-3.0, 3.0, 2) * speed)
            current = segment[-1]
        else:
            segment = np.tile(np.nan if kind == "nan" else current, (n, 1))
        out[k:k + n] = segment[:periods - k]
        k += n
    return out


def bounds(config):
    lo, hi = np.array(config.theta_min), np.array(config.theta_max)
    speed = np.broadcast_to(config.velocity_max, 2) if config.velocity_max is not None else np.full(2, np.inf)
    torque = np.broadcast_to(config.tau_max, 2) if config.tau_max is not None else np.full(2, np.inf)
    return lo, hi, speed, torque


@pytest.mark.parametrize("name", CONFIGS)
def test_no_commanded_angle_or_torque_beyond_its_limit_in_1e5_periods(name):
    config = CONFIGS[name]
    lo, hi, speed, torque_max = bounds(config)
    rng = np.random.default_rng(20261218)
    desired = random_references(rng, PERIODS + config.horizon, hi, float(speed.max()))
    plant = anmpc.Plant(anmpc.ArmParams.nominal(), DT)
    controller = anmpc.Controller(config)
    state, last_reference, stopped_at, seen = np.zeros(4), None, None, set()
    t = 0.0
    for k in range(PERIODS):
        t = k * DT
        tau = np.asarray(controller.step(t, state[:2], desired[k], desired[k + config.horizon]))
        info = controller.info
        seen.add(info.mode)
        assert np.all(np.abs(tau) <= torque_max), (k, tau)
        reference = np.asarray(info.reference)
        if np.all(np.isfinite(reference)):
            assert np.all((reference >= lo) & (reference <= hi)), (k, reference)
            if last_reference is not None and info.mode == anmpc.Mode.ANMPC:
                assert np.all(np.abs(reference - last_reference) <= speed * DT * (1 + 1e-9)), k
            last_reference = reference if info.mode == anmpc.Mode.ANMPC else None
        else:
            last_reference = None
        if info.mode == anmpc.Mode.EXCITATION:
            assert np.all((state[:2] >= lo) & (state[:2] <= hi)), (k, state)
        state = np.asarray(plant.step(tau))
        if info.mode == anmpc.Mode.SAFE_STOP:
            stopped_at = t if stopped_at is None else stopped_at
            if t - stopped_at >= 1.0:
                controller.reset()
                last_reference, stopped_at = None, None
    assert anmpc.Mode.SAFE_STOP in seen and anmpc.Mode.ANMPC in seen
    assert math.isfinite(t)
