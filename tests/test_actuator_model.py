"""The actuator in the controller's model (ArmModel.actuator_lag and
torque_delay, docs/design.md §12, "The actuator in the model"): validated
naming the field, carried by scenario files and by scenarios.random's
known_actuator. Its torque model is checked in C++ against the physical
plant's actuator and the lag's closed form (cpp/tests/test_delivered_torque.cpp)."""

import math

import pytest

import anmpc


@pytest.mark.parametrize("field, value, message", [
    ("actuator_lag", -1e-3, "must be finite and >= 0"),
    ("actuator_lag", math.nan, "must be finite and >= 0"),
    ("actuator_lag", math.inf, "must be finite and >= 0"),
    ("actuator_lag", "2 ms", "needs a number"),
    ("torque_delay", -1, r"must be in \[0, 4\] periods"),
    ("torque_delay", anmpc._core.CoreArmModel.max_torque_delay + 1, r"must be in \[0, 4\] periods"),
    ("torque_delay", 1.5, "needs a whole number"),
    ("torque_delay", True, "needs a whole number"),
    ("torque_delay", 10**30, "beyond a C int"),
])
def test_a_bad_actuator_is_refused_naming_the_field(field, value, message):
    with pytest.raises(ValueError, match=f"^{field}: .*{message}"):
        anmpc.ArmModel(**{field: value})


def test_the_actuator_round_trips_through_a_scenario_file(tmp_path):
    model = anmpc.ArmModel(actuator_lag=0.002, torque_delay=1)
    anmpc.Scenario(duration=1.0, model=model).to_toml(tmp_path / "s.toml")
    assert anmpc.Scenario.from_toml(tmp_path / "s.toml").model == model


def test_random_scenarios_give_the_model_the_plants_actuator_when_known():
    drawn = anmpc.scenarios.random(7, effects="realistic")
    assert drawn.model is None and drawn.meta["model_actuator_lag"] == 0.0
    lag, delay = drawn.effects.actuator_lag, drawn.effects.torque_delay
    for factor in (1.0, 2.0, 0.5):
        known = anmpc.scenarios.random(7, effects="realistic", known_actuator=factor)
        assert known.model == anmpc.ArmModel(actuator_lag=factor * lag, torque_delay=delay)
        assert known.meta["model_actuator_lag"] == factor * lag
        assert known.meta["model_torque_delay"] == delay
        assert known.events == drawn.events and known.effects == drawn.effects  # the same run otherwise
    with pytest.raises(ValueError, match="^known_actuator: "):
        anmpc.scenarios.random(7, known_actuator=-1.0)
