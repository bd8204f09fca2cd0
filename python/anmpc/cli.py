"""Command line: `anmpc run paper --out DIR [...]` and `anmpc sweep --runs N
--out DIR [...]` (also `python -m anmpc`)."""

from __future__ import annotations

import argparse
import json
import pathlib
import sys
from typing import List, Optional

from . import scenarios
from ._core import __version__
from .config import ControllerConfig
from .sweeps import strict_json
from .scenario import simulate
from .sensor import Encoder


def _fault_time(text: str) -> Optional[float]:
    if text.lower() == "none":
        return None
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"needs a time in seconds or 'none', got {text!r}") from None
    return value


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="anmpc", description=__doc__)
    parser.add_argument("--version", action="version", version=f"anmpc {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    run = commands.add_parser("run", help="simulate a scenario and write its figures and data",
                              formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    run.add_argument("scenario", choices=["paper"])
    run.add_argument("--out", required=True, type=pathlib.Path, help="output directory")
    run.add_argument("--fault-joint", type=int, default=2, choices=[1, 2])
    run.add_argument("--fault-time", type=_fault_time, default=25.0, help="seconds, or 'none'")
    run.add_argument("--horizon", type=int, default=None,
                     help="prediction horizon H in periods (default: the controller's, 10)")
    run.add_argument("--duration", type=float, default=30.0, help="seconds")
    run.add_argument("--no-figures", action="store_true", help="skip the PNG figures")

    sweep = commands.add_parser(
        "sweep", help="Monte Carlo sweep of random scenarios (needs the 'sweep' extra)",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    sweep.add_argument("--runs", type=_positive_int, required=True, help="number of scenarios")
    sweep.add_argument("--seed", type=_non_negative_int, default=0, help="seed of the first run; run i uses seed + i")
    sweep.add_argument("--family", default="mixed", choices=[*scenarios.FAMILIES, "mixed"])
    sweep.add_argument("--fault", default="any", choices=[*scenarios.FAULT_KINDS, "any"])
    sweep.add_argument("--duration", type=float, default=30.0, help="seconds per run")
    sweep.add_argument("--chain", choices=["paper", "momentum"], default="paper",
                       help="estimation and detection chain")
    sweep.add_argument("--counts-per-rev", type=_positive_int, default=None,
                       help="encoder resolution (default: not quantized)")
    sweep.add_argument("--noise-std", type=float, default=0.0, help="angle noise, rad")
    sweep.add_argument("--delay", type=_non_negative_int, default=0, help="measurement delay, periods")
    sweep.add_argument("--scheduler", default=None,
                       help="address of a Dask scheduler (default: this machine's cores)")
    sweep.add_argument("--out", required=True, type=pathlib.Path, help="output directory")
    sweep.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    sweep.add_argument("--no-progress", action="store_true", help="no progress bar")
    return parser


def _positive_int(text: str) -> int:
    value = _non_negative_int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"needs a whole number >= 1, got {text!r}")
    return value


def _non_negative_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"needs a whole number, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"needs a whole number >= 0, got {text!r}")
    return value


def _table(metrics: dict) -> str:
    rms = metrics["rms_error_rad"]
    lines = [f"RMS tracking error before {metrics['rms_until_s']:g} s: "
             f"joint 1 {rms['joint1']:.3e} rad, joint 2 {rms['joint2']:.3e} rad"]
    for joint, delay in metrics["detection_delay_s"].items():
        lines.append(f"detection delay {joint}: " + ("-" if delay is None else f"{delay:.3f} s"))
    lines.append("false alarms: " + (", ".join(f"joint {j}" for j in metrics["false_alarms"]) or "none"))
    lines.append("median estimate error per phase [%]:  c1      c2      c3      mu1     mu2")
    for phase in metrics["estimate_phases"]:
        errors = "".join(f"{100 * e:+8.3f}" for e in phase["relative_error"].values())
        lines.append(f"  {phase['start']:5.1f}-{phase['end']:5.1f} s{' ' * 22}{errors}")
    return "\n".join(lines)


def _sweep(args) -> int:
    try:
        from . import sweeps
        controller = ControllerConfig.momentum_chain() if args.chain == "momentum" else ControllerConfig()
        scenario_list = [
            scenarios.random(args.seed + i, family=args.family, fault=args.fault, duration=args.duration,
                             controller=controller,
                             sensor=Encoder(counts_per_rev=args.counts_per_rev, noise_std=args.noise_std,
                                            delay_periods=args.delay, seed=args.seed + i))
            for i in range(args.runs)]
        client = None
        if args.scheduler is not None:
            from distributed import Client
            client = Client(args.scheduler)
    except (ValueError, ImportError, OSError) as error:
        print(f"anmpc: error: {error}", file=sys.stderr)
        return 2
    table = sweeps.sweep(scenario_list, client=client, progress=not args.no_progress)
    written = sweeps.write(table, args.out, figures=not args.no_figures)
    print(sweeps.describe(table))
    print("wrote " + ", ".join(str(path) for path in written))
    return 0


def main(argv: Optional[List[str]] = None) -> int:
    args = _parser().parse_args(argv)
    if args.command == "sweep":
        return _sweep(args)
    try:
        scenario = scenarios.paper(fault_joint=args.fault_joint, fault_time=args.fault_time,
                                   horizon=args.horizon, duration=args.duration)
    except ValueError as error:
        print(f"anmpc: error: {error}", file=sys.stderr)
        return 2
    result = simulate(scenario)
    args.out.mkdir(parents=True, exist_ok=True)
    metrics = result.metrics()
    result.to_npz(args.out / "result.npz")
    result.to_csv(args.out / "result.csv")
    # Strict JSON: a metric that does not exist (NaN) is written as null.
    (args.out / "metrics.json").write_text(json.dumps(strict_json(metrics), indent=2, allow_nan=False) + "\n")
    if not args.no_figures:
        from .plotting import paper_figures
        paper_figures(result, args.out)
    print(_table(metrics))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
