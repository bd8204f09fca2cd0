"""Fuzz Controller::step and config validation for a bounded time with libFuzzer
(clang, built with ASan + UBSan). Skipped where clang is not installed."""

import os
import shutil
import subprocess
import sys

import pytest

from test_cpp_core import ROOT, cmake_prefix

SECONDS = int(os.environ.get("ANMPC_FUZZ_SECONDS", "30"))


def test_fuzz_controller(tmp_path):
    here = os.path.dirname(sys.executable)
    cmake = shutil.which("cmake", path=here) or shutil.which("cmake")
    if shutil.which("clang++") is None or cmake is None:
        pytest.skip("needs clang++ (apt-get install clang libclang-rt-14-dev) and cmake")
    build = tmp_path / "fuzz"
    env = dict(os.environ, CMAKE_BUILD_PARALLEL_LEVEL="2", PATH=here + os.pathsep + os.environ["PATH"])
    for command in ([cmake, "--preset", "fuzz", "-B", str(build), "-G", "Ninja",
                     f"-DCMAKE_PREFIX_PATH={cmake_prefix()}", f"-DPython_EXECUTABLE={sys.executable}"],
                    [cmake, "--build", str(build)]):
        done = subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True)
        assert done.returncode == 0, done.stdout[-4000:] + done.stderr[-4000:]
    corpus = tmp_path / "corpus"
    corpus.mkdir()
    run = subprocess.run([str(build / "fuzz_controller"), f"-max_total_time={SECONDS}", str(corpus)],
                         cwd=tmp_path, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr[-6000:]
    assert "Done" in run.stderr
