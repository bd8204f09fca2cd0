"""The C++ core's serial-arm regressors (anmpc/serial_arm.hpp) without
Pinocchio: the paper's arm written as a joint table by hand, against the
two-link equations written again in tests/dynamics_reference.py and closed
forms; a sliding joint against Newton's law; bad tables. Against Pinocchio
on the UR5 and the Panda: tests/test_robot.py (long tier)."""

import numpy as np
import pytest

from anmpc import _core
from anmpc.plant import TABLE_II

import dynamics_reference as ref

GRAVITY = 9.81
WIDTH = 0.05


def paper_arm(gravity=(0.0, 0.0, -GRAVITY)):
    """Both joints about z, the second l1 along the first link's x."""
    identity = np.eye(3)
    return _core.SerialArm([identity, identity], [np.zeros(3), np.array([TABLE_II["l1"], 0.0, 0.0])],
                           [np.array([0.0, 0.0, 1.0])] * 2, [False, False], np.asarray(gravity, dtype=float))


def paper_parameters():
    """Table II as the 26 parameters: rods along x, inertia about each joint."""
    p = TABLE_II
    links = []
    for k in (1, 2):
        m, lc, inertia = p[f"m{k}"], p[f"lc{k}"], p[f"I{k}"]
        about_joint = inertia + m * lc * lc
        links += [m, m * lc, 0.0, 0.0, 0.0, 0.0, about_joint, 0.0, 0.0, about_joint]
    return np.array(links + [p["mu1"], 0.0, 0.0, p["mu2"], 0.0, 0.0])


def states(count=25, seed=3):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        yield rng.uniform(-np.pi, np.pi, 2), rng.normal(0, 2, 2), rng.normal(0, 5, 2)


def test_the_paper_arms_rows_are_the_two_link_equations():
    arm, pi, c = paper_arm(), paper_parameters(), ref.table_ii_c(TABLE_II)
    for q, v, a in states():
        mass = ref.mass(c, q[1])
        np.testing.assert_allclose(arm.momentum_regressor(q, v) @ pi, mass @ v, rtol=0, atol=1e-14)
        # Horizontal: the torque is M a + phi + psi, the viscous friction in it.
        np.testing.assert_allclose(arm.torque_regressor(q, v, a, WIDTH) @ pi, mass @ a + ref.nonlinear(c, q[1], v),
                                   rtol=0, atol=1e-13)
        np.testing.assert_allclose(arm.gravity_regressor(q) @ pi, 0.0, atol=1e-15)


def test_the_kinetic_gradient_is_dT_dq():
    """dT/dtheta2 = 1/2 v^T dM/dtheta2 v = -c3 sin(theta2) (v1^2 + v1 v2); T does not depend on theta1."""
    arm, pi, c = paper_arm(), paper_parameters(), ref.table_ii_c(TABLE_II)
    for q, v, _ in states():
        expected = np.array([0.0, -c[2] * np.sin(q[1]) * (v[0] ** 2 + v[0] * v[1])])
        np.testing.assert_allclose(arm.kinetic_gradient_regressor(q, v) @ pi, expected, rtol=0, atol=1e-14)


def test_the_rows_at_once_are_the_rows_one_by_one():
    arm = paper_arm((0.0, -GRAVITY, 0.0))
    for q, v, _ in states(5):
        momentum, gravity, gradient = arm.momentum_rows(q, v)
        np.testing.assert_array_equal(momentum, arm.momentum_regressor(q, v))
        np.testing.assert_array_equal(gravity, arm.gravity_regressor(q))
        np.testing.assert_array_equal(gradient, arm.kinetic_gradient_regressor(q, v))


def test_the_gravity_of_a_vertical_plane():
    """Gravity along -y, in the joints' plane: g(q) by hand."""
    arm, pi, p = paper_arm((0.0, -GRAVITY, 0.0)), paper_parameters(), TABLE_II
    for q, _, _ in states():
        outer = p["m2"] * p["lc2"] * GRAVITY * np.cos(q[0] + q[1])
        expected = np.array([(p["m1"] * p["lc1"] + p["m2"] * p["l1"]) * GRAVITY * np.cos(q[0]) + outer, outer])
        np.testing.assert_allclose(arm.gravity_regressor(q) @ pi, expected, rtol=0, atol=1e-13)


def test_the_dynamics_from_the_parameters():
    """rigid_torque, mass_matrix and acceleration against the two-link
    equations, rotor inertias on both joints (M11 and M22), friction left
    to the caller; and rigid_torque against the regressor without its
    friction columns."""
    arm, c = paper_arm(), ref.table_ii_c(TABLE_II)
    pi = paper_parameters()
    armature = np.array([0.01, 0.02])
    pi[22::3] = armature
    frictionless = np.concatenate([c[:3], [0.0, 0.0]])
    for q, v, a in states():
        mass = ref.mass(c, q[1]) + np.diag(armature)
        expected = mass @ a + ref.nonlinear(frictionless, q[1], v)
        np.testing.assert_allclose(arm.mass_matrix(pi, q), mass, rtol=0, atol=1e-15)
        np.testing.assert_allclose(arm.rigid_torque(pi, q, v, a), expected, rtol=0, atol=1e-13)
        np.testing.assert_allclose(arm.acceleration(pi, q, v, expected), a, rtol=1e-12, atol=1e-12)
        no_friction = pi.copy()
        no_friction[20::3] = no_friction[21::3] = 0.0
        np.testing.assert_allclose(arm.torque_regressor(q, v, a, WIDTH) @ no_friction, expected, rtol=0, atol=1e-13)


def test_the_joint_columns():
    """Per joint: viscous v, Coulomb v / sqrt(v^2 + w^2), rotor inertia a (p: v)."""
    arm = paper_arm()
    q, v, a = np.array([0.3, -0.2]), np.array([0.4, -0.01]), np.array([2.0, 3.0])
    torque, momentum = arm.torque_regressor(q, v, a, WIDTH)[:, 20:], arm.momentum_regressor(q, v)[:, 20:]
    sign = v / np.sqrt(v * v + WIDTH ** 2)
    np.testing.assert_array_equal(torque, [[v[0], sign[0], a[0], 0, 0, 0], [0, 0, 0, v[1], sign[1], a[1]]])
    np.testing.assert_array_equal(momentum, [[0, 0, v[0], 0, 0, 0], [0, 0, 0, 0, 0, v[1]]])


def test_a_sliding_joint_is_newtons_law():
    """One prismatic joint along a tilted axis: tau = m (a - g . axis), p = m v."""
    axis = np.array([0.6, 0.0, 0.8])
    gravity = np.array([0.0, 0.0, -GRAVITY])
    arm = _core.SerialArm([np.eye(3)], [np.zeros(3)], [axis], [True], gravity)
    m = 2.5
    pi = np.array([m, 0.1, 0.2, -0.3, 0.01, 0.0, 0.02, 0.0, 0.0, 0.03, 0.0, 0.0, 0.0])
    q, v, a = np.array([0.4]), np.array([1.2]), np.array([-0.7])
    np.testing.assert_allclose(arm.torque_regressor(q, v, a, WIDTH) @ pi, m * (a - gravity @ axis), rtol=1e-15)
    np.testing.assert_allclose(arm.momentum_regressor(q, v) @ pi, m * v, rtol=1e-15)
    np.testing.assert_allclose(arm.kinetic_gradient_regressor(q, v) @ pi, 0.0, atol=1e-15)


@pytest.mark.parametrize("change, field", [
    (dict(rotations=[np.diag([1.0, 1.0, -1.0])] * 2), "joint 0: rotation"),
    (dict(rotations=[2 * np.eye(3)] * 2), "joint 0: rotation"),
    (dict(axes=[np.array([0.0, 0.0, 1.0]), np.array([0.0, 1.0, 1.0])]), "joint 1: axis"),
    (dict(translations=[np.zeros(3), np.array([np.nan, 0.0, 0.0])]), "joint 1: every entry"),
    (dict(prismatic=[False]), "prismatic"),
    (dict(rotations=[np.eye(3)] * 9, translations=[np.zeros(3)] * 9, axes=[np.array([0.0, 0.0, 1.0])] * 9,
          prismatic=[False] * 9), "rotations"),
    (dict(gravity=np.array([0.0, np.inf, 0.0])), "gravity"),
])
def test_a_bad_table_names_the_field(change, field):
    table = dict(rotations=[np.eye(3)] * 2, translations=[np.zeros(3)] * 2, axes=[np.array([0.0, 0.0, 1.0])] * 2,
                 prismatic=[False, False], gravity=np.zeros(3))
    table.update(change)
    with pytest.raises(ValueError, match=field):
        _core.SerialArm(**table)


@pytest.mark.parametrize("call", [
    lambda arm: arm.momentum_regressor(np.zeros(3), np.zeros(2)),
    lambda arm: arm.gravity_regressor(np.array([0.0, np.nan])),
    lambda arm: arm.torque_regressor(np.zeros(2), np.zeros(2), np.zeros(2), 0.0),
    lambda arm: arm.mass_matrix(np.zeros(25), np.zeros(2)),
    lambda arm: arm.acceleration(np.full(26, np.nan), np.zeros(2), np.zeros(2), np.zeros(2)),
    lambda arm: arm.rigid_torque(paper_parameters(), np.zeros(2), np.zeros(2), np.zeros(1)),
])
def test_bad_states_are_refused(call):
    with pytest.raises(ValueError, match="q:|v:|a:|coulomb_width|parameters"):
        call(paper_arm())
