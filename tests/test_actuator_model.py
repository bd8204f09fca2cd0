"""The actuator in the controller's model (ArmModel.actuator_lag and
torque_delay, docs/design.md §12, "The actuator in the model"): validated
naming the field, carried by scenario files and by scenarios.random's
known_actuator. Its torque model is checked in C++ against the physical
plant's actuator and the lag's closed form (cpp/tests/test_delivered_torque.cpp)."""

import dataclasses
import math

import numpy as np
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


def _residual_rms(effects=None, model=None):
    # A 20 ms horizon: with the preset's 10 ms the law chatters under this lag,
    # and the chatter, not the actuator, then sets the residual (docs/design.md
    # §12, "The actuator in the model").
    scenario = anmpc.scenarios.paper(controller=anmpc.ControllerConfig.momentum_chain(horizon=20),
                                     fault_time=None, payload_interval=None, duration=4.0)
    r = anmpc.simulate(dataclasses.replace(scenario, effects=effects, model=model))
    return np.sqrt(np.mean(r.residual[r.t > 1.0] ** 2, axis=0))


def test_a_known_actuator_leaves_the_residual_as_clean_as_on_the_ideal_arm():
    """A 3 ms lag and a period of delay: with the model holding them the
    healthy residual is within 1.5x the ideal arm's (measured 1.1x); without
    them, or with the lag misjudged 2x, it is over 10x (measured 18-47x)."""
    lagged = anmpc.PlantEffects(actuator_lag=0.003, torque_delay=1)
    ideal = _residual_rms()
    assert np.all(_residual_rms(lagged, anmpc.ArmModel(actuator_lag=0.003, torque_delay=1)) < 1.5 * ideal)
    assert np.all(_residual_rms(lagged) > 10 * ideal)
    assert np.all(_residual_rms(lagged, anmpc.ArmModel(actuator_lag=0.006, torque_delay=1)) > 10 * ideal)


def _tracking(law_actuator, effects=None, model=None):
    """Torque RMS [N m] and tracking RMS [rad] after 1 s of the healthy paper
    path with the preset's 10 ms horizon."""
    config = anmpc.ControllerConfig.momentum_chain(law_actuator=law_actuator)
    scenario = anmpc.scenarios.paper(controller=config, fault_time=None, payload_interval=None, duration=4.0)
    r = anmpc.simulate(dataclasses.replace(scenario, effects=effects, model=model))
    after = r.t > 1.0
    return (float(np.sqrt(np.mean(r.tau[after] ** 2))),
            float(np.sqrt(np.mean((r.theta - r.theta_des)[after] ** 2))), r)


def test_the_law_through_the_actuator_does_not_chatter_where_the_plain_law_does():
    """A 3 ms lag and a period of delay, known to the model: the plain law
    chatters (torque RMS 29x the ideal arm's, measured), the predicting law's
    torque is the ideal arm's within 5 % and it tracks within 3 mrad (1.7
    measured, against 13 for the plain law)."""
    lagged, model = anmpc.PlantEffects(actuator_lag=0.003, torque_delay=1), anmpc.ArmModel(actuator_lag=0.003,
                                                                                           torque_delay=1)
    ideal_torque, _, _ = _tracking("ignore")
    plain_torque, plain_error, _ = _tracking("ignore", lagged, model)
    torque, error, _ = _tracking("predict", lagged, model)
    assert plain_torque > 5 * ideal_torque and plain_error > 5e-3
    assert abs(torque / ideal_torque - 1.0) < 0.05 and error < 3e-3


def test_the_law_through_an_ideal_actuator_is_the_plain_law_bit_for_bit():
    _, _, plain = _tracking("ignore")
    _, _, predicting = _tracking("predict")
    np.testing.assert_array_equal(plain.tau, predicting.tau)


def test_the_law_predicts_through_a_bounded_number_of_periods():
    """The prediction's cost per step is bounded: a lag that is valid for the
    model, but would make the predicting law integrate ~1e12 periods a step
    (the 2026-12-18 fuzzing hang), is refused with predict and accepted
    without it; configure() refuses it too, keeping the old config, and a
    scenario before any run, naming model.actuator_lag."""
    bound = anmpc._core.CoreArmModel.max_predicted_periods
    config = anmpc.ControllerConfig.momentum_chain()
    predicting = dataclasses.replace(config, law_actuator="predict")
    slow = anmpc.ArmModel(actuator_lag=(bound - 1.5) * config.dt, torque_delay=2)
    fine = anmpc.ArmModel(actuator_lag=(bound - 2.5) * config.dt, torque_delay=2)
    anmpc.Controller(config, model=slow)
    anmpc.Controller(predicting, model=fine)
    with pytest.raises(ValueError, match=rf"^actuator_lag: with law_actuator = predict, .* <= {bound} periods"):
        anmpc.Controller(predicting, model=slow)
    controller = anmpc.Controller(config, model=slow)
    with pytest.raises(ValueError, match="^actuator_lag: with law_actuator = predict"):
        controller.configure(predicting)
    assert controller.config.law_actuator == "ignore"
    with pytest.raises(ValueError, match="^model.actuator_lag: with law_actuator = predict"):
        dataclasses.replace(anmpc.scenarios.paper(controller=predicting, duration=1.0), model=slow)
