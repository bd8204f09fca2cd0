"""docs/design.md §1 against a second library: the same arm built in MuJoCo."""

import numpy as np
import pytest

import anmpc
from conftest import TABLE_II

pytestmark = pytest.mark.long
mujoco = pytest.importorskip("mujoco")


def mjcf(t):
    return f"""
<mujoco>
  <option gravity="0 0 0" integrator="RK4"/>
  <worldbody>
    <body name="link1">
      <joint name="j1" type="hinge" axis="0 0 1" damping="{t['mu1']}"/>
      <inertial pos="{t['lc1']} 0 0" mass="{t['m1']}" diaginertia="{t['I1']/2} {t['I1']/2} {t['I1']}"/>
      <body name="link2" pos="{t['l1']} 0 0">
        <joint name="j2" type="hinge" axis="0 0 1" damping="{t['mu2']}"/>
        <inertial pos="{t['lc2']} 0 0" mass="{t['m2']}" diaginertia="{t['I2']/2} {t['I2']/2} {t['I2']}"/>
      </body>
    </body>
  </worldbody>
</mujoco>"""


def test_mass_matrix_and_bias_forces_match_mujoco(rng):
    model = mujoco.MjModel.from_xml_string(mjcf(TABLE_II))
    data = mujoco.MjData(model)
    params = anmpc.ArmParams.from_physical(**TABLE_II)
    for _ in range(100):
        data.qpos[:] = rng.uniform(-np.pi, np.pi, 2)
        data.qvel[:] = rng.normal(size=2) * 3
        mujoco.mj_forward(model, data)
        full = np.zeros((2, 2))
        mujoco.mj_fullM(model, data, full)
        np.testing.assert_allclose(anmpc.mass_matrix(params, data.qpos[1]), full, atol=1e-9)
        # qfrc_passive holds -damping * qvel; psi is +mu * qvel.
        bias = data.qfrc_bias - data.qfrc_passive
        ours = anmpc.inverse_dynamics(params, data.qpos[1], data.qvel.copy(), np.zeros(2))
        np.testing.assert_allclose(ours, bias, atol=1e-9)
