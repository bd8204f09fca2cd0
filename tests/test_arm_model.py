"""docs/design.md §1: lumped parameters, rigid-body terms, regressor identity, ArmParams rules."""

import numpy as np
import pytest

import anmpc
from conftest import TABLE_II
from dynamics_reference import mass, nonlinear


def test_from_physical_reproduces_table_ii_with_l1_erratum():
    p = anmpc.ArmParams.from_physical(**TABLE_II)
    assert round(p.c1, 4) == 0.0711
    assert round(p.c2, 4) == 0.0173
    assert round(p.c3, 4) == 0.0152
    # The paper's printed m2*l2^2 would give a different c1: the erratum matters.
    misprint = TABLE_II["m1"] * TABLE_II["lc1"] ** 2 + TABLE_II["m2"] * (
        TABLE_II["l2"] ** 2 + TABLE_II["lc2"] ** 2) + TABLE_II["I1"] + TABLE_II["I2"]
    assert round(misprint, 4) != 0.0711


def test_nominal_and_payload_values():
    assert anmpc.ArmParams.nominal().to_array().tolist() == [0.0711, 0.0173, 0.0152, 0.0390, 0.0350]
    assert anmpc.ArmParams.payload().to_array().tolist() == [0.1502, 0.0374, 0.0483, 0.0390, 0.0400]


def test_params_value_semantics():
    a = anmpc.ArmParams(0.1, 0.02, 0.01, 0.03, 0.04)
    assert a == anmpc.ArmParams(0.1, 0.02, 0.01, 0.03, 0.04)
    assert a != anmpc.ArmParams.nominal()
    assert hash(a) == hash(anmpc.ArmParams(0.1, 0.02, 0.01, 0.03, 0.04))
    assert "c1=0.1" in repr(a) and "mu2=0.04" in repr(a)
    with pytest.raises(AttributeError):
        a.c1 = 1.0


def test_mass_matrix_and_bias_match_reference(rng):
    p = anmpc.ArmParams.payload()
    for _ in range(50):
        th2, w = rng.uniform(-4, 4), rng.normal(size=2) * 3
        np.testing.assert_allclose(anmpc.mass_matrix(p, th2), mass(p.to_array(), th2), rtol=1e-14)
        acc = rng.normal(size=2)
        expected = mass(p.to_array(), th2) @ acc + nonlinear(p.to_array(), th2, w)
        np.testing.assert_allclose(anmpc.inverse_dynamics(p, th2, w, acc), expected, rtol=1e-12)


def test_regressor_identity(rng):
    for _ in range(200):
        c = rng.uniform(0.01, 0.2, size=3)
        c[0] = c[1] + c[2] ** 2 / c[1] + 0.01  # keep det M > 0 for every theta2
        mu = rng.uniform(0, 0.1, size=2)
        p = anmpc.ArmParams(c[0], c[1], c[2], mu[0], mu[1])
        th2, w, a = rng.uniform(-4, 4), rng.normal(size=2) * 5, rng.normal(size=2) * 50
        torque = mass(p.to_array(), th2) @ a + nonlinear(p.to_array(), th2, w)
        row1 = anmpc.regressor_joint1(th2, w, a)
        row2 = anmpc.regressor_joint2(th2, w, a)
        got = np.array([row1 @ [p.c1, p.c2, p.c3, p.mu1], row2 @ [p.c2, p.c3, p.mu2]])
        scale = np.abs(mass(p.to_array(), th2) @ a).max() + np.abs(nonlinear(p.to_array(), th2, w)).max()
        assert np.abs(got - torque).max() <= 1e-12 * scale


@pytest.mark.parametrize("field, values, rule", [
    ("c1", (np.nan, 0.0173, 0.0152, 0.039, 0.035), "finite"),
    ("c2", (0.0711, np.inf, 0.0152, 0.039, 0.035), "finite"),
    ("c3", (0.0711, 0.0173, -np.inf, 0.039, 0.035), "finite"),
    ("mu1", (0.0711, 0.0173, 0.0152, np.nan, 0.035), "finite"),
    ("mu2", (0.0711, 0.0173, 0.0152, 0.039, np.nan), "finite"),
    ("c1", (0.0, 0.0173, 0.0152, 0.039, 0.035), "> 0"),
    ("c2", (0.0711, -0.01, 0.0152, 0.039, 0.035), "> 0"),
    ("mu1", (0.0711, 0.0173, 0.0152, -0.001, 0.035), ">= 0"),
    ("mu2", (0.0711, 0.0173, 0.0152, 0.039, -0.001), ">= 0"),
    ("c3", (0.0711, 0.0173, 0.05, 0.039, 0.035), "positive definite"),
])
def test_arm_params_rejects(field, values, rule):
    with pytest.raises(ValueError, match=rf"^{field}: .*{rule}"):
        anmpc.ArmParams(*values)
