"""Scenario files: dict and TOML round trips (the rerun is bit-identical),
user-written partial files, and errors that name the key."""

import json
import sys

import numpy as np
import pytest

import anmpc
from anmpc import scenario_file

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib


@pytest.mark.parametrize("make", [
    lambda: anmpc.scenarios.paper(),
    lambda: anmpc.scenarios.random(3, family="point_to_point", sensor=anmpc.Encoder(counts_per_rev=2**16, seed=3)),
    lambda: anmpc.scenarios.random(4, family="sines", duration=10.0,
                                   controller=anmpc.ControllerConfig.momentum_chain()),
    lambda: anmpc.Scenario(duration=2.0, desired=anmpc.SampledTrajectory(np.array([0.0, 1.0, 2.0]),
                                                                         np.array([[0, 0], [0.3, -0.2], [0, 0.1]])),
                           events=(anmpc.SensorFault(0.5, 0.01, 2, "stuck"), anmpc.ActuatorFault(1.5, 1, 0.5)),
                           controller=anmpc.ControllerConfig(tau_max=(3.0, 2.0), trip_velocity=50.0)),
], ids=["paper", "point_to_point_encoder", "sines_momentum", "sampled_events"])
def test_toml_round_trip_reruns_bit_identically(make, tmp_path):
    scenario = make()
    scenario.to_toml(tmp_path / "s.toml")
    back = anmpc.Scenario.from_toml(tmp_path / "s.toml")
    assert back.to_dict() == scenario.to_dict()
    assert json.loads(json.dumps(scenario.to_dict())) == scenario.to_dict()  # plain data: JSON too
    a, b = anmpc.simulate(scenario), anmpc.simulate(back)
    np.testing.assert_array_equal(a.tau, b.tau)
    np.testing.assert_array_equal(a.theta, b.theta)


def test_a_user_written_file_takes_the_defaults(tmp_path):
    (tmp_path / "s.toml").write_text('''
duration = 3.0

[desired]
type = "waypoint"
t = [0.0, 1.0, 2.5]
theta = [[0.0, 0.0], [0.5, -0.3], [0.5, -0.3]]

[controller]
horizon = 20

[[events]]
type = "param_change"
t = 1.0
params = "payload"

[[events]]
type = "actuator_fault"
t = 2.0
joint = 2
gain = 0.5
''')
    s = anmpc.Scenario.from_toml(tmp_path / "s.toml")
    assert s.controller == anmpc.ControllerConfig(horizon=20)
    assert s.events[0].params.to_array().tolist() == anmpc.ArmParams.payload().to_array().tolist()
    assert s.events[1] == anmpc.ActuatorFault(2.0, 2, 0.5)
    assert s.sensor is None and s.plant_params.to_array().tolist() == anmpc.ArmParams.nominal().to_array().tolist()


@pytest.mark.parametrize("text, match", [
    ("duration = 1.0\nhorizon = 3\n", r"^horizon: unknown key"),
    ("duration = 1.0\n[controller]\nhorizn = 3\n", r"^controller\.horizn: unknown key \(did you mean horizon\?\)"),
    ("duration = 1.0\n[controller]\nhorizon = 0\n", r"^controller: horizon"),
    ("duration = 1.0\n[controller]\nbeta = \"12\"\n", r"^controller: beta"),
    ("duration = 1.0\n[desired]\ntype = \"spline\"\n", r"^desired\.type: must be one of"),
    ("duration = 1.0\n[sensor]\ncounts_per_rev = -4\n", r"^sensor: counts_per_rev"),
    ("duration = 1.0\n[[events]]\ntype = \"actuator_fault\"\nt = 0.5\njoint = 3\n", r"joint must be 1 or 2"),
    ("duration = 1.0\n[[events]]\ntype = \"quake\"\nt = 0.5\n", r"^events\[0\]\.type: must be one of"),
    ("duration = 1.0\n[[events]]\ntype = \"param_change\"\nt = 0.5\nparams = { c1 = 1.0 }\n",
     r"^events\[0\]\.params: missing c2"),
    ("dt = 0.001\n", r"^duration: missing"),
    ("duration = [1.0\n", r"not valid TOML"),
])
def test_bad_files_name_the_key(text, match, tmp_path):
    (tmp_path / "s.toml").write_text(text)
    with pytest.raises(ValueError, match=match):
        anmpc.Scenario.from_toml(tmp_path / "s.toml")


def test_toml_writer_matches_tomllib_on_awkward_values():
    data = {"a": 1.0e-300, "b": float("inf"), "c": -0.0, "d": 'quote " and \\ backslash', "e": [[1, 2], [3.5]],
            "f key": True, "t": {"x": [1.0, 2.0], "nested": {"y": "z"}}, "arr": [{"k": 1}, {"k": 2}]}
    back = tomllib.loads(scenario_file.dumps(data))
    assert back == data and str(back["c"]) == "-0.0"
