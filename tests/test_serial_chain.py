"""The n-joint chain (anmpc/serial_chain.hpp) in closed loop on the simulated
arm, without Pinocchio: the paper's arm written as a joint table by hand
(tests/test_serial_arm.py), turning in a vertical plane so that gravity
acts. Its residual against the plant's articulated-body dynamics; a fault's
joint and size and a payload's mass against the values put into the plant.
The UR5 and the Panda: bench/nlink_sweep.py."""

import numpy as np
import pytest

import anmpc
from anmpc import _core, serial_runs

from test_serial_arm import paper_arm, paper_parameters

DT = 1e-3
VERTICAL = (0.0, -9.81, 0.0)  # in the arm's plane


def path(periods, horizon=10):
    t = np.arange(periods + horizon)[:, None] * DT
    q = np.array([0.3, 0.6]) + np.array([0.5, 0.7]) * np.sin(2 * np.pi * np.array([0.3, 0.45]) * t)
    return q[:periods], q[horizon:]


def run(seconds, events=(), counts_per_rev=0.0, model=None, config=None, plant_actuator=None, **kwargs):
    """The closed loop from the path's start; plant_actuator: the plant's
    actuator_lag and torque_delay (kwargs: run_serial_loop's, the chain's)."""
    arm, truth = paper_arm(VERTICAL), paper_parameters()
    config = config or anmpc.ControllerConfig.momentum_chain(**serial_runs.CONFIG_CHANGES)
    desired, ahead = path(int(seconds / DT), config.to_core().horizon)
    plant = _core.SerialPlant(arm, truth, DT, substeps=4, **(plant_actuator or {}))
    plant.reset(desired[0], np.zeros(2))
    log = _core.run_serial_loop(plant, truth if model is None else model, config.to_core(), desired, ahead,
                                counts_per_rev=counts_per_rev, events=list(events), **kwargs)
    return log, desired


def test_on_the_true_model_the_residual_is_zero_and_the_arm_tracks():
    """Exact angles: the chain's momentum rows and the plant's dynamics (the
    articulated-body algorithm, RK4) agree, so the residual is zero up to
    the rows' trapezoidal rule, far below the torques."""
    log, desired = run(4.0)
    after_start = slice(1000, None)  # the start: the filters settle from rest
    assert np.abs(log["torque"][after_start]).max() > 1.0
    assert np.abs(log["residual"][after_start]).max() < 1e-3
    assert not log["fault"].any() and log["payload_changes"][-1] == 0
    assert np.sqrt(np.mean((log["theta"] - desired)[after_start] ** 2)) < 1e-4


@pytest.mark.parametrize("joint, gain", [
    pytest.param(0, 0.5, marks=pytest.mark.xfail(strict=True, reason=(
        "a payload at the last link's frame origin, the elbow, moves joint 0's torque alone: under the "
        "payload prior (3 kg) the test cannot tell it from this fault and waits (docs/nlink.md; with a "
        "0.3 kg prior it is flagged in 23 ms, h_hat 0.500)"))),
    (1, 0.0)])
def test_a_fault_is_flagged_on_its_joint_with_its_size(joint, gain):
    """At 2^16 counts/rev: flagged within 0.1 s on the faulted joint only,
    the size one second on within 0.05 of the gain put into the plant."""
    gains = np.ones(2)
    gains[joint] = gain
    start = 3000
    log, _ = run(5.0, events=[(start, False, gains)], counts_per_rev=2.0 ** 16)
    flagged = np.flatnonzero(log["fault"].any(axis=1))
    assert flagged.size and start <= flagged[0] <= start + 100
    assert np.flatnonzero(log["fault"][flagged[0]]).tolist() == [joint]
    assert abs(log["h_hat"][flagged[0] + 1000, joint] - gain) < 0.05


def test_a_known_actuator_is_neither_fault_nor_noise():
    """A lag of 3 ms and a delay of 2 periods in the plant (its actuator line,
    the lag solved at RK4's stages): told them, the chain's delivered torque
    (each period's mean, in closed form) keeps the residual at the ideal
    actuator's level and its law, predicting through them, tracks; not told,
    the law rings and the residual is tens of N m."""
    actuator = dict(actuator_lag=3e-3, torque_delay=2)
    after_start = slice(1000, None)

    def outcome(log, desired):
        error = (log["theta"] - desired)[after_start]
        return np.abs(log["residual"][after_start]).max(), np.sqrt(np.mean(error ** 2))

    told_residual, told_rms = outcome(*run(4.0, plant_actuator=actuator, **actuator))
    assert told_residual < 1e-3 and told_rms < 5e-4
    blind_residual, blind_rms = outcome(*run(4.0, plant_actuator=actuator))
    assert blind_residual > 1.0 and blind_rms > 5e-3


def with_mass(parameters, mass, centre):
    return serial_runs.with_point_mass(parameters, 2, mass, np.asarray(centre))


def test_a_payload_is_no_fault_and_its_mass_is_measured():
    """1 kg gripped 0.1 m out on link 2 at 3 s and released at 6 s: no
    flag; the model takes its mass on within 5 % and its centre within
    1.5 cm (0.3 s of motion at 2^16 counts/rev), then lets it go."""
    truth = paper_parameters()
    gripped = with_mass(truth, 1.0, (0.1, 0.0, 0.0))
    log, _ = run(9.0, events=[(3000, True, gripped), (6000, True, truth)], counts_per_rev=2.0 ** 16)
    assert not log["fault"].any()
    changes = np.flatnonzero(np.diff(log["payload_changes"])) + 1
    assert changes.size >= 2 and 3000 < changes[0] < 3500 and 6000 < changes[-1] < 6500
    log_held, _ = run(5.5, events=[(3000, True, gripped)], counts_per_rev=2.0 ** 16)
    held = log_held["model"][10:20] - truth[10:20]
    assert held[0] == pytest.approx(1.0, rel=0.05)
    np.testing.assert_allclose(held[1:4], [0.1, 0.0, 0.0], atol=0.015)  # m c
    assert np.abs(log["model"][10:20] - truth[10:20]).max() < 0.05


def test_the_arm_is_held_while_a_payload_is_measured():
    """2 kg gripped 0.1 m out on link 2 (its own mass is about 1 kg): while
    the chain measures it, the residual taken off the command holds the arm
    within 20 mrad (without it, the model as given let it sag 39 mrad), and
    within 2.5 mrad once it is adopted."""
    truth = paper_parameters()
    log, desired = run(6.0, events=[(3000, True, with_mass(truth, 2.0, (0.1, 0.0, 0.0)))],
                       counts_per_rev=2.0 ** 16)
    error = np.abs(log["theta"] - desired)
    assert not log["fault"].any() and log["payload_changes"][-1] >= 1
    assert error[3000:4000].max() < 0.02 and error[4000:].max() < 2.5e-3


def test_a_bad_input_names_the_field():
    truth = paper_parameters()
    broken = truth.copy()
    broken[10] = -1.0  # link 2's mass
    with pytest.raises(ValueError, match="model: link 1"):
        run(0.1, model=broken)
    with pytest.raises(ValueError, match="events: period"):
        run(0.1, events=[(10 ** 6, False, np.ones(2))])
    with pytest.raises(ValueError, match="gains"):
        run(0.1, events=[(5, False, np.array([1.0, -0.5]))])
    with pytest.raises(ValueError, match="t_max"):
        run(0.1, config=anmpc.ControllerConfig.momentum_chain(t_max=(0.3, 0.4)))
    with pytest.raises(ValueError, match="torque_limit"):
        run(0.1, torque_limit=np.array([1.0, 0.0]))
    with pytest.raises(ValueError, match="payload_window"):
        run(0.1, payload_window=0.0)
    with pytest.raises(ValueError, match="actuator_lag"):
        run(0.1, actuator_lag=-1e-3)
    with pytest.raises(ValueError, match="actuator_lag.*32 periods"):
        run(0.1, actuator_lag=0.1)  # the law would predict through 100 periods
    with pytest.raises(ValueError, match="torque_delay"):
        run(0.1, torque_delay=_core.CoreArmModel.max_torque_delay + 1)
    arm = paper_arm(VERTICAL)
    plant = _core.SerialPlant(arm, truth, DT)
    with pytest.raises(ValueError, match="desired"):
        _core.run_serial_loop(plant, truth, anmpc.ControllerConfig.momentum_chain().to_core(), np.zeros((5, 3)),
                              np.zeros((5, 3)))
