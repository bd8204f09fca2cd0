"""anmpc.sweep: rows in order, the same table on every Dask scheduler, failures as rows, files."""

import dataclasses
import json
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

import anmpc
from anmpc import scenarios, sweeps

distributed = pytest.importorskip("distributed")


def small_sweep(n, duration=8.0, sensor=None):
    return [scenarios.random(seed, duration=duration,
                             sensor=None if sensor is None else dataclasses.replace(sensor, seed=seed))
            for seed in range(n)]


def comparable(table):
    return table.drop(columns=["run_time_s"])


@pytest.fixture(scope="module")
def local_table():
    return anmpc.sweep(small_sweep(200), progress=False)


def test_rows_in_input_order_with_meta_columns(local_table):
    assert list(local_table["seed"]) == list(range(200))
    assert (local_table["error"] == "").all()
    expected = pd.DataFrame([sweeps.run_one(s) for s in small_sweep(3)])
    pd.testing.assert_frame_equal(comparable(local_table.iloc[:3]), comparable(expected))


def test_a_local_cluster_gives_the_identical_table(local_table):
    # ":0", a free port: with None the scheduler's HTTP server still takes
    # 8787, and warns (an error here) when another cluster holds it.
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as cluster, distributed.Client(cluster) as client:
        on_cluster = anmpc.sweep(small_sweep(200), client=client, progress=False)
    pd.testing.assert_frame_equal(comparable(on_cluster), comparable(local_table))


def test_metrics_agree_with_the_run_itself(local_table):
    row = local_table.iloc[7]
    result = anmpc.simulate(small_sweep(8)[7])
    for joint in (1, 2):
        flag = result.fault_time(joint)
        assert (flag is None and np.isnan(row[f"j{joint}_flag_time"])) or flag == row[f"j{joint}_flag_time"]


class BrokenScenario(anmpc.Scenario):
    @property
    def steps(self):
        raise RuntimeError("this run breaks")


def test_a_failing_run_is_a_row_with_its_error():
    runs = small_sweep(2)
    broken = BrokenScenario(duration=1.0, meta={"seed": 99})
    table = anmpc.sweep([runs[0], broken, runs[1]], progress=False)
    assert list(table["seed"]) == [0, 99, 1]
    assert "this run breaks" in table["error"][1] and table["error"][0] == "" == table["error"][2]
    assert sweeps.summary(table)["failed_runs"] == 1


def test_progress_bar_only_when_asked(capsys):
    anmpc.sweep(small_sweep(2), progress=True)
    assert "run" in capsys.readouterr().err
    anmpc.sweep(small_sweep(2), progress=False)
    assert capsys.readouterr().err == ""


def test_rejects_what_is_not_a_scenario():
    with pytest.raises(ValueError, match="^scenarios: item 1"):
        anmpc.sweep([scenarios.random(0), "run"], progress=False)


def test_summary_counts(local_table):
    s = sweeps.summary(local_table)
    assert s["runs"] == 200 and s["faulted_runs"] == int((local_table["fault"] != "none").sum())
    fa = local_table["j1_false_alarm"] | local_table["j2_false_alarm"]
    assert s["false_alarms"] == int(fa.sum())
    roc = s["roc"]
    rates = [p["false_alarm_rate"] for p in roc]
    assert rates == sorted(rates, reverse=True)  # a higher threshold never alarms more
    at_one = next(p for p in roc if p["scale"] == 1.0)
    assert at_one["false_alarm_rate"] == pytest.approx(s["false_alarm_rate"])


def test_core_imports_without_the_sweep_extra():
    code = ("import sys; sys.modules.update(dask=None, pandas=None, tqdm=None, distributed=None)\n"
            "import anmpc\n"
            "r = anmpc.simulate(anmpc.scenarios.random(1, duration=1.0, fault='none'))\n"
            "try:\n    anmpc.sweep([])\nexcept ImportError as e:\n    print(e)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "pip install 'anmpc[sweep]'" in done.stdout


def test_cli_sweep_writes_its_files(tmp_path):
    out = tmp_path / "sweep"
    done = subprocess.run([sys.executable, "-m", "anmpc", "sweep", "--runs", "4", "--duration", "8",
                           "--counts-per-rev", "65536", "--effects", "realistic", "--no-progress",
                           "--out", str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    table = pd.read_parquet(out / "runs.parquet")
    assert list(table["seed"]) == [0, 1, 2, 3]
    assert list(table["effects"]) == ["realistic"] * 4  # the rows carry the drawn effects
    assert list(table["effect_coulomb_j1"]) == [anmpc.scenarios.random(s, effects="realistic").effects.coulomb[0]
                                                for s in range(4)]
    summary = json.loads((out / "summary.json").read_text())  # strict JSON: no NaN
    assert summary["runs"] == 4
    for name in ("delay_histogram.png", "roc.png", "false_alarms_by_family.png"):
        assert (out / name).stat().st_size > 0


@pytest.mark.parametrize("args", [["--runs", "0"], ["--runs", "x"], ["--family", "circles"],
                                  ["--fault", "some"], ["--counts-per-rev", "-2"], ["--delay", "-1"],
                                  ["--noise-std", "-1"], ["--duration", "5"]])
def test_cli_sweep_bad_arguments_exit_2(args, tmp_path):
    done = subprocess.run([sys.executable, "-m", "anmpc", "sweep", "--runs", "2", *args, "--out",
                           str(tmp_path / "o")], capture_output=True, text=True)
    assert done.returncode == 2, done.stderr
    assert "error" in done.stderr and "Traceback" not in done.stderr


# --------------------------------------------------------------- resuming

KILLABLE = """
import sys
from anmpc import cli, sweeps
sweeps.CHUNK_RUNS = 8  # many chunks in a short sweep
sys.exit(cli.main(sys.argv[1:]))
"""


def _cli_sweep(out, runs, *extra, wait=True):
    command = [sys.executable, "-c", KILLABLE, "sweep", "--runs", str(runs), "--duration", "8",
               "--no-figures", "--no-progress", "--out", str(out), *extra]
    if not wait:
        return subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return subprocess.run(command, capture_output=True, text=True)


def test_a_sweep_killed_with_sigkill_resumes_to_the_uninterrupted_table(tmp_path):
    import signal
    import time

    out = tmp_path / "sweep"
    running = _cli_sweep(out, 48, wait=False)
    chunks = out / "chunks"
    deadline = time.monotonic() + 120
    while len(list(chunks.glob("chunk-*.json"))) < 2 and running.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    running.send_signal(signal.SIGKILL)
    running.wait()
    kept = {}
    for chunk in chunks.glob("chunk-*.json"):  # each whole: it parses
        kept.update(json.loads(chunk.read_text()))
    assert 16 <= len(kept) < 48 and not (out / "runs.parquet").exists()
    resumed = _cli_sweep(out, 48)
    assert resumed.returncode == 0, resumed.stderr
    table = pd.read_parquet(out / "runs.parquet")
    assert not chunks.exists()  # gone once the table is written
    # The kept runs were not run again (their timings are the chunks'), and
    # the table is the uninterrupted one's.
    for position, row in kept.items():
        assert table["run_time_s"][int(position)] == row["run_time_s"]
    uninterrupted = _cli_sweep(tmp_path / "again", 48)
    assert uninterrupted.returncode == 0, uninterrupted.stderr
    pd.testing.assert_frame_equal(comparable(table), comparable(pd.read_parquet(tmp_path / "again" / "runs.parquet")))


def test_a_folder_holding_another_interrupted_sweep_is_refused(tmp_path):
    out = tmp_path / "sweep"
    store = anmpc.sweep_store.SweepStore(out / "chunks", small_sweep(3))
    store.open()
    done = _cli_sweep(out, 4)
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "interrupted sweep of other arguments" in lines[0]


@pytest.mark.long
def test_a_cluster_worker_killed_mid_sweep_costs_no_row_and_duplicates_none(tmp_path, local_table):
    import os
    import signal
    import threading
    import time

    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as cluster, distributed.Client(cluster) as client:
        result = {}
        worker = threading.Thread(target=lambda: result.update(table=anmpc.sweep(
            small_sweep(200), client=client, progress=False, checkpoint=tmp_path / "chunks")))
        worker.start()
        deadline = time.monotonic() + 120
        while not list((tmp_path / "chunks").glob("chunk-*.json")) and time.monotonic() < deadline:
            time.sleep(0.05)
        nanny = next(iter(cluster.workers.values()))
        os.kill(nanny.process.process.pid, signal.SIGKILL)  # the worker; its nanny starts another
        worker.join(timeout=300)
    pd.testing.assert_frame_equal(comparable(result["table"]), comparable(local_table))


def test_a_folder_of_another_anmpc_build_is_refused(tmp_path, monkeypatch):
    scenarios_ = small_sweep(2)
    anmpc.sweep_store.SweepStore(tmp_path, scenarios_).open()
    assert anmpc.sweep_store.SweepStore(tmp_path, scenarios_).open() == {}  # the same build: resumes
    monkeypatch.setattr(anmpc.sweep_store, "build_digest", lambda: "another build")
    with pytest.raises(ValueError, match="another anmpc build"):
        anmpc.sweep_store.SweepStore(tmp_path, scenarios_).open()
