"""Command line: `anmpc run paper --out DIR [...]`, `anmpc run --config
scenario.toml --out DIR` and `anmpc sweep --runs N --out DIR [...]` (also
`python -m anmpc`)."""

from __future__ import annotations

import argparse
import difflib
import json
import pathlib
import sys
from typing import Dict, List, Optional, Tuple

from . import extras, scenarios, settings_page, sweep_store, sweeps
from ._core import __version__
from .config import ControllerConfig
from .output_folder import check_target, replaced_folder
from .plotting import PAPER_FIGURES
from .scenario import Scenario
from .simulation import simulate
from .sensor import Encoder
from .extras import MissingExtra


_NO_FAULT = object()  # --fault-time none (None means: not given)


def _fault_time(text: str):
    if text.lower() == "none":
        return _NO_FAULT
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"needs a time in seconds or 'none', got {text!r}") from None
    return value


class _DefaultsFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Shows a default only where there is one: not for a required option,
    a flag, or an option whose help says what leaving it out means."""

    def _get_help_string(self, action):
        if action.required or action.default is None or action.default is False:
            return action.help
        return super()._get_help_string(action)


class _Parser(argparse.ArgumentParser):
    """No abbreviated options (`--ou` is not `--out`), and an unknown option
    is reported first, with the closest known one."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("allow_abbrev", False)
        kwargs.setdefault("formatter_class", _DefaultsFormatter)
        super().__init__(*args, **kwargs)

    def check_options(self, tokens: List[str]) -> None:
        """Exit 2 at the first long option this parser does not know (argparse
        would first complain of a missing required one)."""
        known = list(self._option_string_actions)
        for token in tokens:
            if token == "--":
                return
            name = token.split("=", 1)[0]
            if name.startswith("--") and name not in known:
                close = difflib.get_close_matches(name.lower(), known, n=1, cutoff=0.75)
                self.error(f"unrecognized option {name}" + (f" (did you mean {close[0]}?)" if close else ""))


def _parser() -> Tuple[_Parser, Dict[str, _Parser]]:
    parser = _Parser(prog="anmpc", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"anmpc {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    run = commands.add_parser("run", help="simulate a scenario and write its figures and data")
    run.add_argument("scenario", nargs="?", choices=["paper"],
                     help="the paper's scenario (the default without --config)")
    run.add_argument("--config", type=pathlib.Path, default=None,
                     help="a scenario file (TOML) instead of the paper's; see docs/examples")
    run.add_argument("--out", required=True, type=pathlib.Path, help="output folder (replaced whole)")
    run.add_argument("--fault-joint", type=int, default=None, choices=[1, 2], help="paper only (default 2)")
    run.add_argument("--fault-time", type=_fault_time, default=None,
                     help="paper only: seconds, or 'none' (default 25)")
    run.add_argument("--horizon", type=int, default=None,
                     help="paper only: prediction horizon H in periods (default: the controller's, 10)")
    run.add_argument("--duration", type=float, default=None, help="paper only: seconds (default 30)")
    run.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    run.add_argument("--animate", action="store_true", help="also write arm.gif, the arm moving")

    sweep = commands.add_parser("sweep", help="Monte Carlo sweep of random scenarios (needs the 'sweep' extra)")
    sweep.add_argument("--runs", type=_positive_int, required=True, help="number of scenarios")
    sweep.add_argument("--seed", type=_non_negative_int, default=0, help="seed of the first run; run i uses seed + i")
    sweep.add_argument("--family", default="mixed", choices=[*scenarios.FAMILIES, "mixed"],
                       help="scenario family (mixed: one of the others per run)")
    sweep.add_argument("--fault", default="any", choices=[*scenarios.FAULT_KINDS, "any"],
                       help="fault kind (any: one of the others per run)")
    sweep.add_argument("--duration", type=float, default=30.0, help="seconds per run")
    sweep.add_argument("--chain", choices=["paper", "momentum"], default="paper",
                       help="estimation and detection chain")
    sweep.add_argument("--counts-per-rev", type=_positive_int, default=None,
                       help="encoder resolution (default: not quantized)")
    sweep.add_argument("--noise-std", type=float, default=0.0, help="angle noise, rad")
    sweep.add_argument("--delay", type=_non_negative_int, default=0, help="measurement delay, periods")
    sweep.add_argument("--effects", default="none", choices=scenarios.EFFECTS,
                       help="the arm: ideal, or a real arm's effects drawn per run")
    sweep.add_argument("--initial-error", type=float, default=0.0,
                       help="the controller's initial model off by up to this share, per parameter")
    sweep.add_argument("--known-actuator", type=float, default=None, metavar="F",
                       help="the model holds the drawn torque delay and F times the drawn lag (1: known)")
    sweep.add_argument("--scheduler", default=None,
                       help="address of a Dask scheduler (default: this machine's cores)")
    sweep.add_argument("--out", required=True, type=pathlib.Path, help="output directory")
    sweep.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    sweep.add_argument("--no-progress", action="store_true", help="no progress bar")
    settings = commands.add_parser("settings", help="print every controller setting (docs/settings.md)")
    return parser, {"run": run, "sweep": sweep, "settings": settings}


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
        sweeps.require_extra()
        if not args.no_figures:
            extras.plotting()
        controller = ControllerConfig.momentum_chain() if args.chain == "momentum" else ControllerConfig()
        scenario_list = [
            scenarios.random(args.seed + i, family=args.family, fault=args.fault, duration=args.duration,
                             controller=controller, effects=args.effects,
                             initial_error=args.initial_error, known_actuator=args.known_actuator,
                             sensor=Encoder(counts_per_rev=args.counts_per_rev, noise_std=args.noise_std,
                                            delay_periods=args.delay, seed=args.seed + i))
            for i in range(args.runs)]
        client = None
        if args.scheduler is not None:
            client = extras.sweeping("distributed").Client(args.scheduler)
    except (ValueError, ImportError, OSError) as error:
        print(f"anmpc: error: {error}", file=sys.stderr)
        return 2
    # The rows are kept in OUT/chunks as they finish: the same command after an
    # interruption resumes there; the chunks go once the table is written.
    chunks = args.out / CHUNKS
    try:
        table = sweeps.sweep(scenario_list, client=client, progress=not args.no_progress, checkpoint=chunks)
    except ValueError as error:
        print(f"anmpc: error: {error}", file=sys.stderr)
        return 2
    written = sweeps.write(table, args.out, figures=not args.no_figures)
    sweep_store.discard(chunks)
    print(sweeps.describe(table))
    print("wrote " + ", ".join(str(path) for path in written))
    return 0


CHUNKS = "chunks"  # the folder under `anmpc sweep --out` that keeps finished rows
PAPER_OPTIONS = ("fault_joint", "fault_time", "horizon", "duration")
# Every file `anmpc run` may write: an earlier run's folder may be replaced.
RUN_FILES = ("result.npz", "result.csv", "metrics.json", "scenario.toml", "arm.gif", *PAPER_FIGURES)


def _run_scenario(args) -> Scenario:
    given = {name: getattr(args, name) for name in PAPER_OPTIONS if getattr(args, name) is not None}
    if args.config is not None:
        if args.scenario is not None or given:
            options = ", ".join("--" + name.replace("_", "-") for name in given) or "paper"
            raise ValueError(f"--config: cannot be combined with {options} (put them in the file)")
        return Scenario.from_toml(args.config)
    if "fault_time" in given and given["fault_time"] is _NO_FAULT:
        given["fault_time"] = None
    return scenarios.paper(**given)


def _run(args) -> int:
    try:
        scenario = _run_scenario(args)
        check_target(args.out, RUN_FILES)
        if not args.no_figures or args.animate:
            extras.plotting()
    except (ValueError, MissingExtra) as error:
        hint = " (or --no-figures)" if isinstance(error, MissingExtra) and not args.animate else ""
        print(f"anmpc: error: {error}{hint}", file=sys.stderr)
        return 2
    except OSError as error:  # the scenario file
        print(f"anmpc: error: --config: {error.filename}: {error.strerror}", file=sys.stderr)
        return 2
    result = simulate(scenario)
    metrics = result.metrics()
    try:
        with replaced_folder(args.out) as staging:
            result.to_npz(staging / "result.npz")
            result.to_csv(staging / "result.csv")
            # Strict JSON: a metric that does not exist (NaN) is written as null.
            text = json.dumps(sweeps.strict_json(metrics), indent=2, allow_nan=False)
            (staging / "metrics.json").write_text(text + "\n")
            scenario.to_toml(staging / "scenario.toml")
            if not args.no_figures:
                from .plotting import paper_figures
                paper_figures(result, staging)
            if args.animate:
                from .animation import animate
                animate(result, staging / "arm.gif")
    except OSError as error:
        print(f"anmpc: error: writing {args.out}: {error}", file=sys.stderr)
        return 1
    print(_table(metrics))
    print(f"wrote {args.out}")
    return 0


def main(argv: Optional[List[str]] = None) -> int:
    tokens = sys.argv[1:] if argv is None else list(argv)
    parser, commands = _parser()
    at = next((i for i, token in enumerate(tokens) if token in commands), len(tokens))
    parser.check_options(tokens[:at])
    if at < len(tokens):
        commands[tokens[at]].check_options(tokens[at + 1:])
    args = parser.parse_args(tokens)
    if args.command == "settings":
        print(settings_page.markdown(), end="")
        return 0
    return _sweep(args) if args.command == "sweep" else _run(args)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
