"""anmpc.simulate: same numbers as a Python loop, repeatable, validated, and its files."""

import dataclasses
import json
import subprocess
import sys

import numpy as np
import pytest

import anmpc
import closed_loop


def test_bit_identical_to_python_loop(paper_result):
    out = closed_loop.run(anmpc.scenarios.paper())
    for name in ("theta", "tau", "estimate", "v", "fault"):
        np.testing.assert_array_equal(getattr(paper_result, name), out[name], err_msg=name)
    np.testing.assert_array_equal(paper_result.mode, out["mode"])


def test_repeat_runs_are_bit_identical(paper_result):
    again = anmpc.simulate(anmpc.scenarios.paper())
    for name in ("theta", "tau", "estimate", "raw_p1", "raw_p2", "v"):
        np.testing.assert_array_equal(getattr(again, name), getattr(paper_result, name))


def test_result_shapes(paper_result):
    r = paper_result
    n = 30000
    assert r.t.shape == (n,) and r.theta.shape == (n, 2) and r.estimate.shape == (n, 5)
    assert r.true_params.shape == (n, 5) and r.fault.shape == (n, 2) and r.fault.dtype == bool
    assert r.mode.shape == (n,)
    np.testing.assert_array_equal(r.true_params[r.t < 10], np.tile(anmpc.ArmParams.nominal().to_array(), ((r.t < 10).sum(), 1)))


def test_npz_round_trip(paper_result, tmp_path):
    paper_result.to_npz(tmp_path / "r.npz")
    back = anmpc.SimResult.from_npz(tmp_path / "r.npz")
    np.testing.assert_array_equal(back.theta, paper_result.theta)
    assert back.metrics() == paper_result.metrics()


def test_sampled_trajectory_matches_cosine():
    cos = anmpc.CosineTrajectory()
    t = np.linspace(0, 3.1, 3101)
    sampled = anmpc.SampledTrajectory(t, cos.sample(t))
    a = anmpc.simulate(anmpc.Scenario(duration=3.0, desired=cos))
    b = anmpc.simulate(anmpc.Scenario(duration=3.0, desired=sampled))
    assert np.abs(a.theta - b.theta).max() < 1e-4  # interpolation error, amplified by the differences


@pytest.mark.parametrize("kwargs, match", [
    (dict(duration=0.0), "^duration: "),
    (dict(duration=1.0005), "^duration: "),
    (dict(duration=1.0, dt=0.0), "^dt: "),
    (dict(duration=1.0, substeps=0), "^substeps: "),
    (dict(duration=1.0, controller=anmpc.ControllerConfig(dt=0.002)), r"^controller\.dt: "),
    (dict(duration=1.0, events=(anmpc.ActuatorFault(2.0, 2),)), r"^events: time"),
    (dict(duration=1.0, events=(anmpc.ActuatorFault(0.5, 3),)), r"^events: .*joint"),
    (dict(duration=1.0, events=(anmpc.ActuatorFault(0.5, 1, 1.5),)), r"^events: .*gain"),
    (dict(duration=1.0, events=(anmpc.ActuatorFault(0.6, 1), anmpc.ActuatorFault(0.5, 2))), "^events: must be sorted"),
    (dict(duration=1.0, events=(anmpc.ActuatorFault(0.5, 1), anmpc.ActuatorFault(0.5, 1))), "^events: must be sorted"),
    (dict(duration=1.0, events=("fault",)), "^events: needs"),
    (dict(duration=1.0, desired=None), "^desired: "),
])
def test_scenario_rejects(kwargs, match):
    with pytest.raises(ValueError, match=match):
        anmpc.Scenario(**kwargs)


@pytest.mark.parametrize("args, match", [
    (dict(t=[0.0], theta=[[0.0, 0.0]]), "^t: "),
    (dict(t=[0.0, 0.0], theta=[[0.0, 0.0], [1.0, 1.0]]), "^t: .*increasing"),
    (dict(t=[0.0, 1.0], theta=[[0.0, np.nan], [1.0, 1.0]]), "^theta: .*finite"),
    (dict(t=[0.0, 1.0], theta=[[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]]), "^theta: needs shape"),
])
def test_sampled_trajectory_rejects(args, match):
    with pytest.raises(ValueError, match=match):
        anmpc.SampledTrajectory(np.array(args["t"]), np.array(args["theta"]))


def test_cli_writes_outputs(tmp_path):
    out = tmp_path / "run"
    done = subprocess.run([sys.executable, "-m", "anmpc", "run", "paper", "--out", str(out),
                           "--duration", "2", "--fault-time", "1.5", "--fault-joint", "1"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "RMS tracking error" in done.stdout
    for name in ("result.npz", "result.csv", "metrics.json", "fig7_tracking.png",
                 "fig8_estimates_joint1.png", "fig9_estimates_joint2.png", "fig10_fault_detection.png"):
        assert (out / name).stat().st_size > 0, name
    metrics = json.loads((out / "metrics.json").read_text())
    assert 0.0 <= metrics["detection_delay_s"]["joint1"] <= 0.25


@pytest.mark.parametrize("args", [["run", "paper", "--out", "x", "--fault-joint", "3"],
                                  ["run", "paper", "--out", "x", "--fault-time", "soon"],
                                  ["run", "paper", "--out", "x", "--duration", "0.0005"],
                                  ["run", "nope", "--out", "x"]])
def test_cli_bad_arguments_exit_2(args, tmp_path):
    done = subprocess.run([sys.executable, "-m", "anmpc", *args], capture_output=True, text=True,
                          cwd=tmp_path)
    assert done.returncode == 2
    assert "error" in done.stderr


@pytest.mark.parametrize("t, duration, samples", [(1.0, 1e-4, [1000]), (1.0001, 0.0018, [1001]),
                                                   (1.0, 0.003, [1000, 1001, 1002])])
def test_sensor_fault_window_is_the_periods_it_covers(t, duration, samples):
    """A sensor fault acts at the periods k with t <= k dt < t + duration."""
    scenario = anmpc.scenarios.paper(duration=1.1, fault_time=None, payload_interval=None)
    r = anmpc.simulate(dataclasses.replace(scenario, events=(anmpc.SensorFault(t, duration, 1, "dropout"),)))
    assert list(np.flatnonzero(np.isnan(r.theta_measured[:, 0]))) == samples


def test_npz_path_is_used_as_given(tmp_path, paper_result):
    target = tmp_path / "x"
    paper_result.to_npz(target)
    assert target.exists() and not (tmp_path / "x.npz").exists()
    np.testing.assert_array_equal(anmpc.SimResult.from_npz(target).theta, paper_result.theta)


def test_cli_metrics_are_strict_json_and_version(tmp_path):
    out = tmp_path / "run"
    done = subprocess.run([sys.executable, "-m", "anmpc", "run", "paper", "--out", str(out), "--duration", "1",
                           "--fault-time", "0", "--no-figures"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    json.loads((out / "metrics.json").read_text(), parse_constant=lambda c: pytest.fail(f"non-strict {c}"))
    version = subprocess.run([sys.executable, "-m", "anmpc", "--version"], capture_output=True, text=True)
    assert version.stdout.strip() == f"anmpc {anmpc.__version__}"


def test_short_paper_run_drops_the_events_past_its_end():
    assert anmpc.scenarios.paper(duration=5.0).events == ()
    kinds = [type(e).__name__ for e in anmpc.scenarios.paper(duration=22.0).events]
    assert kinds == ["ParamChange", "ParamChange"]


def test_a_run_logs_nothing_of_the_run_before():
    # The log's columns are not zero-filled, and a run reuses the freed columns
    # of an earlier run of as many periods (cpp/include/anmpc/log_storage.hpp):
    # any entry the simulator failed to write would hold the earlier run's value.
    # The two earlier runs differ in every column, t included (another dt).
    earlier = (
        anmpc.scenarios.paper(duration=1.0, fault_joint=1, fault_time=0.5),
        anmpc.scenarios.paper(duration=2.0, dt=0.002, controller=anmpc.ControllerConfig.momentum_chain(dt=0.002)),
    )
    target = anmpc.scenarios.paper(duration=1.0, fault_time=0.6)
    logs = []
    for scenario in earlier:
        anmpc.simulate(scenario)  # its log is freed at once
        logs.append(anmpc.simulate(target))
    for field in dataclasses.fields(logs[0]):
        value = getattr(logs[0], field.name)
        if isinstance(value, np.ndarray):
            np.testing.assert_array_equal(value, getattr(logs[1], field.name), err_msg=field.name)
