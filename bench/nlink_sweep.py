"""The n-joint chain's sweep (docs/nlink.md, "The chain's runs"): random runs
of the UR5 or the Panda with a payload gripped and released and, in three
runs of four, an actuator fault on a random joint; the issue's targets'
columns:

    python bench/nlink_sweep.py --robot ur5 --runs 200 --first-seed 0 [--effects realistic]

Needs the nlink and sweep extras and example-robot-data. Runs on this
machine's cores with Dask's local scheduler."""

import argparse
import functools
import sys

import numpy as np

import anmpc
from anmpc import serial_runs


LOST_PATH = 0.5  # rad: the real-arms issue's "loses the arm"


@functools.lru_cache(maxsize=None)
def _robot(name: str) -> anmpc.Robot:
    return anmpc.Robot.from_example(name)


def run(name: str, seed: int, effects: str) -> dict:
    robot = _robot(name)
    scenario = serial_runs.random_scenario(robot, seed, effects=effects)
    return serial_runs.run_metrics(scenario, serial_runs.simulate(robot, scenario))


def table(rows) -> str:
    import pandas

    t = pandas.DataFrame(rows)
    faulted = t[(t.fault_joint >= 0) & ~t.false_alarm]
    found = faulted[faulted.detected.astype(bool)]
    total = found[found.fault_gain == 0.0]
    partial = found[found.fault_gain > 0.0]
    q = lambda s, p: f"{np.quantile(s, p):.3g}" if len(s) else "-"  # noqa: E731
    lines = [
        f"runs {len(t)}, faulted {int((t.fault_joint >= 0).sum())}, healthy {int((t.fault_joint < 0).sum())}",
        f"false alarms {int(t.false_alarm.sum())}",
        f"isolation errors {int(found.isolation_error.astype(bool).sum())}",
        f"missed {len(faulted) - len(found)} of {len(faulted)} (partial missed "
        f"{int((~faulted[faulted.fault_gain > 0].detected.astype(bool)).sum())} of {int((faulted.fault_gain > 0).sum())})",
        f"total-fault delay median {q(total.delay, 0.5)} s, p95 {q(total.delay, 0.95)} s",
        f"partial delay median {q(partial.delay, 0.5)} s, p95 {q(partial.delay, 0.95)} s",
        f"|h_hat - h| 1 s after the flag: median {q(found.h_error.dropna(), 0.5)}, p95 {q(found.h_error.dropna(), 0.95)}",
        f"tracking RMS before the fault: median {q(t.tracking_rms, 0.5)} rad, p95 {q(t.tracking_rms, 0.95)} rad, "
        f"max error {t.tracking_max.max():.3g} rad",
        f"runs that lost the path (tracking error over {LOST_PATH} rad before the fault) "
        f"{int((t.tracking_max > LOST_PATH).sum())}",
        f"payload changes adopted per run: median {q(t.payload_changes, 0.5)}",
    ]
    return "\n".join(lines)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="ur5")
    parser.add_argument("--runs", type=int, default=200)
    parser.add_argument("--first-seed", type=int, default=0)
    parser.add_argument("--effects", default="none", choices=serial_runs.EFFECTS)
    args = parser.parse_args()
    try:
        dask = anmpc.extras.sweeping("dask")
        anmpc.extras.sweeping("pandas")
        _robot(args.robot)
    except (anmpc.extras.MissingExtra, ValueError) as error:
        print(error, file=sys.stderr)
        return 2
    seeds = range(args.first_seed, args.first_seed + args.runs)
    tasks = [dask.delayed(run, pure=False)(args.robot, s, args.effects) for s in seeds]
    rows = dask.compute(*tasks, scheduler="processes")
    print(f"{args.robot}, effects {args.effects}, seeds {seeds.start}-{seeds.stop - 1}")
    print(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
