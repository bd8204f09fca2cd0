"""Sweep speed-up: the same 200 random scenarios run by a serial Python loop
and by anmpc.sweep on Dask's local process scheduler (all cores).

    python bench/bench_sweep.py [--runs 200]

Both produce the same rows (checked here, run times aside); the speed-up is
serial time / sweep time, Dask's process start-up included.
"""

import argparse
import os
import time

import pandas as pd

import anmpc
from anmpc import sweeps


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=200)
    args = parser.parse_args()
    # The ideal sensor: with a real one the paper's chain stops within 0.1 s and
    # a run is mostly the cheap SAFE_STOP step, which would time Dask, not runs.
    runs = [anmpc.scenarios.random(seed) for seed in range(args.runs)]

    start = time.perf_counter()
    serial = pd.DataFrame([sweeps.run_one(s) for s in runs])
    serial_time = time.perf_counter() - start

    start = time.perf_counter()
    parallel = anmpc.sweep(runs, progress=False)
    sweep_time = time.perf_counter() - start

    pd.testing.assert_frame_equal(serial.drop(columns="run_time_s"), parallel.drop(columns="run_time_s"))
    stopped = int((serial["j1_flagged"] | serial["j2_flagged"]).sum())
    print(f"{stopped} of {args.runs} runs were stopped by a flag before their end")
    print(f"{args.runs} runs of 30 s: serial loop {serial_time:.1f} s, anmpc.sweep on {os.cpu_count()} "
          f"cores {sweep_time:.1f} s: {serial_time / sweep_time:.2f}x")


if __name__ == "__main__":
    main()
