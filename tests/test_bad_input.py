"""docs/design.md §10 from Python: bad input in the step -> SAFE_STOP, reason, torque 0."""

import math

import numpy as np
import pytest

import anmpc

OK = [0.1, 0.2]


@pytest.mark.parametrize("t, theta, des, reason", [
    (0.001, [math.nan, 0.0], OK, "non_finite_measurement"),
    (0.001, [0.0, math.inf], OK, "non_finite_measurement"),
    (0.001, [-math.inf, 0.0], OK, "non_finite_measurement"),
    (0.001, [1001.0, 0.0], OK, "angle_out_of_range"),
    (0.001, OK, [math.nan, 0.0], "non_finite_desired"),
    (0.0, OK, OK, "time_not_advancing"),
    (-0.5, OK, OK, "time_not_advancing"),
    (math.nan, OK, OK, "time_not_advancing"),
])
def test_bad_step_input_stops_safely(t, theta, des, reason):
    ctrl = anmpc.Controller()
    ctrl.step(0.0, OK, OK, OK)
    tau = ctrl.step(t, theta, des, des)
    assert np.all(tau == 0.0)
    assert ctrl.mode == anmpc.Mode.SAFE_STOP
    assert ctrl.reason == anmpc.StopReason[reason] and ctrl.info.reason == ctrl.reason
    assert np.all(ctrl.step(10.0, OK, [1.0, 1.0], [1.0, 1.0]) == 0.0)  # latched
    ctrl.reset()
    assert ctrl.mode == anmpc.Mode.ANMPC and ctrl.reason == anmpc.StopReason.none
    assert np.any(ctrl.step(0.0, OK, [0.3, 0.3], [0.3, 0.3]) != 0.0)


def test_wrong_step_method_for_mode():
    with pytest.raises(ValueError, match="^differentiation: "):
        anmpc.Controller(anmpc.ControllerConfig(differentiation="exact")).step(0.0, OK, OK, OK)
    with pytest.raises(ValueError, match="^differentiation: "):
        anmpc.Controller().step_exact(0.0, [0, 0, 0, 0], OK, OK, OK)
