"""Faults beyond the paper's: sensor faults, partial and double actuator faults,
torque saturation. Each test shows what the controller does; none may crash or
emit a non-finite torque."""

import dataclasses

import numpy as np
import pytest

import anmpc

STOP = int(anmpc.Mode.SAFE_STOP)
EXCITATION = int(anmpc.Mode.EXCITATION)


def run(*events, duration=8.0, **config):
    base = anmpc.scenarios.paper(fault_time=None, payload_interval=None, duration=duration,
                                 controller=anmpc.ControllerConfig(**config))
    result = anmpc.simulate(dataclasses.replace(base, events=tuple(sorted(events, key=lambda e: e.t))))
    assert np.isfinite(result.tau).all()
    return result


def test_stuck_encoder_loses_tracking_and_is_not_detected():
    """A frozen angle looks like an arm that does not follow the desired path:
    the error trips excitation; the fault detector does not see a sensor fault."""
    r = run(anmpc.SensorFault(5.0, 1.0, 1, "stuck"), tau_max=2.0)
    stuck = (r.t >= 5.0) & (r.t < 6.0)
    assert np.all(r.theta_measured[stuck, 0] == r.theta[r.t == 5.0, 0])
    assert np.any(r.mode[stuck] == EXCITATION)
    assert r.fault_time(1) is None and r.fault_time(2) is None
    assert np.abs(r.tau).max() <= 2.0


def test_short_stuck_encoder_is_ridden_out():
    r = run(anmpc.SensorFault(5.0, 0.02, 2, "stuck"))
    assert np.all(r.mode == int(anmpc.Mode.ANMPC))
    late = r.t >= 6.0
    assert np.sqrt(np.mean(r.error[late] ** 2, axis=0)).max() < 1e-3


def test_dropped_samples_stop_safely():
    r = run(anmpc.SensorFault(5.0, 0.003, 1, "dropout"))
    first = np.flatnonzero(np.isnan(r.theta_measured[:, 0]))[0]
    assert r.t[first] == pytest.approx(5.0)
    assert np.all(r.mode[first:] == STOP) and np.all(r.mode[:first] != STOP)
    assert np.all(r.tau[first:] == 0.0)
    assert r.reason[-1] == anmpc.StopReason.non_finite_measurement


@pytest.mark.parametrize("joint", [1, 2])
def test_partial_fault_below_threshold_is_neither_detected_nor_compensated(joint):
    """h = 0.5 doubles P_joint = c / h: V doubles but stays under its threshold,
    so the method cannot flag it. The law mixes the doubled P_joint values with
    the other estimator's, a model that fits neither row, and tracking degrades
    (without tripping excitation within the run)."""
    r = run(anmpc.ActuatorFault(5.0, joint, 0.5), duration=12.0)
    assert r.fault_time(1) is None and r.fault_time(2) is None
    settled = r.t >= 6.5
    nominal_v = r.v[(r.t > 3) & (r.t < 5), joint - 1].mean()
    assert np.median(r.v[settled, joint - 1]) == pytest.approx(2 * nominal_v, rel=0.02)
    assert np.median(r.v[settled, joint - 1]) < r.v_threshold[joint - 1]
    columns = [0, 3] if joint == 1 else [1, 2, 4]  # what the law takes from P_joint
    truth = anmpc.ArmParams.nominal().to_array()[columns]
    np.testing.assert_allclose(np.median(r.estimate[settled][:, columns], axis=0), truth / 0.5, rtol=0.02)
    healthy = np.sqrt(np.mean(r.error[(r.t > 2) & (r.t < 5)] ** 2))
    assert np.sqrt(np.mean(r.error[settled] ** 2)) > 10 * healthy
    assert np.all(r.mode == int(anmpc.Mode.ANMPC))


def test_both_actuators_failing_stop_at_the_first_flag():
    r = run(anmpc.ActuatorFault(5.0, 1), anmpc.ActuatorFault(5.0, 2))
    flags = [t for t in (r.fault_time(1), r.fault_time(2)) if t is not None]
    assert flags and 5.0 <= min(flags) <= 5.25
    assert np.all(r.tau[r.t >= min(flags)] == 0.0)


def test_torque_saturation_bounds_the_paper_scenario():
    limit = np.array([0.5, 0.2])
    r = anmpc.simulate(anmpc.scenarios.paper(controller=anmpc.ControllerConfig(tau_max=tuple(limit))))
    assert np.isfinite(r.tau).all()
    assert np.all(np.abs(r.tau) <= limit)
    flagged = [t for t in (r.fault_time(1), r.fault_time(2)) if t is not None]
    if flagged:
        assert np.all(r.tau[r.t >= min(flagged)] == 0.0)


@pytest.mark.parametrize("event, match", [
    (anmpc.SensorFault(1.0, 0.0, 1), "duration must be > 0"),
    (anmpc.SensorFault(1.0, 0.5, 3), "joint must be 1 or 2"),
    (anmpc.SensorFault(1.0, 0.5, 1, "noisy"), "kind must be"),
    (anmpc.SensorFault(1.5, 1.0, 1), "must end by duration"),
])
def test_sensor_fault_rules(event, match):
    with pytest.raises(ValueError, match=f"^events: .*{match}"):
        anmpc.Scenario(duration=2.0, events=(event,))


def test_overlapping_sensor_faults_rejected():
    with pytest.raises(ValueError, match="^events: .*overlaps"):
        anmpc.Scenario(duration=2.0, events=(anmpc.SensorFault(0.5, 0.5, 1), anmpc.SensorFault(0.7, 0.1, 1)))


@pytest.mark.parametrize("config", [anmpc.ControllerConfig(on_fault="stop_faulted"),
                                    anmpc.ControllerConfig.momentum_chain(on_fault="stop_faulted")],
                         ids=["paper", "momentum"])
def test_stop_faulted_never_excites_after_a_flag(config):
    """With joint 2 failed and its torque off, the healthy joint 1 comes to
    rest and holds (docs/design.md §7, "Stops"); it is never driven by the
    excitation."""
    r = anmpc.simulate(anmpc.scenarios.paper(controller=config, fault_time=5.0, duration=12.0, payload_interval=None))
    flag = r.fault_time(2)
    assert flag is not None and r.fault_time(1) is None
    after = r.t >= flag
    assert not (r.mode[after] == int(anmpc.Mode.EXCITATION)).any()
    # Off from 10 ms after the flag: the momentum chain may first size a total
    # fault as partial and compensate for a few periods before it is total.
    np.testing.assert_array_equal(r.tau[r.t >= flag + 0.01, 1], 0.0)
    assert (r.mode[r.t >= flag + 0.01] == int(anmpc.Mode.SAFE_STOP)).all()
    assert np.ptp(r.theta[r.t >= r.t[-1] - 5.0, 0]) < 1e-3  # joint 1 held
