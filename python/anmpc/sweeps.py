"""Monte Carlo sweeps on Dask: one table row per scenario, in input order.

Needs the `sweep` extra (dask[distributed], pandas, tqdm; pyarrow for
parquet files), imported only when a sweep runs.
"""

from __future__ import annotations

import importlib
import json
import math
import os
import pathlib
import tempfile
import time
import traceback
from typing import Any, Dict, Iterable, List, Optional

import numpy as np

from . import extras
from .metrics import LOST_PATH, roc, run_row
from .scenario import Scenario
from .simulation import simulate
from .sweep_figures import sweep_figures
from .sweep_store import SweepStore, pending, plain_row



def require_extra():
    """dask, pandas and tqdm, or MissingExtra naming the 'sweep' extra: a
    caller checks this before it builds the scenarios."""
    return extras.sweeping("dask"), extras.sweeping("pandas"), extras.sweeping("tqdm").tqdm


def run_one(scenario: Scenario) -> Dict[str, Any]:
    """The table row of one scenario: its meta, then the run's metrics; a run
    that raises becomes a row with its error text."""
    row: Dict[str, Any] = dict(scenario.meta)
    start = time.perf_counter()
    try:
        row.update(run_row(simulate(scenario)))
        row["error"] = ""
    except Exception:  # a failed run is a row of the table, never a lost sweep
        row["error"] = traceback.format_exc(limit=3)
    row["run_time_s"] = time.perf_counter() - start
    return row


def _progress_callback(bar):
    from dask.callbacks import Callback

    class TqdmCallback(Callback):
        """Advances a tqdm bar as the local scheduler finishes each run."""

        def _posttask(self, key, result, dsk, state, worker_id):
            if isinstance(result, dict):
                bar.update(1)

    return TqdmCallback()


# Finished runs per chunk of a checkpointed sweep: an interruption loses at
# most the runs under way, and a chunk costs one small file.
CHUNK_RUNS = 64


def sweep(scenarios: Iterable[Scenario], *, client=None, progress: bool = True, checkpoint=None):
    """Run every scenario and return a pandas.DataFrame, one row each, in order.

    client=None runs on this machine's cores with Dask's local scheduler
    (processes, no server); a dask.distributed.Client runs the same tasks on
    its cluster unchanged (a task whose worker dies is run again, and its row
    taken once). progress shows a tqdm bar. checkpoint: a folder where the
    rows are kept as they finish (anmpc.sweep_store); a sweep interrupted
    there resumes, running only what is missing, and a folder of another
    sweep is refused (ValueError) before any run.
    """
    dask, pandas, tqdm = require_extra()
    scenarios = list(scenarios)
    for i, scenario in enumerate(scenarios):
        if not isinstance(scenario, Scenario):
            raise ValueError(f"scenarios: item {i} is a {type(scenario).__name__}, not an anmpc.Scenario")
    if not scenarios:
        return pandas.DataFrame()
    store = SweepStore(checkpoint, scenarios) if checkpoint is not None else None
    rows = store.open() if store is not None else {}
    todo = pending(len(scenarios), rows)
    save = store.save if store is not None else (lambda chunk: None)
    with tqdm(total=len(scenarios), initial=len(rows), unit="run", disable=not progress) as bar:
        if client is None:
            _run_local(dask, [(i, scenarios[i]) for i in todo], rows, save, bar)
        else:
            _run_on(client, [(i, scenarios[i]) for i in todo], rows, save, bar)
    return pandas.DataFrame([rows[i] for i in range(len(scenarios))])


def _run_local(dask, work, rows, save, bar) -> None:
    """Dask's local scheduler, a chunk at a time."""
    for start in range(0, len(work), CHUNK_RUNS):
        part = work[start:start + CHUNK_RUNS]
        tasks = [dask.delayed(run_one, pure=False)(s) for _, s in part]
        with _progress_callback(bar):
            done = dask.compute(*tasks, scheduler="processes", num_workers=os.cpu_count())
        chunk = {i: plain_row(row) for (i, _), row in zip(part, done)}
        rows.update(chunk)
        save(chunk)


def _run_on(client, work, rows, save, bar) -> None:
    """A distributed cluster: rows as they complete, saved a chunk at a time."""
    distributed = extras.sweeping("distributed")
    futures = client.map(run_one, [s for _, s in work], pure=False)
    index = {future.key: i for (i, _), future in zip(work, futures)}
    chunk = {}
    # A task whose worker dies is run again by the scheduler; its future
    # completes once, and its row has one place.
    for future, row in distributed.as_completed(futures, with_results=True):
        chunk[index[future.key]] = plain_row(row)
        bar.update(1)
        if len(chunk) >= CHUNK_RUNS:
            rows.update(chunk)
            save(chunk)
            chunk = {}
    rows.update(chunk)
    save(chunk)


def _quantiles(values: np.ndarray) -> Dict[str, Optional[float]]:
    values = values[np.isfinite(values)]
    if not values.size:
        return {"n": 0, "median": None, "p95": None, "max": None}
    return {"n": int(values.size), "median": float(np.median(values)),
            "p95": float(np.percentile(values, 95)), "max": float(values.max())}


def _working_joint_quantiles(ok, name: str) -> Dict[str, Any]:
    out = {}
    for j in (1, 2):
        working = ok[~ok[f"j{j}_flagged"].astype(bool) & ~((ok["fault"] != "none") & (ok["fault_joint"] == j))]
        out[f"joint{j}"] = _quantiles(working[f"{name}_j{j}"].to_numpy(float))
    return out


def summary(table) -> Dict[str, Any]:
    """Rates and delay statistics of a sweep table (the `summary.json`)."""
    ok = table[table["error"] == ""]
    n = len(ok)
    false_alarm = ok["j1_false_alarm"] | ok["j2_false_alarm"]
    isolation = ok["j1_isolation_error"] | ok["j2_isolation_error"]
    faulted = ok[ok["fault"] != "none"]
    missed = faulted["j1_missed"] | faulted["j2_missed"]
    out: Dict[str, Any] = {
        "runs": int(len(table)),
        "failed_runs": int(len(table) - n),
        "false_alarm_rate": float(false_alarm.mean()) if n else None,
        "false_alarms": int(false_alarm.sum()),
        "isolation_errors": int(isolation.sum()),
        "faulted_runs": int(len(faulted)),
        "missed_rate": float(missed.mean()) if len(faulted) else None,
        "missed": int(missed.sum()),
        "rest_torque_rms_median": {f"joint{j}": _finite_median(ok[f"rest_torque_rms_j{j}"]) for j in (1, 2)},
        "rest_torque_rms_p95": {f"joint{j}": _finite_quantile(ok[f"rest_torque_rms_j{j}"], 95) for j in (1, 2)},
        "rms_error_median": {f"joint{j}": _finite_median(ok[f"rms_error_j{j}"]) for j in (1, 2)},
        # Runs that lost the path before any fault or flag (over 0.5 rad), and
        # those the controller stopped for it.
        "lost_path": int((ok["max_error_healthy"] > LOST_PATH).sum()),
        "stopped_lost": int(ok["stopped_lost"].sum()),
        # A working joint's stop, per joint: over the runs that stopped with
        # that joint neither failed nor flagged (a flagged joint's torque is
        # off); NaN rows, still moving at the end, are left out of the quantiles.
        "stop_time": _working_joint_quantiles(ok, "stop_time"),
        "stop_distance": _working_joint_quantiles(ok, "stop_distance"),
        "delay": {},
        "delay_raw": {},
    }
    for kind in sorted(set(faulted["fault"])):
        for joint in (1, 2):
            rows = faulted[(faulted["fault"] == kind) & (faulted["fault_joint"] == joint)]
            key = f"{kind}_joint{joint}"
            out["delay"][key] = _quantiles(rows[f"j{joint}_delay"].to_numpy(float))
            out["delay_raw"][key] = _quantiles(rows[f"j{joint}_delay_raw"].to_numpy(float))
    out["roc"] = roc(ok)
    return out


def describe(table) -> str:
    """A few lines for the terminal: the headline rates and delays."""
    s = summary(table)
    lines = [f"{s['runs']} runs ({s['failed_runs']} failed), {s['faulted_runs']} with a fault",
             f"false alarms: {s['false_alarms']} ({100 * (s['false_alarm_rate'] or 0):.1f} %), "
             f"isolation errors: {s['isolation_errors']}, missed faults: {s['missed']}"]
    for key, q in s["delay"].items():
        if q["n"]:
            lines.append(f"delay {key}: median {1e3 * q['median']:.0f} ms, p95 {1e3 * q['p95']:.0f} ms "
                         f"({q['n']} flagged)")
    rest = s["rest_torque_rms_median"]
    lines.append(f"torque at rest, median RMS: joint 1 {_fmt(rest['joint1'])} N m, "
                 f"joint 2 {_fmt(rest['joint2'])} N m")
    for joint in ("joint1", "joint2"):
        time, distance = s["stop_time"][joint], s["stop_distance"][joint]
        if time["n"]:
            lines.append(f"stop of the working {joint.replace('joint', 'joint ')}: median {_fmt(time['median'])} s "
                         f"and {_fmt(distance['median'])} rad, p95 {_fmt(time['p95'])} s and "
                         f"{_fmt(distance['p95'])} rad ({time['n']} stops)")
    return "\n".join(lines)


def _fmt(value: Optional[float]) -> str:
    return "-" if value is None else f"{value:.3g}"


def _finite_median(column) -> Optional[float]:
    return _finite_quantile(column, 50)


def _finite_quantile(column, q: float) -> Optional[float]:
    values = column.to_numpy(float)
    values = values[np.isfinite(values)]
    return float(np.percentile(values, q)) if values.size else None


def write(table, out: pathlib.Path, *, figures: bool = True) -> List[pathlib.Path]:
    """Write runs.parquet (runs.csv without pyarrow), summary.json and the
    figures into `out`, each file through a temporary name then renamed, so
    an interrupted write never leaves a truncated file."""
    out.mkdir(parents=True, exist_ok=True)
    written = []
    try:
        importlib.import_module("pyarrow")
        name, writer = "runs.parquet", lambda path: table.to_parquet(path, index=False)
    except ImportError:
        name, writer = "runs.csv", lambda path: table.to_csv(path, index=False)
    written.append(_atomic(out / name, writer))
    text = json.dumps(strict_json(summary(table)), indent=2, allow_nan=False) + "\n"
    written.append(_atomic(out / "summary.json", lambda path: pathlib.Path(path).write_text(text)))
    if figures:
        for fig_name, fig in sweep_figures(table).items():
            written.append(_atomic(out / fig_name, lambda path, f=fig: f.savefig(path, dpi=110, format="png")))
    return written


def _atomic(path: pathlib.Path, write_to) -> pathlib.Path:
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    os.close(handle)
    try:
        write_to(temporary)
        os.chmod(temporary, 0o666 & ~_umask())  # mkstemp's 0600 is not what a plain write gives
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise
    return path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def strict_json(value):
    """JSON without NaN: non-finite numbers become null."""
    if isinstance(value, dict):
        return {k: strict_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [strict_json(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value
