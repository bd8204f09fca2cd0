"""The boundary between Python and the core under hostile use: construction,
pickling, step inputs, snapshots, one source for defaults and names, the
scenario rules, memory, Ctrl-C."""

import dataclasses
import math
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import anmpc
from anmpc import _core

CLASSES = [v for v in vars(_core).values() if isinstance(v, type) and not hasattr(v, "__members__")]
OK = [0.1, 0.2]


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
def test_new_without_init_is_refused(cls):
    with pytest.raises(TypeError, match=r"__new__: build it by calling"):
        cls.__new__(cls)


def test_python_subclass_new_without_init_is_refused():
    with pytest.raises(TypeError, match=r"__new__"):
        anmpc.Controller.__new__(anmpc.Controller)


def test_second_init_is_refused_and_changes_nothing():
    plant = anmpc.Plant(anmpc.ArmParams.nominal(), 0.001)
    with pytest.raises(TypeError, match="already constructed"):
        plant.__init__(anmpc.ArmParams.payload(), 0.002)
    assert plant.dt == 0.001 and plant.params == anmpc.ArmParams.nominal()
    ctrl = anmpc.Controller()
    with pytest.raises(TypeError, match="already constructed"):
        ctrl.__init__(anmpc.ControllerConfig(horizon=20))
    assert ctrl.config.horizon == 10


def test_init_keeps_its_signature_for_help():
    assert anmpc.ArmParams.__init__.__doc__.startswith("__init__(self: anmpc._core.ArmParams, c1:")


# Run in a child: before the fix, protocols 0 and 1 aborted the interpreter.
PICKLE_CHECK = textwrap.dedent("""
    import pickle, anmpc
    from anmpc import _core
    ctrl = anmpc.Controller()
    ctrl.step(0.0, [0.1, 0.2], [0.1, 0.2], [0.1, 0.2])
    values = [anmpc.ArmParams.nominal(), anmpc.Mode.SAFE_STOP, anmpc.StopReason.wrong_step,
              anmpc.EstimateStatus.stopped, anmpc.FaultKind.partial, _core.Sigmoid.logistic,
              anmpc.CosineTrajectory((0.1, 0.2), (0.3, 0.4)), anmpc.ControllerConfig(mode_window=50),
              anmpc.SampledTrajectory([0.0, 1.0], [[0.0, 0.0], [1.0, 2.0]]),
              anmpc.WaypointTrajectory([0.0, 1.0], [[0.0, 0.0], [1.0, 2.0]]),
              anmpc.SineSumTrajectory([0, 0], [[0.1, 0.1]], [[1, 1]], [[0, 0]]),
              anmpc.Scenario(duration=1.0, events=[anmpc.ActuatorFault(0.5, 2)]), anmpc.Encoder(4096)]
    refused = [anmpc.Plant(anmpc.ArmParams.nominal(), 0.001), ctrl, ctrl.info, _core.CoreConfig(),
               _core.CoreEncoderConfig(), _core.ModeFilter(), _core.WindowEstimator4()]
    def same(a, b):
        if isinstance(a, _core.Trajectory):
            return (a.sample([0.0, 0.3, 2.0]) == b.sample([0.0, 0.3, 2.0])).all()
        if isinstance(a, anmpc.Scenario):
            return a.to_dict() == b.to_dict()
        return a == b
    for protocol in range(pickle.HIGHEST_PROTOCOL + 1):
        for v in values:
            back = pickle.loads(pickle.dumps(v, protocol=protocol))
            assert type(back) is type(v) and same(back, v), (protocol, v)
        for v in refused:
            try:
                pickle.dumps(v, protocol=protocol)
            except TypeError as e:
                assert "cannot pickle" in str(e)
            else:
                raise AssertionError(f"{type(v).__name__} pickled under protocol {protocol}")
    print("checked")
""")


def test_every_bound_type_pickles_or_refuses_under_every_protocol():
    run = subprocess.run([sys.executable, "-c", PICKLE_CHECK], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0 and run.stdout.strip() == "checked", run.stderr


@pytest.mark.parametrize("bad", [
    [0.0], [0.0, 0.0, 0.0], np.array([1j, 0.0]), np.array(["a", "b"]), ["1", 2.0], [True, 0.0],
    np.zeros((2, 1)), {0.0, 1.0}, "12", None, [1 + 0j, 0.0], np.array([True, False]), np.zeros(3),
    np.zeros(4)[::2][:1],
])
@pytest.mark.parametrize("field", ["theta", "theta_des", "theta_des_ahead"])
def test_step_refuses_what_is_not_two_real_numbers(field, bad):
    args = {"theta": OK, "theta_des": OK, "theta_des_ahead": OK, field: bad}
    with pytest.raises(ValueError, match=f"^{field}: needs two real numbers"):
        anmpc.Controller().step(0.0, args["theta"], args["theta_des"], args["theta_des_ahead"])


def test_step_takes_any_real_pair_alike():
    # Float64 arrays are read in place: a row, a strided column, an unaligned
    # view, and (through a cast) the other byte order.
    log = np.array([[9.0, 9.0], [0.25, -0.5]])
    unaligned = np.frombuffer(b"\0" + np.array([0.25, -0.5]).tobytes(), dtype=np.float64, offset=1)
    forms = [[0.25, -0.5], (0.25, -0.5), np.array([0.25, -0.5]), np.array([0.25, -0.5], dtype=np.float32),
             [np.float64(0.25), np.float32(-0.5)], log[1], np.array([[0.25, 7.0], [-0.5, 7.0]])[:, 0],
             unaligned, np.array([0.25, -0.5], dtype=">f8")]
    torques = []
    for form in forms:
        ctrl = anmpc.Controller()
        ctrl.step(0.0, [0, 0], [0, 0], [0, 0])
        torques.append(ctrl.step(0.001, form, [0.3, 0.3], [0.31, 0.31]))
    for tau in torques:
        np.testing.assert_array_equal(tau, torques[0])


def test_estimate_and_params_are_values_not_views():
    ctrl = anmpc.Controller()
    saved, saved_hash = ctrl.estimate, hash(ctrl.estimate)
    plant = anmpc.Plant(anmpc.ArmParams.nominal(), 0.001)
    params = plant.params
    plant.set_params(anmpc.ArmParams.payload())
    theta = np.zeros(2)
    for k in range(400):
        t = k * 0.001
        ctrl.step(t, theta, [0.3 * math.sin(t), 0.2], [0.3 * math.sin(t + 0.01), 0.2])
        theta = theta + 0.001
    assert saved == anmpc.ArmParams.nominal() and hash(saved) == saved_hash
    assert params == anmpc.ArmParams.nominal() and plant.params == anmpc.ArmParams.payload()
    info = ctrl.info
    ctrl.step(1.0, theta, [math.nan, 0.0], OK)
    assert info.mode == anmpc.Mode.ANMPC and ctrl.info.mode == anmpc.Mode.SAFE_STOP


def test_step_info_matches_what_simulate_logs():
    """A hand-written loop on Plant and Controller against simulate's log, field by field."""
    scenario = anmpc.scenarios.paper(duration=0.6)
    result = anmpc.simulate(scenario)
    cfg = scenario.controller
    plant = anmpc.Plant(scenario.plant_params, cfg.dt, scenario.substeps)
    desired = scenario.desired
    plant.reset(np.r_[desired(0.0), 0.0, 0.0])
    ctrl = anmpc.Controller(cfg)
    for k in range(scenario.steps):
        t = k * cfg.dt
        tau = ctrl.step(t, plant.state[:2], desired(t), desired(t + cfg.horizon * cfg.dt))
        info = ctrl.info
        assert info.mode == result.mode[k] and info.reason == result.reason[k]
        np.testing.assert_array_equal(info.estimate.to_array(), result.estimate[k])
        np.testing.assert_array_equal(info.statistic, result.statistic[k])
        np.testing.assert_array_equal(info.v, result.v[k])
        raw = info.raw_p1
        assert (raw is None) == np.isnan(result.raw_p1[k]).all()
        if raw is not None:
            np.testing.assert_array_equal(raw, result.raw_p1[k])
        np.testing.assert_array_equal(tau, result.tau[k])
        plant.step(tau)


def test_statuses_are_int_enums_named_in_the_core():
    result = anmpc.simulate(anmpc.Scenario(duration=0.05))
    assert (result.mode == anmpc.Mode.ANMPC).all() and (result.reason == anmpc.StopReason.none).all()
    assert list(anmpc.StopReason.__members__)[-4:] == ["tracking_lost", "desired_beyond_limits", "angle_beyond_limits",
                                                      "excitation_beyond_limits"]
    assert anmpc.result_table.REASON_NAMES == tuple(anmpc.StopReason.__members__)
    assert [int(m) for m in anmpc.EstimateStatus] == list(range(len(anmpc.EstimateStatus)))


def test_every_controller_default_is_the_cores():
    core, default = _core.CoreConfig(), anmpc.ControllerConfig().to_core()
    names = [n for n in dir(core) if not n.startswith("_") and n != "validation_error"]
    assert len(names) == len(dataclasses.fields(anmpc.ControllerConfig))
    for name in names:
        mine, theirs = getattr(default, name), getattr(core, name)
        assert np.array_equal(np.asarray(mine), np.asarray(theirs)) or mine == theirs, name
    for name, choices in anmpc.config.CHOICES.items():
        assert choices == tuple(anmpc.config._CORE_ENUMS[name].__members__)


def test_horizon_is_a_time_unless_given():
    assert anmpc.ControllerConfig().horizon == 10
    assert anmpc.ControllerConfig(dt=1e-4).horizon == 100
    assert anmpc.ControllerConfig(dt=2e-3).horizon == 5
    assert anmpc.ControllerConfig(dt=1e-4, horizon=10).horizon == 10


def test_healthy_arm_at_a_tenth_of_a_millisecond_is_not_flagged():
    result = anmpc.simulate(anmpc.Scenario(duration=2.0, dt=1e-4))
    assert not result.fault.any() and (result.mode == anmpc.Mode.ANMPC).all()


@pytest.mark.parametrize("kwargs, match", [
    (dict(events=[anmpc.SensorFault(0.1, 0.2, 1), anmpc.SensorFault(0.2, 0.2, 1)]), "overlaps"),
    (dict(substeps=2**31), r"^substeps: must be in \[1, 10000\]"),
    (dict(substeps=0), r"^substeps: "),
    (dict(events=[anmpc.ActuatorFault(0.5, 3)]), r"^events: ActuatorFault.joint must be 1 or 2"),
])
def test_scenario_rules_are_the_cores(kwargs, match):
    with pytest.raises(ValueError, match=match):
        anmpc.Scenario(duration=1.0, **kwargs)


def test_core_refuses_what_python_did_not_check():
    """The same rules hold for the core's own entry point, without the dataclasses."""
    ok = anmpc.Scenario(duration=1.0, events=[anmpc.SensorFault(0.1, 0.2, 1)])
    fields = dict(steps=ok.steps, dt=ok.dt, substeps=ok.substeps, plant_params=ok.plant_params,
                  initial_estimate=ok.initial_estimate, model=anmpc.ArmModel().to_core(),
                  controller=ok.controller.to_core(),
                  sensor=anmpc.Encoder().to_core(), effects=anmpc.PlantEffects().to_core(), desired=ok.desired,
                  param_changes=[], faults=[],
                  sensor_faults=[(0.1, 0.2, 1, "stuck")], max_log_bytes=_core.default_max_log_bytes)
    assert _core.SimulationSetup(**fields).validation_error() == ""
    bad = _core.SimulationSetup(**dict(fields, sensor_faults=[(0.1, 0.2, 1, "stuck"), (0.2, 0.2, 1, "dropout")]))
    assert "overlaps" in bad.validation_error()
    with pytest.raises(ValueError, match="overlaps"):
        _core.simulate(bad)
    with pytest.raises(TypeError):  # by name only
        _core.SimulationSetup(*fields.values())


@pytest.mark.parametrize("event, match", [
    (lambda: anmpc.ActuatorFault(t=True, joint=1), r"ActuatorFault.t needs a number"),
    (lambda: anmpc.ActuatorFault(t=0.5, joint=1.5), r"ActuatorFault.joint: needs a whole number"),
    (lambda: anmpc.SensorFault(t="1", duration=0.1, joint=1), r"SensorFault.t needs a number"),
])
def test_event_fields_are_checked(event, match):
    with pytest.raises(ValueError, match=match):
        event()


def test_whole_float_joint_is_that_joint():
    a = anmpc.simulate(anmpc.Scenario(duration=0.3, events=[anmpc.ActuatorFault(0.1, 2.0)]))
    b = anmpc.simulate(anmpc.Scenario(duration=0.3, events=[anmpc.ActuatorFault(0.1, 2)]))
    np.testing.assert_array_equal(a.tau, b.tau)


def test_trajectory_overrides_that_simulate_would_ignore_are_refused():
    class Shifted(anmpc.CosineTrajectory):
        def __call__(self, t):
            return np.array([1.0, 1.0])

    class Plain(anmpc.CosineTrajectory):
        pass

    with pytest.raises(ValueError, match="^desired: Shifted overrides __call__"):
        anmpc.Scenario(duration=0.1, desired=Shifted())
    plain = anmpc.simulate(anmpc.Scenario(duration=0.1, desired=Plain()))
    np.testing.assert_array_equal(plain.tau, anmpc.simulate(anmpc.Scenario(duration=0.1)).tau)


def test_a_log_too_large_is_refused_before_allocating():
    small = anmpc.Scenario(duration=0.01)
    logged = anmpc.simulate(small)
    per_period = sum(getattr(logged, name)[0].nbytes for name in logged._array_fields()  # the log's columns, one row
                     if name not in ("fault_events", "v_threshold") and getattr(logged, name) is not None)
    scenario = anmpc.Scenario(duration=1e6)  # 1e9 periods
    needs = rf"^duration: the log of 1000000000 periods needs {per_period}000000000 bytes"
    with pytest.raises(ValueError, match=needs):
        anmpc.simulate(scenario)
    with pytest.raises(ValueError, match="max_log_bytes=1000"):
        anmpc.simulate(small, max_log_bytes=1000)
    assert anmpc.simulate(small, max_log_bytes=10 * per_period).t.size == 10
    with pytest.raises(ValueError, match="^duration: "):
        anmpc.Scenario(duration=1e300)


INTERRUPTED_RUN = textwrap.dedent("""
    import signal, sys, time, anmpc
    # Python leaves SIGINT ignored when it starts so (a job a non-interactive
    # shell started in the background): the test needs Ctrl-C's handler.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    scenario = anmpc.Scenario(duration=100.0, substeps=10000)  # minutes of work
    print("start", flush=True)
    try:
        anmpc.simulate(scenario)
    except KeyboardInterrupt:
        print("interrupted", time.monotonic(), flush=True)
""")


def test_ctrl_c_stops_simulate():
    child = subprocess.Popen([sys.executable, "-c", INTERRUPTED_RUN], stdout=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "start"
    time.sleep(0.5)
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=30)
    word, when = out.split()
    assert word == "interrupted"
    # The run needs minutes; the latency itself (a few ms) is measured in the README.
    assert float(when) - sent < 5.0


def test_the_log_s_columns_are_declared_once_in_the_core():
    """SimResult's arrays and the tables' series are the core's log columns
    (ANMPC_LOG_COLUMNS), with their widths; a column added there and not here
    fails. A chain's own columns are None in the other chain's runs."""
    columns = {name: (width, whose) for name, width, whose in _core.log_columns}
    assert {whose for _width, whose in columns.values()} == {"every_chain", "paper", "momentum"}
    for chain in ("paper", "momentum"):
        result = anmpc.simulate(anmpc.Scenario(duration=0.01, controller=anmpc.ControllerConfig(chain=chain)))
        logged = [name for name in result._array_fields() if name not in ("fault_events", "v_threshold")]
        assert sorted(logged) == sorted(columns)
        for name, (width, whose) in columns.items():
            if whose in ("every_chain", chain):
                assert getattr(result, name).shape == ((10,) if width == 1 else (10, width)), name
            else:
                assert getattr(result, name) is None, name
        table = result.to_pandas()
        assert ("v_j1" in table) == (chain == "paper") and ("residual_j1" in table) == (chain == "momentum")
    assert {series.field for series in anmpc.result_table.SERIES} | {"t"} == set(columns)
