"""Fuzz Controller::step and config validation for a bounded time with libFuzzer
(clang, built with ASan + UBSan). Skipped where clang is not installed."""

import os
import shutil
import subprocess
import sys

import pytest

from cmake_tools import build_env, cmake_prefix, tool
from test_cpp_core import ROOT

SECONDS = int(os.environ.get("ANMPC_FUZZ_SECONDS", "30"))


def test_fuzz_controller(tmp_path):
    if shutil.which("clang++") is None:
        pytest.skip("needs clang++ (apt-get install clang libclang-rt-14-dev)")
    cmake = tool("cmake")
    build = tmp_path / "fuzz"
    env = build_env()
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
