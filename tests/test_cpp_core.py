"""Build the C++ core on its own (no Python) and run its test executables with
ctest: the no-allocation check, the bad-input contract and the core as a
microcontroller build compiles it (no exceptions, static storage), in Release
and under AddressSanitizer + UndefinedBehaviorSanitizer. The last one's
torques must equal simulate's, bit for bit."""

import pathlib
import subprocess
import sys

import numpy as np
import pytest

import anmpc
from cmake_tools import build_env, cmake_prefix, tool

ROOT = pathlib.Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.long


@pytest.mark.parametrize("preset", ["release", "debug-sanitize"])
def test_cpp_tests_pass(preset, tmp_path, progress):
    cmake = tool("cmake")
    build = tmp_path / preset
    env = build_env()
    configure = [cmake, "--preset", preset, "-B", str(build), "-G", "Ninja",
                 f"-DCMAKE_PREFIX_PATH={cmake_prefix()}", f"-DPython_EXECUTABLE={sys.executable}"]
    for step, command in (("configure", configure), ("build (minutes)", [cmake, "--build", str(build)])):
        progress(f"C++ tests, preset {preset}: {step}")
        done = subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True)
        assert done.returncode == 0, done.stdout[-4000:] + done.stderr[-4000:]
    progress(f"C++ tests, preset {preset}: ctest")
    run = subprocess.run([tool("ctest"), "--test-dir", str(build), "--output-on-failure"],
                         cwd=ROOT, env=env, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    if preset == "release":
        printed = subprocess.run([str(build / "test_static_core"), "--torques"], capture_output=True, text=True)
        torques = np.array([line.split() for line in printed.stdout.splitlines()], dtype=float)
        grid = anmpc.ControllerConfig(mode_method="grid")
        np.testing.assert_array_equal(torques, anmpc.simulate(anmpc.scenarios.paper(controller=grid)).tau)
