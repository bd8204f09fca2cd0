"""How much model error, actuator lag and delay the real-sensor chain's law
tolerates (docs/momentum.md, "The law's margins").

    python bench/law_margins.py --runs 20 --out bench/out/law_margins [--controller '{"law_actuator": "predict"}']

For each initial model (the truth scaled by 1 + s e per parameter, s = (+1,
-1, +1, -1, +1) and its opposite: inertias over and frictions under, then the
reverse), each actuator lag and each whole-period delay, it runs seeds
0..runs-1 of scenarios.random(family="mixed", fault="none") on the ideal arm
with that actuator (the model knows it) at 2^16 counts/rev with
ControllerConfig.momentum_chain() (with --controller's changes), and prints per cell the runs that lost
the path (tracking error over 0.5 rad), those the supervisor stopped for it
(`on_lost_tracking="stop"`: the arm held, not spun) and the median tracking
RMS [rad]. The table lands in OUT/margins.csv as well.
"""

import argparse
import dataclasses
import itertools
import json
import pathlib

import numpy as np

import anmpc
from anmpc import sweeps

SIGNS = np.array([1.0, -1.0, 1.0, -1.0, 1.0])
ERRORS = (0.0, 0.15, 0.3, 0.5)
LAGS = (0.0, 0.001, 0.002, 0.003, 0.005)  # s
DELAYS = (0, 1, 2)  # periods


def _scenario(seed: int, config: anmpc.ControllerConfig, scale: np.ndarray, lag: float,
              delay: int) -> anmpc.Scenario:
    effects = anmpc.PlantEffects(actuator_lag=lag, torque_delay=delay)
    scenario = anmpc.scenarios.random(seed, fault="none", controller=config,
                                      effects=effects, known_actuator=1.0,
                                      sensor=anmpc.Encoder(counts_per_rev=2**16, seed=seed))
    initial = anmpc.ArmParams(*(anmpc.ArmParams.nominal().to_array() * scale))
    meta = dict(scenario.meta, model_scale=" ".join(f"{v:g}" for v in scale))
    return dataclasses.replace(scenario, initial_estimate=initial, meta=meta)


def _models():
    """(label, scale) per initial model, the truth once."""
    yield "truth", np.ones(5)
    for error, sign in itertools.product(ERRORS[1:], (1.0, -1.0)):
        yield f"{'+' if sign > 0 else '-'}{error:g}", 1.0 + sign * error * SIGNS


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--out", type=pathlib.Path, required=True)
    parser.add_argument("--controller", default="{}", help="the preset's fields to change, as JSON")
    args = parser.parse_args()
    config = anmpc.ControllerConfig.momentum_chain(**json.loads(args.controller))
    cells = [(label, scale, lag, delay) for (label, scale), lag, delay in itertools.product(_models(), LAGS, DELAYS)]
    runs = [_scenario(seed, config, scale, lag, delay) for _, scale, lag, delay in cells for seed in range(args.runs)]
    table = sweeps.sweep(runs, progress=False)
    table["model"] = np.repeat([label for label, *_ in cells], args.runs)
    table["lost"] = table["max_error_healthy"] > anmpc.metrics.LOST_PATH
    table["rms"] = table[["rms_error_j1", "rms_error_j2"]].max(axis=1)
    grouped = table.groupby(["model", "effect_actuator_lag", "effect_torque_delay"], sort=False)
    cell = grouped.agg(lost=("lost", "sum"), stopped=("stopped_lost", "sum"), rms=("rms", "median")).reset_index()
    args.out.mkdir(parents=True, exist_ok=True)
    cell.to_csv(args.out / "margins.csv", index=False)
    print(f"| model | " + " | ".join(f"lag {1e3 * lag:g} ms, delay {d}" for lag in LAGS for d in DELAYS) + " |")
    print("|---|" + "---:|" * (len(LAGS) * len(DELAYS)))
    for label, rows in cell.groupby("model", sort=False):
        print(f"| {label} | " + " | ".join(f"{r.lost} / {r.stopped} / {r.rms:.2g}" for r in rows.itertuples()) + " |")


if __name__ == "__main__":
    np.seterr(all="ignore")
    main()
