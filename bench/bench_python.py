"""Python-side timings: anmpc.simulate of the 30 s paper scenario (the paper
chain with the chosen mode filter, and the momentum chain), Controller.step
called from Python on a replayed healthy closed loop (its calls counted by
mode), and the numpy baseline loop of the same scenario.

    python bench/bench_python.py [--repeats 7] [--skip-numpy] [--mode-method exact|grid]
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


def controller_step_replay(mode_method, duration=20.0):
    """Controller.step from Python on the inputs of a healthy closed loop (the
    paper scenario without its fault), replayed: the replay must reproduce the
    run's torques bit for bit, and every timed call is counted by its mode."""
    config = anmpc.ControllerConfig(mode_method=mode_method)
    scenario = anmpc.scenarios.paper(duration=duration, fault_time=None, controller=config)
    run = anmpc.simulate(scenario)
    ahead = scenario.desired.sample(run.t + scenario.controller.horizon * scenario.dt)
    report = {}
    for form, convert in (("numpy", lambda a: a), ("list", lambda a: a.tolist())):
        inputs = list(zip(run.t.tolist(), convert(run.theta_measured), convert(run.theta_des), convert(ahead)))
        controller = anmpc.Controller(scenario.controller)
        step = controller.step
        torques = []
        start = time.perf_counter()
        for t, theta, des, des_ahead in inputs:
            torques.append(step(t, theta, des, des_ahead))
        elapsed = time.perf_counter() - start
        if not np.array_equal(np.array(torques), run.tau):
            raise SystemExit("the replay did not reproduce the run's torques")
        report[f"controller_step_from_python_us_{form}"] = elapsed / len(inputs) * 1e6
    # The modes of the timed calls: an untimed replay reads them call by call.
    controller = anmpc.Controller(scenario.controller)
    replayed_modes = []
    for t, theta, des, des_ahead in inputs:
        controller.step(t, theta, des, des_ahead)
        replayed_modes.append(int(controller.mode))
    modes = np.bincount(replayed_modes, minlength=len(anmpc.Mode))
    for mode in anmpc.Mode:
        report[f"controller_step_calls_in_{mode.name}"] = int(modes[mode])
    return report


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--skip-numpy", action="store_true")
    parser.add_argument("--mode-method", choices=anmpc.config._CHOICES["mode_method"],
                        default=anmpc.ControllerConfig().mode_method,
                        help="the paper chain's mode filter, in simulate and in the replayed Controller.step calls")
    args = parser.parse_args()
    method = args.mode_method
    report = {}
    for stride in (1, 7):
        scenario = anmpc.scenarios.paper(controller=anmpc.ControllerConfig(mode_method=method, mode_stride=stride))
        report[f"simulate_paper_s_{method}_stride{stride}"] = median_time(lambda: anmpc.simulate(scenario),
                                                                         args.repeats)
    scenario = anmpc.scenarios.paper(controller=anmpc.ControllerConfig.momentum_chain())
    report["simulate_paper_s_momentum_chain"] = median_time(lambda: anmpc.simulate(scenario), args.repeats)

    report.update(controller_step_replay(args.mode_method))

    if not args.skip_numpy:
        start = time.perf_counter()
        theta = numpy_baseline.run()
        report["numpy_baseline_s"] = time.perf_counter() - start
        ours = anmpc.simulate(anmpc.scenarios.paper())
        report["numpy_baseline_max_theta_difference_before_25s"] = float(
            np.abs(theta[ours.t < 25] - ours.theta[ours.t < 25]).max())
        # The baseline computes the default chain: its speedup is against that filter.
        for stride in (1, 7) if method == anmpc.ControllerConfig().mode_method else ():
            report[f"speedup_stride{stride}"] = report["numpy_baseline_s"] / report[f"simulate_paper_s_{method}_stride{stride}"]
    for key, value in report.items():
        print(f"{key:50s} {value:.6g}")
    print(json.dumps(report))


if __name__ == "__main__":
    main()
