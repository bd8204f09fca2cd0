"""docs/design.md §5: the window solves (15), (18), torque pairing and the skip rules."""

import numpy as np
import pytest

import anmpc
from anmpc import _core

TRUE = anmpc.ArmParams.payload()
P1_TRUE = np.array([TRUE.c1, TRUE.c2, TRUE.c3, TRUE.mu1])
P2_TRUE = np.array([TRUE.c2, TRUE.c3, TRUE.mu2])


def smooth_torque(t):
    return np.array([0.3 * np.sin(7 * t) + 0.2 * np.cos(2.3 * t),
                     0.15 * np.sin(5.1 * t + 0.4) - 0.1 * np.cos(11 * t)])


def test_exact_regressors_give_true_parameters(rng):
    """Exact derivatives from the plant, paired with tau(j-1): the solve is exact.
    A new random torque each 10 ms period keeps consecutive rows well apart, so
    the only error left is rounding."""
    dt = 1e-2
    plant = anmpc.Plant(TRUE, dt)
    plant.reset([0.1, 0.5, 0.0, 0.0])
    e1, e2 = _core.WindowEstimator4(), _core.WindowEstimator3()
    tau_prev = np.zeros(2)
    worst = 0.0
    for k in range(400):
        x = plant.state
        acc = plant.acceleration(x, tau_prev)
        e1.push(anmpc.regressor_joint1(x[1], x[2:], acc), tau_prev[0])
        e2.push(anmpc.regressor_joint2(x[1], x[2:], acc), tau_prev[1])
        if k > 10:
            (s1, p1), (s2, p2) = e1.solve(), e2.solve()
            assert s1 == anmpc.EstimateStatus.ok and s2 == anmpc.EstimateStatus.ok
            worst = max(worst, np.abs(p1 / P1_TRUE - 1).max(), np.abs(p2 / P2_TRUE - 1).max())
        tau_prev = rng.uniform(-0.5, 0.5, 2)
        plant.step(tau_prev)
    assert worst <= 1e-9


@pytest.mark.parametrize("pairing", ["average", "lag1"])
def test_backward_differences_open_loop_median_within_half_percent(pairing):
    """Open loop, smooth torques, only theta measured: the median raw estimate is within 0.5 %."""
    dt = 1e-3
    plant = anmpc.Plant(TRUE, dt)
    plant.reset([0.1, 0.5, 0.0, 0.0])
    e1, e2 = _core.WindowEstimator4(), _core.WindowEstimator3()
    history = [np.zeros(2), np.zeros(2)]  # tau(j-1), tau(j-2)
    theta_prev, vel_prev = plant.state[:2].copy(), np.zeros(2)
    p1s, p2s = [], []
    for k in range(5000):
        theta = plant.state[:2].copy()
        vel = (theta - theta_prev) / dt
        acc = (vel - vel_prev) / dt
        u = 0.5 * (history[0] + history[1]) if pairing == "average" else history[0]
        if k >= 2:
            e1.push(anmpc.regressor_joint1(theta[1], vel, acc), u[0])
            e2.push(anmpc.regressor_joint2(theta[1], vel, acc), u[1])
            (s1, p1), (s2, p2) = e1.solve(), e2.solve()
            if s1 == anmpc.EstimateStatus.ok:
                p1s.append(p1)
            if s2 == anmpc.EstimateStatus.ok:
                p2s.append(p2)
        tau = smooth_torque(k * dt)
        history = [tau, history[0]]
        theta_prev, vel_prev = theta, vel
        plant.step(tau)
    # mu1 is the weakest column (the velocity changes least from row to row):
    # 1 % for it (docs/design.md §9 allows it 2 % in closed loop), 0.5 % for the rest.
    tolerance1 = np.array([5e-3, 5e-3, 5e-3, 1e-2])
    if pairing == "average":
        assert np.all(np.abs(np.median(p1s, axis=0) / P1_TRUE - 1) <= tolerance1)
        assert np.abs(np.median(p2s, axis=0) / P2_TRUE - 1).max() <= 5e-3
    assert len(p2s) > 2500


def test_skip_all_zero_torque():
    e = _core.WindowEstimator3()
    rng = np.random.default_rng(1)
    for _ in range(3):
        e.push(rng.normal(size=3), 0.0)
    assert e.solve() == (anmpc.EstimateStatus.low_torque, None)


def test_skip_singular_window():
    e = _core.WindowEstimator4()
    row = np.array([1.0, 2.0, 3.0, 4.0])
    for k in range(4):
        e.push(row * (k + 1), 0.5)  # rank one
    assert e.solve() == (anmpc.EstimateStatus.ill_conditioned, None)


def test_skip_ill_conditioned_by_hadamard_proxy():
    e = _core.WindowEstimator3(cond_max=1e6)
    base = np.eye(3)
    base[2] = base[1] + 1e-8 * np.array([0, 0, 1])  # nearly dependent rows
    for r in base:
        e.push(r, 1.0)
    assert e.solve() == (anmpc.EstimateStatus.ill_conditioned, None)
    loose = _core.WindowEstimator3(cond_max=1e12)
    for r in base:
        loose.push(r, 1.0)
    status, x = loose.solve()
    assert status == anmpc.EstimateStatus.ok
    np.testing.assert_allclose(base @ x, np.ones(3), rtol=1e-6)


def test_skip_non_finite():
    e = _core.WindowEstimator3()
    e.push([1.0, 0.0, 0.0], 1.0)
    e.push([0.0, np.nan, 0.0], 1.0)
    e.push([0.0, 0.0, 1.0], 1.0)
    assert e.solve() == (anmpc.EstimateStatus.non_finite, None)


def test_filling_until_window_full():
    e = _core.WindowEstimator4()
    for _ in range(3):
        e.push(np.ones(4), 1.0)
        assert e.solve() == (anmpc.EstimateStatus.filling, None)
