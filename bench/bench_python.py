"""Python-side timings: anmpc.simulate of the 30 s paper scenario, Controller.step
called from Python, and the numpy baseline loop of the same scenario.

    python bench/bench_python.py [--repeats 7] [--skip-numpy]
"""

import argparse
import json
import pathlib
import statistics
import sys
import time

import numpy as np

import anmpc

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import numpy_baseline  # noqa: E402


def median_time(function, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--skip-numpy", action="store_true")
    args = parser.parse_args()
    report = {}
    for stride in (1, 7):
        scenario = anmpc.scenarios.paper(controller=anmpc.ControllerConfig(mode_stride=stride))
        report[f"simulate_paper_s_stride{stride}"] = median_time(lambda: anmpc.simulate(scenario), args.repeats)

    controller = anmpc.Controller()
    desired = anmpc.CosineTrajectory()
    calls = 100000
    inputs = [(k * 1e-3, desired(k * 1e-3), desired(k * 1e-3 + 0.01)) for k in range(calls)]
    step = controller.step
    start = time.perf_counter()
    for t, des, ahead in inputs:
        step(t, des, des, ahead)
    report["controller_step_from_python_us"] = (time.perf_counter() - start) / calls * 1e6

    if not args.skip_numpy:
        start = time.perf_counter()
        theta = numpy_baseline.run()
        report["numpy_baseline_s"] = time.perf_counter() - start
        ours = anmpc.simulate(anmpc.scenarios.paper())
        report["numpy_baseline_max_theta_difference_before_25s"] = float(
            np.abs(theta[ours.t < 25] - ours.theta[ours.t < 25]).max())
        for stride in (1, 7):
            report[f"speedup_stride{stride}"] = report["numpy_baseline_s"] / report[f"simulate_paper_s_stride{stride}"]
    for key, value in report.items():
        print(f"{key:50s} {value:.6g}")
    print(json.dumps(report))


if __name__ == "__main__":
    main()
