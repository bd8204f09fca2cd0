"""docs/design.md §1 simulation: RK4 plant against scipy, convergence order, energy, input rules."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import anmpc
from dynamics_reference import kinetic_energy, rhs

DT = 1e-3


def torque(k):
    t = k * DT
    return np.array([0.3 * np.sin(3 * t) + 0.1, -0.2 * np.cos(5 * t)])


def schedule(k):
    """Parameters and fault gains for period k: payload from 0.7 s, joint 2 fails at 1.4 s."""
    p = anmpc.ArmParams.payload() if k >= 700 else anmpc.ArmParams.nominal()
    h = (1.0, 0.0) if k >= 1400 else (1.0, 1.0)
    return p, h


def run_plant(substeps, periods=2000):
    plant = anmpc.Plant(anmpc.ArmParams.nominal(), DT, substeps)
    plant.reset([0.2, -0.3, 0.5, -0.4])
    for k in range(periods):
        p, h = schedule(k)
        plant.set_params(p)
        plant.set_fault_gains(*h)
        plant.step(torque(k))
    return plant.state


def reference_solution(periods=2000):
    x = np.array([0.2, -0.3, 0.5, -0.4])
    for k in range(periods):
        p, h = schedule(k)
        sol = solve_ivp(lambda t, y: rhs(y, torque(k), p.to_array(), h), (0, DT), x,
                        method="DOP853", rtol=1e-12, atol=1e-14)
        x = sol.y[:, -1]
    return x


@pytest.fixture(scope="module")
def reference():
    return reference_solution()


def test_plant_matches_scipy(reference):
    assert np.abs(run_plant(4) - reference).max() <= 1e-8


def test_fourth_order_convergence(reference):
    # Errors big enough to stand above the reference's own error: one substep per period.
    coarse = np.abs(run_plant(1, 600) - reference_solution(600)).max()
    fine = np.abs(run_plant(2, 600) - reference_solution(600)).max()
    assert 16 * 0.8 <= coarse / fine <= 16 * 1.2


def test_time_and_accessors():
    plant = anmpc.Plant(anmpc.ArmParams.nominal(), 0.002, 3)
    plant.reset([0, 0, 0, 0])
    for _ in range(500):
        plant.step([0.1, 0.0])
    assert plant.time == pytest.approx(1.0, abs=1e-15)
    assert plant.dt == 0.002 and plant.substeps == 3
    assert plant.params == anmpc.ArmParams.nominal()


def test_kinetic_energy_conserved_without_friction_and_torque():
    p = anmpc.ArmParams(0.0711, 0.0173, 0.0152, 0.0, 0.0)
    plant = anmpc.Plant(p, DT, 4)
    x0 = np.array([0.1, 0.7, 2.0, -3.0])
    plant.reset(x0)
    e0 = kinetic_energy(p.to_array(), x0)
    worst = 0.0
    for _ in range(10000):
        x = plant.step([0.0, 0.0])
        worst = max(worst, abs(kinetic_energy(p.to_array(), x) - e0) / e0)
    assert worst <= 1e-9


def test_friction_dissipates_exactly_its_power():
    p = anmpc.ArmParams.nominal()
    plant = anmpc.Plant(p, DT, 4)
    x = np.array([0.1, 0.7, 2.0, -3.0])
    plant.reset(x)
    e0 = kinetic_energy(p.to_array(), x)
    mu = np.array([p.mu1, p.mu2])
    # Integrate the dissipated power mu_i w_i^2 alongside, with Simpson's rule
    # on a finer grid given by scipy's dense output of the reference equations.
    sol = solve_ivp(lambda t, y: rhs(y, np.zeros(2), p.to_array(), (1, 1)), (0, 2.0), x,
                    method="DOP853", rtol=1e-12, atol=1e-14, dense_output=True)
    ts = np.linspace(0, 2.0, 20001)
    w = sol.sol(ts)[2:]
    power = (mu[:, None] * w ** 2).sum(axis=0)
    from scipy.integrate import simpson
    lost = simpson(power, x=ts)
    for _ in range(2000):
        x = plant.step([0.0, 0.0])
    e1 = kinetic_energy(p.to_array(), x)
    assert abs((e0 - e1) - lost) <= 1e-6 * lost


def test_acceleration_matches_reference(rng):
    plant = anmpc.Plant(anmpc.ArmParams.payload(), DT)
    plant.set_fault_gains(0.5, 1.0)
    x, tau = rng.normal(size=4), rng.normal(size=2)
    expected = rhs(x, tau, anmpc.ArmParams.payload().to_array(), (0.5, 1.0))[2:]
    np.testing.assert_allclose(plant.acceleration(x, tau), expected, rtol=1e-12)


@pytest.mark.parametrize("kwargs, match", [
    (dict(dt=0.0), "^dt: "), (dict(dt=-1e-3), "^dt: "), (dict(dt=float("nan")), "^dt: "),
    (dict(dt=1e-3, substeps=0), "^substeps: "),
])
def test_plant_construction_rules(kwargs, match):
    with pytest.raises(ValueError, match=match):
        anmpc.Plant(anmpc.ArmParams.nominal(), **kwargs)


@pytest.mark.parametrize("gains, match", [((1.5, 1.0), "^h1: "), ((1.0, -0.1), "^h2: "),
                                          ((float("nan"), 1.0), "^h1: ")])
def test_fault_gain_rules(gains, match):
    plant = anmpc.Plant(anmpc.ArmParams.nominal(), 1e-3)
    with pytest.raises(ValueError, match=match):
        plant.set_fault_gains(*gains)


@pytest.mark.parametrize("state, match", [([0, 0, 0], "^state: needs 4"),
                                          ([0, 0, np.nan, 0], "^state: every entry")])
def test_state_rules(state, match):
    plant = anmpc.Plant(anmpc.ArmParams.nominal(), 1e-3)
    with pytest.raises(ValueError, match=match):
        plant.reset(state)


@pytest.mark.parametrize("tau, match", [([0.0], "^tau: needs 2"), ([np.inf, 0.0], "^tau: every entry")])
def test_torque_rules(tau, match):
    plant = anmpc.Plant(anmpc.ArmParams.nominal(), 1e-3)
    plant.reset([0, 0, 0, 0])
    with pytest.raises(ValueError, match=match):
        plant.step(tau)
    assert np.all(plant.state == 0)


def test_fast_elbow_takes_exact_trig():
    """Above 50 rad/s the elbow moves beyond the angle addition's range within a
    period, and those RK4 stages take the exact sincos: the plant still follows
    scipy. The friction-free arm spins down through 50 rad/s under a braking
    torque, so both paths run."""
    params = anmpc.ArmParams(0.0711, 0.0173, 0.0152, 0.0, 0.0)
    brake = np.array([0.0, -0.05])
    plant = anmpc.Plant(params, DT, 4)
    x = np.array([0.1, 0.2, 0.0, 70.0])
    plant.reset(x)
    speeds = []
    for _ in range(400):
        plant.step(brake)
        sol = solve_ivp(lambda t, y: rhs(y, brake, params.to_array(), (1.0, 1.0)), (0, DT), x,
                        method="DOP853", rtol=1e-12, atol=1e-14)
        x = sol.y[:, -1]
        speeds.append(abs(plant.state[3]))
    assert max(speeds) > 55 and min(speeds) < 45  # both sides of max_shift / dt
    assert np.abs(plant.state - x).max() <= 1e-7  # 1.8e-8 measured: RK4 at 70 rad/s
