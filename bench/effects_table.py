"""Each of a real arm's effects alone, at the top of its realistic range, on both chains (docs/momentum.md).

    python bench/effects_table.py --runs 200 --out bench/out/effects [--first-seed 0]

For each effect (and none, the reference) it sweeps seeds
first-seed..first-seed+runs-1 of scenarios.random(family="mixed", fault="any")
with the paper chain on exact angles (it false-alarms at once on an encoder)
and the momentum chain at 2^16 counts/rev, writes each sweep's files into
OUT/<effect>_<chain>/ and prints one Markdown table (sweep_table.py's columns).
The tilt's direction is drawn per run; a given PlantEffects carries no
payload's weight, so the tilt rows hold the empty arm's gravity only.
"""

import argparse
import math
import pathlib

import numpy as np

import anmpc
from anmpc import sweeps
from sweep_table import HEADER, RULE, folder_name, row

# The top of scenarios.random's realistic ranges, one effect at a time.
EFFECTS = {
    "none": lambda direction: anmpc.PlantEffects(),
    "Coulomb 0.2 N m": lambda direction: anmpc.PlantEffects(coulomb=(0.2, 0.2)),
    "rotor inertia 0.02 kg m^2": lambda direction: anmpc.PlantEffects(armature=(0.02, 0.02)),
    "tilt 3 deg": lambda direction: anmpc.PlantEffects.tilted(math.radians(3.0), direction),
    "lag 3 ms": lambda direction: anmpc.PlantEffects(actuator_lag=0.003),
    "delay 1 period": lambda direction: anmpc.PlantEffects(torque_delay=1),
    "torque noise 0.02 N m": lambda direction: anmpc.PlantEffects(torque_noise=0.02),
}
CHAINS = {
    "paper, ideal": ({}, {}),
    "momentum, 2^16": (anmpc.config.MOMENTUM_CHAIN, {"counts_per_rev": 2**16}),
}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=200)
    parser.add_argument("--out", type=pathlib.Path, required=True)
    parser.add_argument("--first-seed", type=int, default=0, help="the first scenario seed")
    args = parser.parse_args()
    print(HEADER.replace("| label |", "| effect, chain |"))
    print(RULE)
    seeds = range(args.first_seed, args.first_seed + args.runs)
    for effect, make in EFFECTS.items():
        for chain, (fields, sensor) in CHAINS.items():
            config = anmpc.ControllerConfig(**fields)
            runs = [anmpc.scenarios.random(seed, controller=config, effects=make(_direction(seed)),
                                           sensor=anmpc.Encoder(seed=seed, **sensor))
                    for seed in seeds]
            table = sweeps.sweep(runs, progress=False)
            label = f"{effect}, {chain}"
            sweeps.write(table, args.out / folder_name(label.replace(",", "")))
            print(row(label, table), flush=True)


def _direction(seed: int) -> float:
    """The tilt's direction of run `seed`, uniform (a stream of its own)."""
    return float(np.random.default_rng([seed, 0x7117]).uniform(-np.pi, np.pi))


if __name__ == "__main__":
    main()
