"""docs/design.md §3, §4: reference (5)-(7) and predictive law (8)-(10) in closed form."""

import numpy as np
import pytest

import anmpc
from dynamics_reference import mass, nonlinear

DT, H = 1e-3, 10
HT = H * DT


def expected_torque(p, theta, vel, des, ahead, sigmoid="bipolar", t_max=10.0, beta=0.1):
    eps = des - theta
    if sigmoid == "bipolar":
        s = np.tanh(np.abs(eps) / (2 * beta))
    else:
        s = 1 / (1 + np.exp(-np.abs(eps) / beta))
    T = t_max * s
    decay = np.where(T > 0, np.exp(-HT / np.where(T > 0, T, 1)), 0.0)
    R = ahead - decay * eps
    acc = 2 / HT ** 2 * (R - vel * HT - theta)
    return mass(p.to_array(), theta[1]) @ acc + nonlinear(p.to_array(), theta[1], vel), R


@pytest.mark.parametrize("sigmoid", ["bipolar", "logistic"])
def test_first_two_steps_match_closed_form(sigmoid):
    cfg = anmpc.ControllerConfig(sigmoid=sigmoid)
    ctrl = anmpc.Controller(cfg)
    p = anmpc.ArmParams.nominal()
    th0, th1 = np.array([0.10, -0.20]), np.array([0.1003, -0.1998])
    des, ahead = np.array([0.12, -0.25]), np.array([0.13, -0.24])
    tau0 = ctrl.step(0.0, th0, des, ahead)  # history filled: velocity 0
    np.testing.assert_allclose(tau0, expected_torque(p, th0, np.zeros(2), des, ahead, sigmoid)[0],
                               rtol=1e-12)
    tau1 = ctrl.step(DT, th1, des, ahead)
    vel = (th1 - th0) / DT
    np.testing.assert_allclose(tau1, expected_torque(p, th1, vel, des, ahead, sigmoid)[0], rtol=1e-12)


def test_zero_time_coefficient_jumps_to_desired():
    cfg = anmpc.ControllerConfig(t_max=(0.0, 0.0))
    ctrl = anmpc.Controller(cfg)
    theta, ahead = np.array([0.1, 0.2]), np.array([0.3, 0.1])
    tau = ctrl.step(0.0, theta, np.array([0.2, 0.2]), ahead)
    acc = 2 / HT ** 2 * (ahead - theta)
    p = anmpc.ArmParams.nominal().to_array()
    np.testing.assert_allclose(tau, mass(p, theta[1]) @ acc, rtol=1e-12)


def test_predicted_angle_lands_on_reference(rng):
    """With the true model and exact state, (8) under the law's torque reaches R(k+H)."""
    cfg = anmpc.ControllerConfig(differentiation="exact")
    p = anmpc.ArmParams.nominal()
    for _ in range(20):
        ctrl = anmpc.Controller(cfg, p)
        x = np.concatenate([rng.uniform(-1, 1, 2), rng.normal(size=2)])
        des, ahead = x[:2] + rng.normal(0, 0.05, 2), x[:2] + rng.normal(0, 0.05, 2)
        tau = ctrl.step_exact(0.0, x, des, ahead, np.zeros(2))
        acc = np.linalg.solve(mass(p.to_array(), x[1]), tau - nonlinear(p.to_array(), x[1], x[2:]))
        predicted = x[:2] + x[2:] * HT + 0.5 * acc * HT ** 2
        _, R = expected_torque(p, x[:2], x[2:], des, ahead)
        np.testing.assert_allclose(predicted, R, rtol=1e-10, atol=1e-12)


def test_torque_saturation_bounds_every_torque():
    cfg = anmpc.ControllerConfig(tau_max=(0.05, 0.02))
    ctrl = anmpc.Controller(cfg)
    tau = ctrl.step(0.0, [0.0, 0.0], [0.4, -0.4], [0.4, -0.4])
    np.testing.assert_array_equal(np.abs(tau), [0.05, 0.02])
