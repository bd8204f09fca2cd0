"""The n-joint plant (anmpc/serial_plant.hpp) without Pinocchio: the paper's
arm as a joint table against scipy-integrated two-link equations
(tests/dynamics_reference.py), energy, stiction, the actuator line's lag,
delay, noise, limit and gains against closed forms, a payload, bad input.
The Panda against scipy-integrated Pinocchio dynamics: tests/test_robot.py."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from anmpc import _core
from anmpc.plant import TABLE_II

import dynamics_reference as ref
from test_serial_arm import paper_arm, paper_parameters

DT = 1e-3


def one_joint(inertia=0.05):
    """One revolute joint about z, a rod's inertia about it, no gravity's work."""
    arm = _core.SerialArm([np.eye(3)], [np.zeros(3)], [np.array([0.0, 0.0, 1.0])], [False], np.array([0.0, 0.0, -9.81]))
    pi = np.zeros(13)
    pi[0], pi[9] = 1.0, inertia  # m, I_zz about the joint
    return arm, pi


def torque_at(k):
    return np.array([0.3 * np.sin(2.0 * k * DT), -0.1 * np.cos(3.0 * k * DT)])


def run_both(plant, x, c, periods):
    """`periods` of torque_at on the plant and, from the same state x, DOP853
    at 1e-12 on the two-link equations of c; the latter's final state."""
    for k in range(periods):
        tau = torque_at(k)
        plant.step(tau)
        x = solve_ivp(lambda _, y: ref.rhs(y, tau, c, (1.0, 1.0)), (0.0, DT), x, method="DOP853",
                      rtol=1e-12, atol=1e-12).y[:, -1]
    return x


def test_the_paper_arm_follows_scipy_integrated_two_link_equations():
    """Held torques, period by period: RK4 with four substeps is within
    1e-10 rad over a second."""
    plant = _core.SerialPlant(paper_arm(), paper_parameters(), DT)
    x = np.array([0.2, -0.4, 0.5, -0.3])
    plant.reset(x[:2], x[2:])
    x = run_both(plant, x, ref.table_ii_c(TABLE_II), 1000)
    np.testing.assert_allclose(plant.position, x[:2], rtol=0, atol=1e-10)
    np.testing.assert_allclose(plant.velocity, x[2:], rtol=0, atol=1e-9)
    assert plant.time == pytest.approx(1.0, abs=1e-12)


def test_without_torque_or_friction_the_kinetic_energy_is_kept():
    pi, c = paper_parameters(), ref.table_ii_c(TABLE_II)
    pi[20:] = 0.0
    frictionless = np.concatenate([c[:3], [0.0, 0.0]])
    plant = _core.SerialPlant(paper_arm(), pi, DT)
    plant.reset(np.array([0.1, 0.7]), np.array([2.0, -3.0]))
    start = ref.kinetic_energy(frictionless, np.concatenate([plant.position, plant.velocity]))
    for _ in range(2000):
        plant.step(np.zeros(2))
    end = ref.kinetic_energy(frictionless, np.concatenate([plant.position, plant.velocity]))
    assert abs(end - start) <= 1e-9 * start


def test_stiction_holds_below_the_friction_and_slides_above_it():
    arm, pi = one_joint()
    pi[11] = 0.5  # Coulomb friction [N m]
    plant = _core.SerialPlant(arm, pi, DT)
    plant.reset(np.zeros(1), np.zeros(1))
    for _ in range(500):
        plant.step(np.array([0.49]))
    assert plant.position[0] == 0.0 and plant.velocity[0] == 0.0
    for _ in range(500):
        plant.step(np.array([0.6]))
    # (0.6 - 0.5) / I for 0.5 s, from rest.
    np.testing.assert_allclose(plant.position[0], 0.5 * (0.1 / 0.05) * 0.5 ** 2, rtol=1e-9)
    np.testing.assert_allclose(plant.velocity[0], (0.1 / 0.05) * 0.5, rtol=1e-9)


def test_a_sliding_joint_stops_and_stays():
    """Viscous and Coulomb friction bring a coasting joint to rest, where it stays."""
    arm, pi = one_joint()
    pi[10], pi[11] = 0.01, 0.2
    plant = _core.SerialPlant(arm, pi, DT)
    plant.reset(np.zeros(1), np.array([1.0]))
    for _ in range(1000):
        plant.step(np.zeros(1))
    assert plant.velocity[0] == 0.0
    # Decelerated by (0.2 + 0.01 v) / I: stopped at about v0^2 I / (2 * 0.2), a little less.
    assert 0.118 < plant.position[0] < 0.125


def test_the_lag_delivers_the_closed_form_mean():
    """A step of the command from rest: the first period's mean delivered torque
    is u (1 - (lag / dt)(1 - e^(-dt / lag))), exactly for a lag solved exactly."""
    arm, pi = one_joint()
    lag, u = 0.003, 0.8
    plant = _core.SerialPlant(arm, pi, DT, actuator_lag=lag)
    plant.reset(np.zeros(1), np.zeros(1))
    plant.step(np.array([u]))
    np.testing.assert_allclose(plant.applied_torque, u * (1.0 - lag / DT * (1.0 - np.exp(-DT / lag))), rtol=1e-12)
    for k in range(1, 5):
        plant.step(np.array([u]))
    # The fifth period: the mean of u (1 - e^(-t / lag)) over [4 dt, 5 dt].
    mean = u * (1.0 - lag / DT * (np.exp(-4 * DT / lag) - np.exp(-5 * DT / lag)))
    np.testing.assert_allclose(plant.applied_torque, mean, rtol=1e-12)


def test_the_delay_limit_and_gains():
    arm, pi = one_joint()
    plant = _core.SerialPlant(arm, pi, DT, torque_delay=3, torque_limit=np.array([0.5]))
    plant.reset(np.zeros(1), np.zeros(1))
    commands = [0.1, 0.2, 0.9, -0.3, 0.4, 0.0]
    applied = []
    for k, tau in enumerate(commands):
        if k == 4:
            plant.set_fault_gains(np.array([0.5]))
        plant.step(np.array([tau]))
        applied.append(plant.applied_torque[0])
    # Periods 0-2 act on zeros; then the commands of three periods before, limited to 0.5, halved from period 4.
    np.testing.assert_array_equal(applied, [0.0, 0.0, 0.0, 0.1, 0.5 * 0.2, 0.5 * 0.5])


def test_the_torque_noise_is_standard_normal_times_its_size():
    arm = paper_arm()
    pi = paper_parameters()
    plant = _core.SerialPlant(arm, pi, DT, torque_noise=0.05, seed=11)
    plant.reset(np.zeros(2), np.zeros(2))
    draws = []
    for _ in range(20000):
        plant.step(np.zeros(2))
        draws.append(plant.applied_torque)
    draws = np.array(draws) / 0.05
    n = len(draws)
    assert np.all(np.abs(draws.mean(axis=0)) < 4.0 / np.sqrt(n))
    np.testing.assert_allclose(draws.std(axis=0), 1.0, atol=4.0 * np.sqrt(0.5 / n))
    assert abs(np.corrcoef(draws.T)[0, 1]) < 4.0 / np.sqrt(n)


def test_a_payload_changes_the_arm_from_then_on():
    """set_parameters: the two-link equations of the heavier arm from there."""
    p = dict(TABLE_II, m2=TABLE_II["m2"] + 1.0)
    pi_heavy = paper_parameters()
    # 1 kg more on link 2 at its centre: its m, m c_x and inertia about the joint.
    pi_heavy[10] += 1.0
    pi_heavy[11] += 1.0 * p["lc2"]
    pi_heavy[16] += 1.0 * p["lc2"] ** 2
    pi_heavy[19] += 1.0 * p["lc2"] ** 2
    plant = _core.SerialPlant(paper_arm(), paper_parameters(), DT)
    plant.reset(np.array([0.1, 0.2]), np.zeros(2))
    plant.set_parameters(pi_heavy)
    x = run_both(plant, np.array([0.1, 0.2, 0.0, 0.0]), ref.table_ii_c(p), 200)
    np.testing.assert_allclose(plant.position, x[:2], rtol=0, atol=1e-11)


@pytest.mark.parametrize("change, field", [
    (dict(dt=0.0), "dt"), (dict(substeps=0), "substeps"), (dict(torque_delay=65), "torque_delay"),
    (dict(actuator_lag=-1e-3), "actuator_lag"), (dict(torque_noise=np.nan), "torque_noise"),
    (dict(torque_limit=np.array([0.0, 1.0])), "torque_limit"), (dict(torque_limit=np.ones(3)), "torque_limit"),
    (dict(parameters=np.zeros(25)), "parameters"), (dict(parameters=-np.ones(26)), "parameters"),
])
def test_bad_input_names_the_field(change, field):
    arguments = dict(arm=paper_arm(), parameters=paper_parameters(), dt=DT)
    arguments.update(change)
    with pytest.raises(ValueError, match=field):
        _core.SerialPlant(**arguments)


def test_bad_steps_are_refused_and_change_nothing():
    plant = _core.SerialPlant(paper_arm(), paper_parameters(), DT)
    plant.reset(np.zeros(2), np.zeros(2))
    for call, field in ((lambda: plant.step(np.array([np.nan, 0.0])), "tau"), (lambda: plant.step(np.zeros(3)), "tau"),
                        (lambda: plant.reset(np.zeros(2), np.zeros(1)), "v"),
                        (lambda: plant.set_fault_gains(np.array([1.0])), "gains")):
        with pytest.raises(ValueError, match=field):
            call()
    assert plant.time == 0.0 and np.all(plant.position == 0.0)
