"""The arm's model (ArmModel: link 1's length) reaches the chains, and
matters: on an arm whose link 1 is not Table II's, the momentum chain follows
a gripped point mass only with the arm's own length. The reference is the
closed form of a point mass m at s on link 2 (docs/design.md §1):
c1 += m (l1^2 + s^2), c2 += m s^2, c3 += m l1 s."""

import dataclasses
import math

import numpy as np
import pytest

import anmpc

SHORT_LINK = 0.1  # m: link 1 of the arm under test (Table II's is 0.243)
MASS, POSITION = 1.0, 0.25  # kg, m from joint 2


def gripping_scenario(model):
    physical = dict(anmpc.plant.TABLE_II, l1=SHORT_LINK)
    arm = anmpc.ArmParams.from_physical(**physical)
    gripped = anmpc.ArmParams(arm.c1 + MASS * (SHORT_LINK**2 + POSITION**2), arm.c2 + MASS * POSITION**2,
                              arm.c3 + MASS * SHORT_LINK * POSITION, arm.mu1, arm.mu2)
    scenario = anmpc.Scenario(duration=6.0, plant_params=arm, initial_estimate=arm, model=model,
                              controller=anmpc.ControllerConfig.momentum_chain(),
                              events=(anmpc.ParamChange(2.0, gripped),))
    return scenario, gripped


def test_the_chain_follows_a_grip_with_the_arms_own_link_length():
    scenario, gripped = gripping_scenario(anmpc.ArmModel(link1_length=SHORT_LINK))
    r = anmpc.simulate(scenario)
    after = r.t >= 3.0
    np.testing.assert_allclose(r.estimate[after, 0], gripped.c1, rtol=0.02)
    np.testing.assert_allclose(r.estimate[after, 1], gripped.c2, rtol=0.02)
    assert not r.fault.any()


def test_with_table_ii_link_length_the_same_grip_is_not_followed():
    """The point mass then seems to sit 0.61 m out, off link 2: the change is
    not taken for a payload, the law keeps the old model and joint 1 is
    flagged (measured at about 4 s)."""
    scenario, gripped = gripping_scenario(None)
    r = anmpc.simulate(scenario)
    assert abs(r.estimate[int(3.0 / r.dt), 0] / gripped.c1 - 1.0) > 0.5
    assert r.fault[:, 0].any()


def test_the_default_model_is_table_ii_bit_for_bit():
    scenario = anmpc.scenarios.paper(controller=anmpc.ControllerConfig.momentum_chain(), duration=12.0)
    default = anmpc.simulate(scenario)
    explicit = anmpc.simulate(dataclasses.replace(scenario, model=anmpc.ArmModel(link1_length=0.243)))
    np.testing.assert_array_equal(default.tau, explicit.tau)
    assert anmpc.ArmModel().link1_length == anmpc.plant.TABLE_II["l1"]


@pytest.mark.parametrize("value", [0.0, -0.2, math.nan, math.inf, "0.3", True])
def test_a_bad_link_length_is_refused_naming_the_field(value):
    with pytest.raises(ValueError, match="^link1_length: "):
        anmpc.ArmModel(link1_length=value)


def test_the_model_is_checked_by_type_and_round_trips_through_a_scenario_file(tmp_path):
    with pytest.raises(ValueError, match="^model: needs an anmpc.ArmModel"):
        anmpc.Scenario(duration=1.0, model=0.3)
    with pytest.raises(ValueError, match="^model: needs an anmpc.ArmModel"):
        anmpc.Controller(model=0.3)
    scenario = anmpc.Scenario(duration=1.0, model=anmpc.ArmModel(link1_length=0.3))
    scenario.to_toml(tmp_path / "s.toml")
    assert anmpc.Scenario.from_toml(tmp_path / "s.toml").model == anmpc.ArmModel(link1_length=0.3)
    assert anmpc.Controller(model=anmpc.ArmModel(link1_length=0.3)).model.link1_length == 0.3
