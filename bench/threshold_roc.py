"""The momentum chain's ROC over one of its thresholds, by rerunning (docs/momentum.md, "ROC").

    python bench/threshold_roc.py --runs 1000 --first-seed 10000 --out bench/out/roc
        [--setting residual_significance] [--values 3 6 12 24 48] [--effects realistic]
        [--initial-error 0.3] [--known-actuator 1]

The momentum chain's statistic is not a score a threshold cuts: a joint is
flagged when several tests hold at once (docs/design.md §12), so scaling its
statistic (metrics.roc) barely moves its false alarms. This sweeps the same
runs (seeds first-seed.., scenarios.random(family="mixed", fault="any"),
a 2^16 counts/rev encoder) once per value of one setting and prints, per
value, false alarms per hour of healthy operation (each run counted up to
its first fault), the faults with h <= 0.7 missed and the delays.
"""

import argparse
import json
import pathlib

import anmpc
from anmpc import sweeps
from sweep_table import _cell, fault_delays

HOUR = 3600.0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=1000)
    parser.add_argument("--first-seed", type=int, default=10000)
    parser.add_argument("--out", type=pathlib.Path, required=True)
    parser.add_argument("--setting", default="residual_significance", help="the ControllerConfig field swept")
    parser.add_argument("--values", type=float, nargs="+", default=[3.0, 6.0, 12.0, 24.0, 48.0])
    parser.add_argument("--controller", default="{}", help="more ControllerConfig fields, as JSON")
    parser.add_argument("--effects", choices=anmpc.scenarios.EFFECTS, default="realistic")
    parser.add_argument("--initial-error", type=float, default=0.3)
    parser.add_argument("--known-actuator", type=float, default=1.0, metavar="F")
    args = parser.parse_args()
    base = {**anmpc.config.MOMENTUM_CHAIN, **json.loads(args.controller)}
    print(f"| {args.setting} | false alarms (runs) | per hour | missed, h <= 0.7 "
          "| total delay median / p95 [ms] | partial delay median / p95 [ms] |")
    print("|---:|---:|---:|---:|---:|---:|")
    for value in args.values:
        config = anmpc.ControllerConfig(**{**base, args.setting: value})
        runs = [anmpc.scenarios.random(seed, controller=config, initial_error=args.initial_error, effects=args.effects,
                                       known_actuator=args.known_actuator,
                                       sensor=anmpc.Encoder(seed=seed, counts_per_rev=2**16))
                for seed in range(args.first_seed, args.first_seed + args.runs)]
        table = sweeps.sweep(runs, progress=False)
        sweeps.write(table, args.out / f"{args.setting}_{value:g}", figures=False)
        print(row(value, table), flush=True)


def row(value: float, table) -> str:
    ok = table[table["error"] == ""]
    faulted = ok[ok["fault"] != "none"]
    false_alarms = int((ok["j1_false_alarm"] | ok["j2_false_alarm"]).sum())
    hours = float(ok["healthy_time"].sum()) / HOUR
    low_h = faulted[faulted["fault_gain"] <= 0.7]
    missed = int((low_h["j1_missed"] | low_h["j2_missed"]).sum())
    cells = []
    for kind in ("total", "partial"):
        delays = fault_delays(faulted if kind == "total" else low_h, kind)
        cells.append(f"{_cell(delays.median())} / {_cell(delays.quantile(0.95))}" if len(delays) else "- / -")
    return (f"| {value:g} | {false_alarms} / {len(ok)} | {false_alarms / hours:.3g} | {missed} / {len(low_h)} "
            f"| {cells[0]} | {cells[1]} |")


if __name__ == "__main__":
    main()
