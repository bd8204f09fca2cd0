"""The fault-detection table over random scenarios, per sensor (README, "Sweeps").

    python bench/sweep_table.py --runs 1000 --out bench/out/sweeps [--chain momentum] [--controller '{"mode_window": 100}']
        [--first-seed 1000] [--initial-error 0.3] [--effects realistic] [--known-actuator 1]
        [--sensor "2^16 counts/rev" ...] [--roc]

For each sensor (ideal, 2^16 and 2^12 counts/rev, sigma = 1e-6 rad of noise) it
sweeps seeds first-seed..first-seed+runs-1 of scenarios.random(family="mixed",
fault="any"), writes each sweep's files into OUT/<sensor>/ and prints one
Markdown table. The README's tables are of seeds 0-999, on which the defaults
were tuned: judge a change of the method on others too (--first-seed 1000).
--initial-error E starts every controller from a model off by up to E per
parameter (scenarios.random's initial_error), and the last column reads how
far from the truth the law's estimate ended (median over runs of each run's
median relative error in its healthy phases, from 2 s after each change).
--roc prints, after it, each sweep's ROC over the detector's threshold:
false alarms per hour of healthy operation against the delay of the faults
found (metrics.roc; the figure is roc_per_hour.png).
"""

import argparse
import json
import pathlib

import anmpc
from anmpc import sweeps

SENSORS = {
    "ideal": {},
    "2^16 counts/rev": {"counts_per_rev": 2**16},
    "2^12 counts/rev": {"counts_per_rev": 2**12},
    "noise 1e-6 rad": {"noise_std": 1e-6},
}


def _cell(q, scale=1e3):
    """Milliseconds by default; 3 significant digits for other units."""
    if q is None or q != q:
        return "-"
    return f"{scale * q:.0f}" if scale == 1e3 else f"{scale * q:.3g}"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=1000)
    parser.add_argument("--out", type=pathlib.Path, required=True)
    parser.add_argument("--chain", choices=["paper", "momentum"], default="paper")
    parser.add_argument("--controller", default="{}", help="more ControllerConfig fields, as JSON")
    parser.add_argument("--first-seed", type=int, default=0, help="the first scenario seed")
    parser.add_argument("--initial-error", type=float, default=0.0,
                        help="the controller's initial model off by up to this, per parameter")
    parser.add_argument("--sensor", action="append", choices=list(SENSORS), help="these sensors only")
    parser.add_argument("--effects", choices=anmpc.scenarios.EFFECTS, default="none",
                        help="the arm: ideal, or a real arm's effects drawn per run")
    parser.add_argument("--known-actuator", type=float, default=None, metavar="F",
                        help="the model holds the drawn torque delay and F times the drawn lag (1: known)")
    parser.add_argument("--roc", action="store_true", help="print each sweep's ROC table too")
    args = parser.parse_args()
    chain = anmpc.config.MOMENTUM_CHAIN if args.chain == "momentum" else {}
    config = anmpc.ControllerConfig(**{**chain, **json.loads(args.controller)})
    print(HEADER.replace("| label |", "| sensor |"))
    print(RULE)
    rocs = []
    for name in args.sensor or SENSORS:
        runs = [anmpc.scenarios.random(seed, controller=config, initial_error=args.initial_error, effects=args.effects,
                                       known_actuator=args.known_actuator, sensor=anmpc.Encoder(seed=seed, **SENSORS[name]))
                for seed in range(args.first_seed, args.first_seed + args.runs)]
        table = sweeps.sweep(runs, progress=False)
        sweeps.write(table, args.out / folder_name(name))
        print(row(name, table), flush=True)
        rocs.append((name, table))
    for name, table in rocs if args.roc else ():
        print(f"\nROC, {name}:\n")
        print("\n".join(roc_rows(table)))


def folder_name(label: str) -> str:
    return label.replace(" ", "_").replace("/", "_").replace("^", "")


HEADER = ("| label | false alarms | isolation errors | missed (faulted runs) | missed, h <= 0.7 "
          "| total delay median / p95 [ms] | partial delay median / p95 [ms] "
          "| torque at rest, median RMS j1 / j2 [N m] | tracking RMS before the fault, median / p95 [rad] "
          "| abs(h_hat - h) 1 s after the flag, median / p95 | law's estimate error c1 / c2 / c3 / mu1 / mu2 [%] "
          "| lost the path (> 0.5 rad) / stopped for it |")
RULE = "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"


def fault_delays(faulted, kind: str):
    """The flag delays of the faulted joint, in the runs with a `kind` fault."""
    rows = faulted[faulted["fault"] == kind]
    return rows["j1_delay"].where(rows["fault_joint"] == 1, rows["j2_delay"]).dropna()


def size_errors(faulted):
    """|h_hat - h| of the faulted joint one second after its flag, where flagged."""
    sized = faulted["j1_h_hat"].where(faulted["fault_joint"] == 1, faulted["j2_h_hat"])
    return (sized - faulted["fault_gain"]).abs().dropna()


def row(label: str, table) -> str:
    """One Markdown row of a sweep's table (the columns of HEADER)."""
    s = sweeps.summary(table)
    ok = table[table["error"] == ""]
    faulted = ok[ok["fault"] != "none"]
    delays = {}
    for kind in ("total", "partial"):
        values = fault_delays(faulted, kind)
        delays[kind] = (values.median(), values.quantile(0.95)) if len(values) else (None, None)
    rest = s["rest_torque_rms_median"]
    low_h = faulted[faulted["fault_gain"] <= 0.7]
    missed_low = int((low_h["j1_missed"] | low_h["j2_missed"]).sum())
    rms = ok[["rms_error_j1", "rms_error_j2"]].max(axis=1)
    size_error = size_errors(faulted)
    return (f"| {label} | {s['false_alarms']} / {s['runs']} ({100 * s['false_alarm_rate']:.1f} %) "
            f"| {s['isolation_errors']} | {s['missed']} / {s['faulted_runs']} | {missed_low} / {len(low_h)} "
            f"| {_cell(delays['total'][0])} / {_cell(delays['total'][1])} "
            f"| {_cell(delays['partial'][0])} / {_cell(delays['partial'][1])} "
            f"| {_cell(rest['joint1'], 1)} / {_cell(rest['joint2'], 1)} "
            f"| {rms.median():.2g} / {rms.quantile(0.95):.2g} "
            f"| {_cell(size_error.median(), 1)} / {_cell(size_error.quantile(0.95), 1)} "
            f"| {_estimate_errors(ok)} | {s['lost_path']} / {s['stopped_lost']} |")


def roc_rows(table):
    """The ROC as a Markdown table: per threshold scale, false alarms per hour
    of healthy operation, the share of faulted runs detected and the delay."""
    ok = table[table["error"] == ""]
    yield "| threshold scale | false alarms per hour | detected | delay median / p95 [ms] |"
    yield "|---:|---:|---:|---:|"
    for p in sweeps.summary(ok)["roc"]:
        yield (f"| {p['scale']:.2g} | {p['false_alarms_per_hour']:.3g} | {100 * p['detection_rate']:.1f} % "
               f"| {_cell(p['median_delay'])} / {_cell(p['p95_delay'])} |")


def _estimate_errors(ok) -> str:
    """Median over runs of the law's absolute relative estimate error, per parameter, in %."""
    return " / ".join(f"{100 * ok[f'est_err_{p}'].abs().median():.1f}" for p in ("c1", "c2", "c3", "mu1", "mu2"))


if __name__ == "__main__":
    main()
