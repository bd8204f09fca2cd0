"""Any serial arm from its URDF, through Pinocchio (the `nlink` extra): its
parameters, the torque and momentum regressors, the base (identifiable)
parameter set and the check that a parameter set is a physical arm.

This is the model the n-joint real-sensor chain is to be built on
(docs/nlink.md); the chain itself is not built yet. Parameters are ordered
as Pinocchio orders a link's (`Inertia.toDynamicParameters`: m, m c_x,
m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz about the joint frame's
origin, in that frame), link by link, then per joint its viscous friction,
its Coulomb friction and its rotor inertia (armature)."""

from __future__ import annotations

import dataclasses
import pathlib
import sys
from typing import Sequence, Tuple

import numpy as np

from . import _core
from .extras import require
from .plant import TABLE_II

LINK_PARAMETERS = ("m", "mcx", "mcy", "mcz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz")
JOINT_PARAMETERS = ("fv", "fc", "armature")
# The joint-space finite difference of the kinetic-energy regressor: its
# error falls as step^2 down to 1e-5 and rises with round-off below
# (2e-11 on a two-link arm, 1e-9 on a 7-joint one; docs/nlink.md).
GRADIENT_STEP = 1e-5
# example-robot-data's arms: (its robots/ subfolder's URDF, joints to lock).
EXAMPLES = {
    "ur5": ("ur_description/urdf/ur5_robot.urdf", ()),
    "panda": ("panda_description/urdf/panda.urdf", ("panda_finger_joint1", "panda_finger_joint2")),
}


def example_urdf(name: str) -> pathlib.Path:
    """The URDF file of one of example-robot-data's arms (`EXAMPLES`)."""
    if name not in EXAMPLES:
        raise ValueError(f"name: must be one of {tuple(EXAMPLES)}, got {name!r}")
    relative = EXAMPLES[name][0]
    # The example-robot-data wheel has no Python module: its URDFs are in
    # its cmeel prefix, beside the packages.
    folders = (pathlib.Path(entry) / "cmeel.prefix" / "share" / "example-robot-data" / "robots" for entry in sys.path)
    path = next((folder / relative for folder in folders if (folder / relative).is_file()), None)
    if path is None:
        raise ValueError("name: example arms need example-robot-data: pip install example-robot-data")
    return path


def _pinocchio():
    return require("pinocchio", "nlink", "arms from a URDF")


@dataclasses.dataclass(frozen=True)
class BaseParameters:
    """The identifiable combinations of a robot's parameters: the regressor's
    `independent` columns span it; each of the others is `combination` times
    them, so that Y pi = Y[:, independent] (pi[independent] + combination @
    pi[dependent])."""

    names: Tuple[str, ...]
    independent: np.ndarray
    dependent: np.ndarray
    combination: np.ndarray

    def values(self, parameters: np.ndarray) -> np.ndarray:
        """The base parameters of a full parameter vector."""
        parameters = np.asarray(parameters, dtype=float)
        return parameters[self.independent] + self.combination @ parameters[self.dependent]

    def regressor(self, full: np.ndarray) -> np.ndarray:
        """The base regressor: the independent columns of a full one."""
        return np.asarray(full)[..., self.independent]


class Robot:
    """A serial arm: a Pinocchio model with revolute or prismatic joints
    (one coordinate per joint), its friction and rotor inertia."""

    def __init__(self, model, name: str) -> None:
        pin = _pinocchio()
        if model.nq != model.nv:
            raise ValueError(f"model: needs one coordinate per joint (nq {model.nq} != nv {model.nv}): "
                             "continuous joints are not supported")
        self.model = model
        self.name = name
        self._data = model.createData()
        self._pin = pin

    @classmethod
    def from_urdf(cls, path, *, locked_joints: Sequence[str] = (), name: str | None = None) -> "Robot":
        """The arm of a URDF file, with `locked_joints` (names) fixed at zero."""
        pin = _pinocchio()
        path = pathlib.Path(path)
        if not path.is_file():
            raise ValueError(f"path: no URDF file at {path}")
        model = pin.buildModelFromUrdf(str(path))
        if locked_joints:
            unknown = [j for j in locked_joints if not model.existJointName(j)]
            if unknown:
                raise ValueError(f"locked_joints: {unknown} not in {list(model.names)[1:]}")
            ids = [model.getJointId(j) for j in locked_joints]
            model = pin.buildReducedModel(model, ids, pin.neutral(model))
        return cls(model, name or path.stem)

    @classmethod
    def from_example(cls, name: str) -> "Robot":
        """One of example-robot-data's arms (`EXAMPLES`), its fingers locked."""
        return cls.from_urdf(example_urdf(name), locked_joints=EXAMPLES[name][1], name=name)

    @classmethod
    def paper_arm(cls) -> "Robot":
        """The paper's two-link arm (Table II) in the horizontal plane."""
        path = pathlib.Path(__file__).parent / "data" / "paper_arm.urdf"
        return cls.from_urdf(path, name="paper_arm")

    @property
    def dof(self) -> int:
        return self.model.nv

    @property
    def joint_names(self) -> Tuple[str, ...]:
        return tuple(self.model.names)[1:]

    @property
    def parameter_names(self) -> Tuple[str, ...]:
        links = tuple(f"{joint}.{p}" for joint in self.joint_names for p in LINK_PARAMETERS)
        return links + tuple(f"{joint}.{p}" for joint in self.joint_names for p in JOINT_PARAMETERS)

    @property
    def torque_limit(self) -> np.ndarray:
        """Each joint's actuator limit [N m], the URDF's effort (inf where it gives none)."""
        limit = np.array(self.model.effortLimit, dtype=float)
        return np.where(limit > 0.0, limit, np.inf)

    def parameters(self) -> np.ndarray:
        """The model's parameters: the URDF's inertias, its joints' damping
        (viscous) and friction (Coulomb), and the model's armature."""
        inertial = [self.model.inertias[i].toDynamicParameters() for i in range(1, self.model.njoints)]
        joint = np.column_stack([self.model.damping, self.model.friction, self.model.armature]).ravel()
        return np.concatenate(inertial + [joint])

    def torque_regressor(self, q, v, a, coulomb_width: float = _core.CoreConfig().momentum_coulomb_width) -> np.ndarray:
        """Y with Y @ parameters = the joint torques of motion (q, v, a):
        Coulomb friction as the smooth sign v / sqrt(v^2 + w^2) of the chain."""
        q, v, a = (self._vector(x, n) for x, n in ((q, "q"), (v, "v"), (a, "a")))
        return np.hstack([self._inertial(q, v, a), self._joint_columns(v, v / np.sqrt(v * v + coulomb_width ** 2), a)])

    def momentum_regressor(self, q, v) -> np.ndarray:
        """Y_p with Y_p @ parameters = M(q) v, the rotor inertia's included."""
        q, v = self._vector(q, "q"), self._vector(v, "v")
        zero = np.zeros(self.dof)
        return np.hstack([self._inertial(q, zero, v) - self._inertial(q, zero, zero), self._joint_columns(zero, zero, v)])

    def gravity_regressor(self, q) -> np.ndarray:
        """Y_g with Y_g @ parameters = g(q), the torques that hold the arm still."""
        zero = np.zeros(self.dof)
        return np.hstack([self._inertial(self._vector(q, "q"), zero, zero), np.zeros((self.dof, 3 * self.dof))])

    def kinetic_gradient_regressor(self, q, v) -> np.ndarray:
        """dT/dq as a regressor (row j: the derivative in q_j of the
        kinetic-energy regressor), by central differences of GRADIENT_STEP:
        with dp/dt = tau - f + dT/dq - g(q), the momentum rows' last term."""
        q, v = self._vector(q, "q"), self._vector(v, "v")
        rows = np.empty((self.dof, 10 * self.dof))
        for j in range(self.dof):
            step = np.zeros(self.dof)
            step[j] = GRADIENT_STEP
            ahead = self._pin.computeKineticEnergyRegressor(self.model, self._data, q + step, v)
            behind = self._pin.computeKineticEnergyRegressor(self.model, self._data, q - step, v)
            rows[j] = (np.ravel(ahead) - np.ravel(behind)) / (2 * GRADIENT_STEP)
        return np.hstack([rows, np.zeros((self.dof, 3 * self.dof))])

    def serial_arm(self) -> _core.SerialArm:
        """The C++ core's regressors of this arm (anmpc/serial_arm.hpp): its
        own Newton-Euler recursion on the joint table read from the model,
        exact where kinetic_gradient_regressor differences, and what the
        n-joint chain is to run on."""
        rotations, translations, axes, prismatic = [], [], [], []
        for i in range(1, self.model.njoints):
            if self.model.parents[i] != i - 1:
                raise ValueError(f"model: joint {self.model.names[i]!r} is not on a serial chain")
            placement = self.model.jointPlacements[i]
            rotations.append(placement.rotation)
            translations.append(placement.translation)
            axis, slides = _joint_axis(self.model.joints[i])
            axes.append(axis)
            prismatic.append(slides)
        return _core.SerialArm(rotations, translations, axes, prismatic, self.model.gravity.linear)

    def base_parameters(self, samples: int = 200, seed: int = 0, tolerance: float = 1e-8) -> BaseParameters:
        """The base set, from the torque regressor stacked over `samples`
        random states within the joint limits (QR with column pivoting; a
        column is independent while |R_kk| > tolerance |R_11|)."""
        import scipy.linalg
        rng = np.random.default_rng(seed)
        stacked = np.vstack([self.torque_regressor(self.random_q(rng), rng.normal(0, 1.5, self.dof),
                                                   rng.normal(0, 3.0, self.dof)) for _ in range(samples)])
        _, r, order = scipy.linalg.qr(stacked, mode="economic", pivoting=True)
        diagonal = np.abs(np.diag(r))
        rank = int(np.sum(diagonal > tolerance * diagonal[0]))
        combination = scipy.linalg.solve_triangular(r[:rank, :rank], r[:rank, rank:])
        names = self.parameter_names
        return BaseParameters(tuple(names[k] for k in order[:rank]), order[:rank], order[rank:], combination)

    def is_physical(self, parameters) -> bool:
        """Whether a full parameter vector is an arm: each link's
        pseudo-inertia positive semi-definite (a non-negative mass, its
        centre within it, the inertia's triangle inequalities), frictions and
        rotor inertias non-negative."""
        parameters = np.asarray(parameters, dtype=float)
        if parameters.shape != (13 * self.dof,) or not np.all(np.isfinite(parameters)):
            return False
        links = parameters[:10 * self.dof].reshape(self.dof, 10)
        for m, mcx, mcy, mcz, ixx, ixy, iyy, ixz, iyz, izz in links:
            inertia = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
            moment = np.array([mcx, mcy, mcz])
            pseudo = np.zeros((4, 4))
            pseudo[:3, :3] = 0.5 * np.trace(inertia) * np.eye(3) - inertia
            pseudo[:3, 3] = pseudo[3, :3] = moment
            pseudo[3, 3] = m
            if np.linalg.eigvalsh(pseudo).min() < -1e-12 * max(1.0, np.abs(pseudo).max()):
                return False
        return bool(np.all(parameters[10 * self.dof:] >= 0.0))

    def random_q(self, rng) -> np.ndarray:
        """A configuration uniform within the joint limits (±π where wider or unbounded)."""
        lower, upper = (np.clip(limit, -np.pi, np.pi) for limit in
                        (self.model.lowerPositionLimit, self.model.upperPositionLimit))
        return rng.uniform(lower, upper)

    def _inertial(self, q, v, a) -> np.ndarray:
        """Pinocchio's joint torque regressor (its one row as a row, too)."""
        return np.reshape(self._pin.computeJointTorqueRegressor(self.model, self._data, q, v, a), (self.dof, -1))

    def _joint_columns(self, viscous, coulomb, armature) -> np.ndarray:
        """The joint terms' columns: per joint (fv, fc, armature), diagonal."""
        columns = np.zeros((self.dof, 3 * self.dof))
        for k, values in enumerate((viscous, coulomb, armature)):
            columns[np.arange(self.dof), 3 * np.arange(self.dof) + k] = values
        return columns

    def _vector(self, x, name: str) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        if x.shape != (self.dof,) or not np.all(np.isfinite(x)):
            raise ValueError(f"{name}: needs {self.dof} finite numbers, got {x!r}")
        return x


def _joint_axis(joint) -> Tuple[np.ndarray, bool]:
    """A one-coordinate joint's unit axis in its frame, and whether it slides."""
    kind = joint.shortname()
    aligned = {"JointModelRX": 0, "JointModelRY": 1, "JointModelRZ": 2,
               "JointModelPX": 0, "JointModelPY": 1, "JointModelPZ": 2}
    if kind in aligned:
        return np.eye(3)[aligned[kind]], kind.startswith("JointModelP")
    if kind in ("JointModelRevoluteUnaligned", "JointModelPrismaticUnaligned"):
        return np.asarray(joint.extract().axis, dtype=float), kind.startswith("JointModelPrismatic")
    raise ValueError(f"model: joint type {kind} is not a revolute or prismatic joint")


def paper_arm_urdf() -> str:
    """The paper's arm (Table II) as a URDF, in the horizontal plane (both
    joints about z): each link a rod along x (I_xx = 0, I_yy = I_zz = its
    inertia about its centre), the joints' damping its viscous friction, the
    limits the real-sensor preset's (docs/design.md §7)."""
    from .config import ControllerConfig
    p, preset = TABLE_II, ControllerConfig.momentum_chain()

    def joint(index: int, origin: float) -> str:
        return (f'  <joint name="joint{index}" type="revolute">\n'
                f'    <parent link="{"base" if index == 1 else "link1"}"/>\n    <child link="link{index}"/>\n'
                f'    <origin xyz="{origin!r} 0 0" rpy="0 0 0"/>\n    <axis xyz="0 0 1"/>\n'
                f'    <limit lower="{preset.theta_min[index - 1]!r}" upper="{preset.theta_max[index - 1]!r}" '
                f'effort="{preset.tau_max[index - 1]!r}" velocity="{preset.velocity_max[index - 1]!r}"/>\n'
                f'    <dynamics damping="{p[f"mu{index}"]!r}" friction="0.0"/>\n  </joint>\n')

    def link(index: int) -> str:
        inertia = p[f"I{index}"]
        return (f'  <link name="link{index}">\n    <inertial>\n'
                f'      <origin xyz="{p[f"lc{index}"]!r} 0 0" rpy="0 0 0"/>\n'
                f'      <mass value="{p[f"m{index}"]!r}"/>\n'
                f'      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="{inertia!r}" iyz="0.0" izz="{inertia!r}"/>\n'
                f'    </inertial>\n  </link>\n')

    return ('<?xml version="1.0"?>\n'
            "<!-- The paper's two-link arm (Table II), written by anmpc.robot.paper_arm_urdf(). -->\n"
            '<robot name="paper_arm">\n  <link name="base"/>\n'
            + joint(1, 0.0) + link(1) + joint(2, p["l1"]) + link(2) + "</robot>\n")
