"""Build the C++ core on its own (no Python) and run its test executables with
ctest: the no-allocation check and the bad-input contract, in Release and
under AddressSanitizer + UndefinedBehaviorSanitizer."""

import importlib.util
import os
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]


def cmake_prefix():
    # Located without importing cmeel, whose import leaves a temporary directory behind.
    spec = importlib.util.find_spec("cmeel")
    return os.path.join(os.path.dirname(spec.submodule_search_locations[0]), "cmeel.prefix")


@pytest.mark.parametrize("preset", ["release", "debug-sanitize"])
def test_cpp_tests_pass(preset, tmp_path):
    here = os.path.dirname(sys.executable)
    cmake = shutil.which("cmake", path=here) or shutil.which("cmake")
    if cmake is None:
        pytest.skip("cmake not installed")
    build = tmp_path / preset
    env = dict(os.environ, CMAKE_BUILD_PARALLEL_LEVEL="2")
    configure = [cmake, "--preset", preset, "-B", str(build), "-G", "Ninja",
                 f"-DCMAKE_PREFIX_PATH={cmake_prefix()}", f"-DPython_EXECUTABLE={sys.executable}"]
    env["PATH"] = here + os.pathsep + env.get("PATH", "")
    for command in (configure, [cmake, "--build", str(build)]):
        done = subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True)
        assert done.returncode == 0, done.stdout[-4000:] + done.stderr[-4000:]
    ctest = shutil.which("ctest", path=here) or shutil.which("ctest")
    run = subprocess.run([ctest, "--test-dir", str(build), "--output-on-failure"],
                         cwd=ROOT, env=env, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
