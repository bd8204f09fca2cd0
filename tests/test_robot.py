"""An arm from its URDF through Pinocchio (anmpc.robot): the paper's arm
against the built-in two-link model and closed forms, the momentum rows
against scipy-integrated dynamics, the base parameters, the physical check.
In the long tier, which .ci/run runs with the `nlink` extra installed."""

import dataclasses
import re

import numpy as np
import pytest
from scipy.integrate import quad_vec, solve_ivp

import anmpc
from anmpc import _core, robot
from anmpc.extras import MissingExtra
from anmpc.plant import TABLE_II

pytestmark = pytest.mark.long
pin = pytest.importorskip("pinocchio")

GRAVITY = 9.81


def example(name):
    """An example-robot-data arm; skipped where that package is missing (.ci/run installs it)."""
    try:
        return robot.Robot.from_example(name)
    except ValueError as missing:
        pytest.skip(str(missing))


def table_ii():
    p = TABLE_II
    return anmpc.ArmParams.from_physical(p["m1"], p["m2"], p["l1"], p["l2"], p["lc1"], p["lc2"], p["I1"],
                                         p["I2"], p["mu1"], p["mu2"])


def vertical(arm):
    """The same arm in a vertical plane: gravity along -y, in the joints' plane."""
    arm.model.gravity.linear = np.array([0.0, -GRAVITY, 0.0])
    return arm


def gravity_torque(q):
    """g(q) of the paper's arm in a vertical plane, by hand."""
    p = TABLE_II
    outer = p["m2"] * p["lc2"] * GRAVITY * np.cos(q[0] + q[1])
    return np.array([(p["m1"] * p["lc1"] + p["m2"] * p["l1"]) * GRAVITY * np.cos(q[0]) + outer, outer])


def states(count, seed=0):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        yield rng.uniform(-np.pi, np.pi, 2), rng.normal(0, 1.5, 2), rng.normal(0, 3.0, 2)


def test_the_repositorys_urdf_is_table_ii():
    assert robot.paper_arm_urdf() == (robot.pathlib.Path(robot.__file__).parent / "data" / "paper_arm.urdf").read_text()


def test_the_paper_arms_urdf_has_the_built_in_dynamics():
    arm, params = robot.Robot.paper_arm(), table_ii()
    assert arm.dof == 2 and arm.joint_names == ("joint1", "joint2")
    for q, v, a in states(50):
        expected = _core.inverse_dynamics(params, q[1], v, a)
        np.testing.assert_allclose(arm.torque_regressor(q, v, a) @ arm.parameters(), expected, rtol=0, atol=1e-12)
        np.testing.assert_allclose(arm.momentum_regressor(q, v) @ arm.parameters(),
                                   _core.mass_matrix(params, q[1]) @ v, rtol=0, atol=1e-12)


def test_the_gravity_and_kinetic_gradient_regressors_against_closed_forms():
    arm, params = vertical(robot.Robot.paper_arm()), table_ii()
    for q, v, _ in states(20, seed=1):
        np.testing.assert_allclose(arm.gravity_regressor(q) @ arm.parameters(), gravity_torque(q), rtol=0, atol=1e-12)
        # T = v' M v / 2 with M's only q dependence c3 cos q2 (docs/design.md §1).
        gradient = np.array([0.0, -params.c3 * np.sin(q[1]) * (v[0] ** 2 + v[0] * v[1])])
        np.testing.assert_allclose(arm.kinetic_gradient_regressor(q, v) @ arm.parameters(), gradient,
                                   rtol=0, atol=1e-9)


@pytest.mark.parametrize("name", ["paper_arm", "ur5", "panda"])
def test_the_cores_serial_arm_is_pinocchios(name):
    """The C++ core's Newton-Euler regressors against Pinocchio's: the torque,
    momentum and gravity rows to round-off; the exact kinetic gradient
    against C(q, v)^T v (Pinocchio's Coriolis matrix, for which dM/dt = C + C^T)
    and against the central differences of kinetic_gradient_regressor."""
    arm = robot.Robot.paper_arm() if name == "paper_arm" else example(name)
    core, pi, data = arm.serial_arm(), arm.parameters(), arm.model.createData()
    rng = np.random.default_rng(7)
    for _ in range(20):
        q, v, a = arm.random_q(rng), rng.normal(0, 1.5, arm.dof), rng.normal(0, 3.0, arm.dof)
        for mine, theirs in ((core.torque_regressor(q, v, a, 0.05), arm.torque_regressor(q, v, a, 0.05)),
                             (core.momentum_regressor(q, v), arm.momentum_regressor(q, v)),
                             (core.gravity_regressor(q), arm.gravity_regressor(q))):
            np.testing.assert_allclose(mine, theirs, rtol=0, atol=1e-12 * max(1.0, np.abs(theirs).max()))
        gradient = core.kinetic_gradient_regressor(q, v)
        coriolis = pin.computeCoriolisMatrix(arm.model, data, q, v)
        np.testing.assert_allclose(gradient @ pi, coriolis.T @ v, rtol=0, atol=1e-12 * max(1.0, np.abs(v).max() ** 2))
        np.testing.assert_allclose(gradient, arm.kinetic_gradient_regressor(q, v), rtol=0, atol=1e-8)


@pytest.mark.parametrize("name", ["paper_arm", "ur5", "panda"])
def test_the_cores_dynamics_are_pinocchios(name):
    """rigid_torque, mass_matrix and acceleration from the parameters against
    Pinocchio's rnea, crba and aba, with rotor inertias on every joint."""
    arm = robot.Robot.paper_arm() if name == "paper_arm" else example(name)
    core, rng, n = arm.serial_arm(), np.random.default_rng(5), arm.dof
    pi = arm.parameters()
    pi[10 * n + 2::3] = rng.uniform(0.01, 0.1, n)
    model = arm.model.copy()
    model.armature = pi[10 * n + 2::3].copy()
    data = model.createData()
    for _ in range(20):
        q, v, a, tau = arm.random_q(rng), rng.normal(0, 1.5, n), rng.normal(0, 3.0, n), rng.normal(0, 5.0, n)
        mass = pin.crba(model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        for mine, theirs in ((core.rigid_torque(pi, q, v, a), pin.rnea(model, data, q, v, a)),
                             (core.mass_matrix(pi, q), mass), (core.acceleration(pi, q, v, tau), pin.aba(model, data, q, v, tau))):
            np.testing.assert_allclose(mine, theirs, rtol=0, atol=1e-12 * max(1.0, np.abs(theirs).max()))


def test_the_cores_built_in_panda_is_example_robot_datas():
    """anmpc/panda_arm.hpp, the Panda for C++ hosts without Pinocchio: its
    parameters and limits are the URDF's as Pinocchio reads them, and its
    joint table gives Pinocchio's joint torques (rnea) to round-off."""
    arm = example("panda")
    table = _core.panda_table()
    np.testing.assert_array_equal(table["parameters"], arm.parameters())
    np.testing.assert_array_equal(table["torque_limit"], arm.torque_limit)
    np.testing.assert_array_equal(table["lower_limit"], arm.model.lowerPositionLimit)
    np.testing.assert_array_equal(table["upper_limit"], arm.model.upperPositionLimit)
    data, rng = arm.model.createData(), np.random.default_rng(3)
    for _ in range(20):
        q, v, a = arm.random_q(rng), rng.normal(0, 1.5, arm.dof), rng.normal(0, 3.0, arm.dof)
        theirs = pin.rnea(arm.model, data, q, v, a)
        mine = table["arm"].rigid_torque(table["parameters"], q, v, a)
        np.testing.assert_allclose(mine, theirs, rtol=0, atol=1e-12 * max(1.0, np.abs(theirs).max()))


@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_the_cores_dynamics_are_mujocos(name):
    """The same URDF in MuJoCo, another physics engine (meshes dropped, its
    inertias as written): M(q) and the bias forces C(q, v) v + g(q)."""
    mujoco = pytest.importorskip("mujoco")
    arm = example(name)
    text = re.sub(r"<visual>.*?</visual>|<collision>.*?</collision>", "", robot.example_urdf(name).read_text(), flags=re.S)
    text = re.sub(r"(<robot[^>]*>)", r'\1<mujoco><compiler fusestatic="false" balanceinertia="false"/></mujoco>',
                  text, count=1)
    model = mujoco.MjModel.from_xml_string(text)
    data, core, n = mujoco.MjData(model), arm.serial_arm(), arm.dof
    pi, rng = arm.parameters(), np.random.default_rng(6)
    for _ in range(10):
        q, v = arm.random_q(rng), rng.normal(0, 1.5, n)
        data.qpos[:], data.qvel[:] = 0.0, 0.0  # the Panda's fingers (locked in the arm) at zero
        data.qpos[:n], data.qvel[:n] = q, v
        mujoco.mj_forward(model, data)
        mass = np.zeros((model.nv, model.nv))
        mujoco.mj_fullM(model, data, mass)
        np.testing.assert_allclose(core.mass_matrix(pi, q), mass[:n, :n], rtol=0, atol=1e-12)
        np.testing.assert_allclose(core.rigid_torque(pi, q, v, np.zeros(n)), data.qfrc_bias[:n], rtol=0, atol=1e-11)


def test_the_panda_plant_follows_scipy_integrated_pinocchio_dynamics():
    """SerialPlant (the core's dynamics, RK4) against DOP853 on Pinocchio's
    aba with viscous friction and rotor inertias: held torques over 0.3 s."""
    arm = example("panda")
    n, dt = arm.dof, 1e-3
    pi = arm.parameters()
    pi[10 * n::3] = 0.05  # viscous friction
    pi[10 * n + 2::3] = 0.02  # rotor inertia
    model = arm.model.copy()
    model.armature = pi[10 * n + 2::3].copy()
    data = model.createData()
    plant = _core.SerialPlant(arm.serial_arm(), pi, dt)
    x = np.concatenate([arm.random_q(np.random.default_rng(4)), np.zeros(n)])
    plant.reset(x[:n], x[n:])

    def rhs(_, y, tau):
        return np.concatenate([y[n:], pin.aba(model, data, y[:n], y[n:], tau - 0.05 * y[n:])])

    for k in range(300):
        tau = 2.0 * np.sin(np.arange(1, n + 1) * 3.0 * k * dt)
        plant.step(tau)
        x = solve_ivp(rhs, (0.0, dt), x, args=(tau,), method="DOP853", rtol=1e-12, atol=1e-12).y[:, -1]
    np.testing.assert_allclose(plant.position, x[:n], rtol=0, atol=1e-9)
    np.testing.assert_allclose(plant.velocity, x[n:], rtol=0, atol=1e-8)


def test_unaligned_and_sliding_joints_reach_the_core():
    """A Pinocchio model built in code: a revolute joint about a tilted axis,
    then a prismatic one along another, with rotated placements."""
    model = pin.Model()
    first = model.addJoint(0, pin.JointModelRevoluteUnaligned(np.array([0.0, 0.6, 0.8])),
                           pin.SE3(pin.utils.rotate("x", 0.3), np.array([0.1, 0.0, 0.2])), "turn")
    model.appendBodyToJoint(first, pin.Inertia.Random(), pin.SE3.Identity())
    second = model.addJoint(first, pin.JointModelPrismaticUnaligned(np.array([0.8, 0.0, 0.6])),
                            pin.SE3(pin.utils.rotate("z", -0.7), np.array([0.0, 0.4, 0.0])), "slide")
    model.appendBodyToJoint(second, pin.Inertia.Random(), pin.SE3.Identity())
    arm = robot.Robot(model, "tilted")
    core, rng = arm.serial_arm(), np.random.default_rng(2)
    for _ in range(10):
        q, v, a = rng.normal(size=2), rng.normal(size=2), rng.normal(size=2)
        np.testing.assert_allclose(core.torque_regressor(q, v, a, 0.05), arm.torque_regressor(q, v, a, 0.05),
                                   rtol=0, atol=1e-12)


def test_a_tree_is_not_a_serial_arm():
    model = pin.Model()
    for name in ("left", "right"):  # both on the base
        joint = model.addJoint(0, pin.JointModelRZ(), pin.SE3.Identity(), name)
        model.appendBodyToJoint(joint, pin.Inertia.Random(), pin.SE3.Identity())
    with pytest.raises(ValueError, match="model: joint 'right' is not on a serial chain"):
        robot.Robot(model, "tree").serial_arm()


def test_the_integrated_momentum_row_holds_on_scipy_integrated_dynamics():
    """p(b) - p(a) - int (dT/dq - g(q) - f(v)) dt = int tau dt on a motion of
    the closed-form dynamics (not Pinocchio's), in a vertical plane."""
    arm, params = vertical(robot.Robot.paper_arm()), table_ii()

    def torque(t):
        return np.array([1.5 * np.sin(3 * t) + 2.0, 0.6 * np.cos(5 * t) + 0.4])

    def rhs(t, x):
        q, v = x[:2], x[2:]
        force = torque(t) - _core.inverse_dynamics(params, q[1], v, np.zeros(2)) - gravity_torque(q)
        return np.concatenate([v, np.linalg.solve(_core.mass_matrix(params, q[1]), force)])

    motion = solve_ivp(rhs, (0.0, 2.0), [0.3, -0.5, 0.0, 0.0], method="DOP853", rtol=1e-12, atol=1e-12,
                       dense_output=True)
    assert motion.success and np.ptp(motion.y[1]) > 0.5  # the elbow moves
    a, b = 0.5, 1.7

    def integrand(t):
        x = motion.sol(t)
        joint = arm.torque_regressor(x[:2], x[2:], np.zeros(2)) - arm.torque_regressor(x[:2], np.zeros(2), np.zeros(2))
        joint[:, :20] = 0.0  # the friction columns alone: f(v)
        return arm.kinetic_gradient_regressor(x[:2], x[2:]) - arm.gravity_regressor(x[:2]) - joint

    rows = (arm.momentum_regressor(motion.sol(b)[:2], motion.sol(b)[2:])
            - arm.momentum_regressor(motion.sol(a)[:2], motion.sol(a)[2:]) - quad_vec(integrand, a, b, epsabs=1e-13)[0])
    target = quad_vec(torque, a, b, epsabs=1e-13)[0]
    assert np.abs(target).max() > 1.0
    np.testing.assert_allclose(rows @ arm.parameters(), target, rtol=0, atol=1e-8)
    # A row that drops the friction is off by its integral: the check could fail.
    assert np.abs((rows[:, :20] @ arm.parameters()[:20]) - target).max() > 1e-3


def test_the_base_parameters_are_the_planar_arms():
    """A planar arm of two revolute joints has four identifiable inertial
    combinations (link 1's inertia with link 2's mass at l1, link 2's inertia,
    and its two first moments), each joint's viscous and Coulomb friction,
    and joint 2's rotor inertia (joint 1's adds to link 1's inertia)."""
    arm = robot.Robot.paper_arm()
    base = arm.base_parameters()
    assert sorted(base.names) == sorted(["joint1.Izz", "joint2.Izz", "joint2.mcx", "joint2.mcy", "joint1.fv",
                                         "joint2.fv", "joint1.fc", "joint2.fc", "joint2.armature"])
    params, values = table_ii(), dict(zip(base.names, base.values(arm.parameters())))
    # In the paper's lumped terms: c2 = link 2's inertia about joint 2,
    # c3 = l1 m2 lc2, c1 - c2 = link 1's about joint 1 with m2 at l1.
    np.testing.assert_allclose([values["joint2.Izz"], TABLE_II["l1"] * values["joint2.mcx"], values["joint2.mcy"]],
                               [params.c2, params.c3, 0.0], rtol=1e-12, atol=1e-15)
    # The base regressor reproduces the full one's torques at new states.
    for q, v, a in states(10, seed=2):
        full = arm.torque_regressor(q, v, a)
        np.testing.assert_allclose(base.regressor(full) @ base.values(arm.parameters()), full @ arm.parameters(),
                                   rtol=0, atol=1e-12)


def test_the_physical_check():
    arm = robot.Robot.paper_arm()
    good = arm.parameters()
    assert arm.is_physical(good)
    names = arm.parameter_names
    for name, value in (("joint2.m", -0.1), ("joint1.Izz", 0.03), ("joint2.fv", -0.01), ("joint1.mcx", 1.0)):
        bad = good.copy()
        bad[names.index(name)] = value  # a negative mass or friction, an inertia or centre outside the link's
        assert not arm.is_physical(bad), name
    assert not arm.is_physical(good[:-1])


def test_bad_input_names_the_field(tmp_path):
    arm = robot.Robot.paper_arm()
    with pytest.raises(ValueError, match="^q: needs 2 finite numbers"):
        arm.torque_regressor([0.0, np.nan], [0, 0], [0, 0])
    with pytest.raises(ValueError, match="^path: no URDF file"):
        robot.Robot.from_urdf(tmp_path / "missing.urdf")
    with pytest.raises(ValueError, match="^locked_joints:"):
        robot.Robot.from_urdf(robot.pathlib.Path(robot.__file__).parent / "data" / "paper_arm.urdf",
                              locked_joints=["elbow"])
    with pytest.raises(ValueError, match="^name: must be one of"):
        robot.Robot.from_example("puma")


def test_without_pinocchio_the_extra_is_named(monkeypatch):
    real = robot.require

    def missing(module, extra, purpose):
        return real("anmpc_no_such_module", extra, purpose)

    monkeypatch.setattr(robot, "require", missing)
    with pytest.raises(MissingExtra, match=r"pip install 'anmpc\[nlink\]'"):
        robot.Robot.paper_arm()


def test_a_locked_joint_leaves_the_rest(tmp_path):
    """A URDF's joint locked at zero: the arm that remains is one link with
    both links' inertia about joint 1 (the paper's c1 at q2 = 0)."""
    arm = robot.Robot.from_urdf(robot.pathlib.Path(robot.__file__).parent / "data" / "paper_arm.urdf",
                                locked_joints=["joint2"])
    assert arm.dof == 1 and arm.joint_names == ("joint1",)
    params = table_ii()
    torque = arm.torque_regressor([0.4], [0.0], [1.0]) @ arm.parameters()
    np.testing.assert_allclose(torque, [params.c1 + 2 * params.c3], rtol=1e-12)
    assert dataclasses.is_dataclass(arm.base_parameters())
