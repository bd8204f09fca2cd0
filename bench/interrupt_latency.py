"""Time from SIGINT to KeyboardInterrupt in anmpc.simulate, in child processes.

    python bench/interrupt_latency.py [--repeats 5]
"""

import argparse
import signal
import subprocess
import sys
import time

CHILD = """
import time, anmpc
scenario = anmpc.Scenario(duration={duration}, substeps={substeps})
print("start", flush=True)
try:
    anmpc.simulate(scenario)
except KeyboardInterrupt:
    print(time.monotonic(), flush=True)
"""


def latency_ms(substeps: int, duration: float) -> float:
    child = subprocess.Popen([sys.executable, "-c", CHILD.format(duration=duration, substeps=substeps)],
                             stdout=subprocess.PIPE, text=True)
    child.stdout.readline()
    time.sleep(0.6)  # past the log's allocation, into the run
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=60)
    return (float(out) - sent) * 1e3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    for substeps, duration in ((4, 300.0), (10000, 100.0)):
        times = [latency_ms(substeps, duration) for _ in range(args.repeats)]
        print(f"substeps={substeps}: SIGINT -> KeyboardInterrupt {min(times):.1f}-{max(times):.1f} ms "
              f"({args.repeats} runs)")


if __name__ == "__main__":
    main()
