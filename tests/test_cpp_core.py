"""Build the C++ core on its own (no Python) and run its test executables with
ctest: the no-allocation check and the bad-input contract, in Release and
under AddressSanitizer + UndefinedBehaviorSanitizer."""

import os
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]


def cmake_prefix():
    import cmeel
    return os.path.join(os.path.dirname(cmeel.__path__[0]), "cmeel.prefix")


@pytest.mark.parametrize("preset", ["release", "debug-sanitize"])
def test_cpp_tests_pass(preset, tmp_path):
    cmake = shutil.which("cmake")
    if cmake is None:
        pytest.skip("cmake not installed")
    build = tmp_path / preset
    env = dict(os.environ, CMAKE_BUILD_PARALLEL_LEVEL="2")
    configure = [cmake, "--preset", preset, "-B", str(build), "-G", "Ninja",
                 f"-DCMAKE_PREFIX_PATH={cmake_prefix()}", f"-DPython_EXECUTABLE={sys.executable}"]
    subprocess.run(configure, cwd=ROOT, check=True, env=env, capture_output=True)
    subprocess.run([cmake, "--build", str(build)], cwd=ROOT, check=True, env=env, capture_output=True)
    run = subprocess.run(["ctest", "--test-dir", str(build), "--output-on-failure"],
                         cwd=ROOT, env=env, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
