"""`anmpc run`: scenario files, the folder written whole or not at all, bad
targets refused before simulating, missing extras, and unknown options."""

import subprocess
import sys

import numpy as np
import pytest

import anmpc
from anmpc import cli

USER_FILE = '''
duration = 3.0

[desired]
type = "waypoint"
t = [0.0, 1.0, 2.5]
theta = [[0.0, 0.0], [0.5, -0.3], [0.5, -0.3]]

[sensor]
counts_per_rev = 65536

[controller]
estimator = "momentum"
detector = "residual"
hold_horizon = 0.15

[[events]]
type = "actuator_fault"
t = 2.0
joint = 1
gain = 0.0
'''


def run(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "anmpc", *map(str, args)], capture_output=True, text=True,
                          cwd=cwd)


def test_config_run_writes_a_folder_that_repeats_itself(tmp_path):
    (tmp_path / "user.toml").write_text(USER_FILE)
    first = run("run", "--config", tmp_path / "user.toml", "--out", tmp_path / "a", "--no-figures")
    assert first.returncode == 0, first.stderr
    assert {p.name for p in (tmp_path / "a").iterdir()} == {"result.npz", "result.csv", "metrics.json",
                                                             "scenario.toml"}
    again = run("run", "--config", tmp_path / "a" / "scenario.toml", "--out", tmp_path / "b", "--no-figures")
    assert again.returncode == 0, again.stderr
    a = anmpc.SimResult.from_npz(tmp_path / "a" / "result.npz")
    b = anmpc.SimResult.from_npz(tmp_path / "b" / "result.npz")
    np.testing.assert_array_equal(a.tau, b.tau)
    assert a.scenario.controller.chain == "momentum" and a.scenario.sensor.counts_per_rev == 65536
    assert (tmp_path / "a" / "metrics.json").read_text() == (tmp_path / "b" / "metrics.json").read_text()


def test_a_failed_write_leaves_the_previous_folder_untouched(tmp_path, monkeypatch, capsys):
    out = tmp_path / "run"
    assert cli.main(["run", "paper", "--duration", "1", "--out", str(out), "--no-figures"]) == 0
    before = {p.name: p.read_bytes() for p in out.iterdir()}

    def disk_full(self, path):
        with open(path, "w") as f:
            f.write("half a fi")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(anmpc.SimResult, "to_csv", disk_full)
    assert cli.main(["run", "paper", "--duration", "2", "--out", str(out), "--no-figures"]) == 1
    assert "No space left on device" in capsys.readouterr().err
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert [p.name for p in tmp_path.iterdir()] == ["run"]  # no staging folder left behind


@pytest.mark.parametrize("target, message", [
    ("file", "is a file"), ("foreign", "holds files anmpc did not write"),
    ("/proc/anmpc-out", "cannot write into /proc"),
])
def test_bad_targets_exit_2_before_simulating(target, message, tmp_path):
    (tmp_path / "file").write_text("x")
    (tmp_path / "foreign").mkdir()
    (tmp_path / "foreign" / "thesis.tex").write_text("x")
    done = run("run", "paper", "--out", target, cwd=tmp_path)
    assert done.returncode == 2 and message in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1 and "Traceback" not in done.stderr
    assert (tmp_path / "foreign" / "thesis.tex").exists()


@pytest.mark.parametrize("args, message", [
    (["--config", "missing.toml"], "--config: missing.toml: No such file"),
    (["paper", "--config", "x.toml"], "--config: cannot be combined with paper"),
    (["--config", "x.toml", "--fault-time", "3"], "cannot be combined with --fault-time"),
])
def test_config_errors_exit_2(args, message, tmp_path):
    (tmp_path / "x.toml").write_text("duration = 1.0\n")
    done = run("run", *args, "--out", "o", cwd=tmp_path)
    assert done.returncode == 2 and message in done.stderr, done.stderr


def hidden(modules, args):
    """The command line run with `modules` made unimportable, as without their extra."""
    code = (f"import sys; sys.modules.update(dict.fromkeys({modules!r})); from anmpc.cli import main;"
            f"sys.exit(main({[str(a) for a in args]!r}))")
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)


@pytest.mark.parametrize("modules, args, extra", [
    (["matplotlib"], ["run", "paper", "--duration", "1"], "plot"),
    (["matplotlib"], ["run", "paper", "--duration", "1", "--no-figures", "--animate"], "plot"),
    (["dask", "distributed"], ["sweep", "--runs", "2", "--no-figures"], "sweep"),
    (["tqdm"], ["sweep", "--runs", "2", "--no-figures"], "sweep"),
    (["matplotlib"], ["sweep", "--runs", "2"], "plot"),
])
def test_a_missing_extra_is_one_line_and_exit_2_before_any_work(modules, args, extra, tmp_path):
    done = hidden(modules, [*args, "--out", tmp_path / "o"])
    assert done.returncode == 2, done.stderr
    assert done.stderr.count("\n") == 1 and f"pip install 'anmpc[{extra}]'" in done.stderr, done.stderr
    assert not (tmp_path / "o").exists()


def test_without_matplotlib_no_figures_writes_the_data(tmp_path):
    done = hidden(["matplotlib"], ["run", "paper", "--duration", "1", "--no-figures", "--out", tmp_path / "o"])
    assert done.returncode == 0, done.stderr
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == ["metrics.json", "result.csv", "result.npz",
                                                                   "scenario.toml"]


@pytest.mark.parametrize("args, message", [
    (["run", "paper", "--ouT", "x"], "unrecognized option --ouT (did you mean --out?)"),
    (["run", "paper", "--ou", "x"], "unrecognized option --ou (did you mean --out?)"),
    (["run", "paper", "--fault-jiont", "1", "--out", "x"], "(did you mean --fault-joint?)"),
    (["run", "paper", "--out=x", "--no-figure"], "(did you mean --no-figures?)"),
    (["sweep", "--runs", "2", "--out", "x", "--bogus"], "unrecognized option --bogus\n"),
    (["--vers"], "(did you mean --version?)"),
])
def test_unknown_options_are_named_with_the_closest_known_one(args, message, tmp_path):
    done = run(*args, cwd=tmp_path)
    assert done.returncode == 2 and message in done.stderr, done.stderr
    assert not (tmp_path / "x").exists()


@pytest.mark.parametrize("flag, value, field", [("--known-actuator", "-1", "known_actuator"),
                                               ("--initial-error", "2", "initial_error")])
def test_a_bad_real_arm_flag_is_refused_naming_the_field(flag, value, field, tmp_path):
    done = run("sweep", "--runs", "2", flag, value, "--out", tmp_path / "x", "--no-figures", "--no-progress")
    assert done.returncode == 2 and f"anmpc: error: {field}: " in done.stderr, done.stderr
    assert not (tmp_path / "x").exists()


def test_a_real_arm_sweep_records_the_model_it_was_given(tmp_path):
    pytest.importorskip("dask")
    pytest.importorskip("pyarrow")
    done = run("sweep", "--runs", "2", "--duration", "2", "--fault", "none", "--chain", "momentum",
               "--effects", "realistic", "--initial-error", "0.3", "--known-actuator", "1",
               "--out", tmp_path / "x", "--no-figures", "--no-progress")
    assert done.returncode == 0, done.stderr
    import pandas as pd
    rows = pd.read_parquet(tmp_path / "x" / "runs.parquet")
    assert (rows["initial_error"] == 0.3).all()
    assert (rows["model_actuator_lag"] == rows["effect_actuator_lag"]).all()
    assert (rows["model_torque_delay"] == rows["effect_torque_delay"]).all()


def test_animate_writes_the_gif(tmp_path):
    pytest.importorskip("matplotlib")
    done = run("run", "paper", "--duration", "2", "--out", tmp_path / "o", "--no-figures", "--animate")
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "o" / "arm.gif").read_bytes()[:6] == b"GIF89a"


def test_help_shows_each_default_once():
    text = " ".join(run("run", "--help").stdout.split())
    assert "default 25" in text and "replaced whole" in text and "(default: None)" not in text
    sweep = " ".join(run("sweep", "--help").stdout.split())
    assert "(default: mixed)" in sweep and "--runs RUNS number of scenarios --seed" in sweep
    assert "(default: None)" not in sweep and "(default: False)" not in sweep
