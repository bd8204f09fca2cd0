"""How many base parameters an arm from its URDF has (docs/nlink.md), and
how close the kinetic-energy gradient's central differences come to Pinocchio's
C(q, v)^T v, on the paper's arm, the UR5 and the Panda:

    python bench/nlink_base_parameters.py

Needs the nlink extra, and example-robot-data for the UR5 and the Panda."""

import numpy as np
import scipy.linalg

import anmpc


def rank(stacked: np.ndarray) -> int:
    r = scipy.linalg.qr(stacked, mode="r", pivoting=True)[0]
    diagonal = np.abs(np.diag(r))
    return int(np.sum(diagonal > 1e-8 * diagonal[0]))


def row(name: str, arm: anmpc.Robot, seed: int = 0) -> str:
    pin = anmpc.extras.require("pinocchio", "nlink", "arms from a URDF")
    n, rng = arm.dof, np.random.default_rng(seed)
    stacked = np.vstack([arm.torque_regressor(arm.random_q(rng), rng.normal(0, 1.5, n), rng.normal(0, 3.0, n))
                         for _ in range(200)])
    inertial = list(range(10 * n))
    joint = lambda kinds: [10 * n + 3 * j + k for j in range(n) for k in kinds]  # noqa: E731
    ranks = [rank(stacked[:, inertial + joint(kinds)]) for kinds in ((), (0,), (0, 1))] + [rank(stacked)]
    data, error = arm.model.createData(), 0.0
    for _ in range(20):
        q, v = arm.random_q(rng), rng.normal(0, 1.5, n)
        coriolis = pin.computeCoriolisMatrix(arm.model, data, q, v)
        error = max(error, np.abs(arm.kinetic_gradient_regressor(q, v) @ arm.parameters() - coriolis.T @ v).max())
    return f"| {name} | {n} | {10 * n} | " + " | ".join(map(str, ranks)) + f" | {error:.1e} |"


def main() -> None:
    print("| arm | joints | inertial parameters | base, inertial | + viscous | + Coulomb | + rotor inertia "
          "| dT/dq by differences against C^T v, max over 20 states [N m] |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    print(row("paper's arm", anmpc.Robot.paper_arm()))
    for name in anmpc.robot.EXAMPLES:
        try:
            print(row(name, anmpc.Robot.from_example(name)))
        except ValueError as error:
            print(f"| {name} | {error} | | | | | | |")


if __name__ == "__main__":
    main()
