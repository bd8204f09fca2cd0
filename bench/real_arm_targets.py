"""The real-sensor chain's targets on real arms, measured (docs/momentum.md, "Targets").

    python bench/real_arm_targets.py --runs 10000 --first-seed 30000 --out bench/out/targets

Sweeps seeds first-seed..first-seed+runs-1 of scenarios.random(family="mixed",
fault="any", effects="realistic", initial_error=0.3, sensor=Encoder(2^16, seed),
known_actuator=1) with ControllerConfig.momentum_chain(), keeping the rows in OUT/chunks as they
finish (an interrupted run resumes there), then prints one Markdown table:
each target, what was measured, and whether it is met (by how much if not).
The paper scenario's two targets are measured on their own runs.
"""

import argparse
import dataclasses
import pathlib

import numpy as np

import anmpc
from anmpc import sweep_store, sweeps
from sweep_table import fault_delays, size_errors

HOUR = 3600.0


def _rows(table):
    summary = sweeps.summary(table)
    ok = table[table["error"] == ""]
    faulted = ok[ok["fault"] != "none"]
    healthy = ok[ok["fault"] == "none"]
    low_h = faulted[faulted["fault_gain"] <= 0.7]
    total = fault_delays(faulted, "total")
    size_error = size_errors(faulted)
    rms = ok[["rms_error_j1", "rms_error_j2"]].max(axis=1)
    hours = float(ok["healthy_time"].sum()) / HOUR
    late = ok[["rms_error_late_j1", "rms_error_late_j2"]].max(axis=1)
    gripped = ok[ok["payload"] != "none"]["grip_recovery_s"]
    never = int(gripped.isna().sum())
    inertia = ok[["est_err_c1", "est_err_c2", "est_err_c3"]].abs().median().max()
    friction = ok[["est_err_mu1", "est_err_mu2"]].abs().median().max()
    return [
        (f"false alarms (of {len(ok)} runs, about {hours:.1f} h before any fault)", summary["false_alarms"], 1),
        ("isolation errors", summary["isolation_errors"], 0),
        ("missed, h <= 0.7 (share)", float((low_h["j1_missed"] | low_h["j2_missed"]).mean()), 0.005),
        ("total-fault delay median [s]", float(total.median()), 0.015),
        ("total-fault delay p95 [s]", float(total.quantile(0.95)), 0.050),
        ("partial (h <= 0.7) delay p95 [s]", float(fault_delays(low_h, "partial").quantile(0.95)), 0.5),
        ("abs(h_hat - h) 1 s after the flag, median", float(size_error.median()), 0.05),
        ("abs(h_hat - h) 1 s after the flag, p95", float(size_error.quantile(0.95)), 0.1),
        ("tracking RMS before the fault, p95 [rad]", float(rms.quantile(0.95)), 2e-3),
        ("tracking RMS from 2 s on, median [rad]", float(late.median()), 1e-3),
        (f"back under 1e-3 rad after a grip, median [s] ({never} of {len(gripped)} runs with a payload "
         "never back, or gripped after a flag)", float(gripped.dropna().median()), 0.3),
        ("inertias' estimate error, worst median (healthy phases, 2 s on)", float(inertia), 0.02),
        ("frictions' estimate error, worst median", float(friction), 0.10),
        ("healthy runs that lost the arm (> 0.5 rad)", int((healthy["max_error_healthy"] > 0.5).sum()), 0),
    ]


def _paper_rows():
    scenario = anmpc.scenarios.paper(controller=anmpc.ControllerConfig.momentum_chain())
    (failed_at,) = [e.t for e in scenario.events if isinstance(e, anmpc.ActuatorFault)]
    flag = anmpc.simulate(scenario).fault_time(2)
    encoder = anmpc.simulate(dataclasses.replace(scenario, sensor=anmpc.Encoder(counts_per_rev=2**16, seed=0)))
    rms = max(encoder.metrics()["rms_error_rad"].values())
    return [("paper scenario: joint 2 flagged after its fault [s] (ideal sensor)",
             (flag - failed_at) if flag is not None else float("inf"), 0.030),
            ("paper scenario: tracking RMS before the fault [rad] (2^16)", float(rms), 1e-3)]


def _verdict(value, bound) -> str:
    if value <= bound:
        return "met"
    return f"missed ({value / bound:.3g}x)" if bound > 0 else f"missed (by {value})"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=10000)
    parser.add_argument("--first-seed", type=int, default=30000, help="the first scenario seed")
    parser.add_argument("--out", type=pathlib.Path, required=True)
    parser.add_argument("--known-actuator", type=float, default=1.0, metavar="F",
                        help="the model holds the drawn torque delay and F times the drawn lag "
                             "(default 1: the actuator identified, as a user configures it)")
    args = parser.parse_args()
    chain = anmpc.ControllerConfig.momentum_chain()
    runs = [anmpc.scenarios.random(seed, controller=chain, effects="realistic", initial_error=0.3,
                                   known_actuator=args.known_actuator, sensor=anmpc.Encoder(counts_per_rev=2**16, seed=seed))
            for seed in range(args.first_seed, args.first_seed + args.runs)]
    table = sweeps.sweep(runs, progress=False, checkpoint=args.out / "chunks")
    sweeps.write(table, args.out, figures=False)
    sweep_store.discard(args.out / "chunks")  # the table is whole: as `anmpc sweep` does
    print(f"| target (seeds {args.first_seed}-{args.first_seed + args.runs - 1}) | measured | bound | verdict |")
    print("|---|---:|---:|---|")
    for name, value, bound in _rows(table) + _paper_rows():
        shown = f"{value:.3g}" if isinstance(value, float) else str(value)
        print(f"| {name} | {shown} | {bound:g} | {_verdict(value, bound)} |")


if __name__ == "__main__":
    np.seterr(all="ignore")
    main()
