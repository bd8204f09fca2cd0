"""The C++ core as an installed CMake package: configure, build and install it
into a temporary prefix, then build and run a consumer project against it with
find_package(anmpc CONFIG), with cmeel-eigen: the paper loop, the 1 kHz
hosting loop and the 7-joint chain's 1 kHz loop on the Panda. The README's C++ block, which tests/test_docs.py runs, is the
same with the commands written out."""

import pathlib
import re
import subprocess

import pytest

from cmake_tools import build_env, cmake_prefix, tool

ROOT = pathlib.Path(__file__).resolve().parents[1]


def run(command, **kwargs):
    done = subprocess.run(command, capture_output=True, text=True, **kwargs)
    assert done.returncode == 0, " ".join(map(str, command)) + "\n" + done.stdout[-3000:] + done.stderr[-3000:]
    return done


@pytest.mark.long
def test_installed_package_builds_and_runs_a_consumer(tmp_path, progress):
    cmake = tool("cmake")
    env = build_env()
    prefix = tmp_path / "prefix"
    progress("CMake package: build and install the core, then the consumer")
    run([cmake, "-S", ROOT, "-B", tmp_path / "core", "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
         "-DANMPC_BUILD_TESTS=OFF", f"-DCMAKE_INSTALL_PREFIX={prefix}", f"-DCMAKE_PREFIX_PATH={cmake_prefix()}"],
        env=env)
    run([cmake, "--build", tmp_path / "core"], env=env)
    run([cmake, "--install", tmp_path / "core"], env=env)
    assert (prefix / "include" / "anmpc" / "controller.hpp").exists()
    config_dir = next(prefix.glob("lib*/cmake/anmpc"))
    assert (config_dir / "anmpcConfig.cmake").exists() and (config_dir / "anmpcConfigVersion.cmake").exists()

    run([cmake, "-S", ROOT / "cpp" / "examples" / "consumer", "-B", tmp_path / "consumer", "-G", "Ninja",
         f"-DCMAKE_PREFIX_PATH={prefix};{cmake_prefix()}"], env=env)
    run([cmake, "--build", tmp_path / "consumer"], env=env)
    done = run([tmp_path / "consumer" / "paper_loop"])
    assert "mode ANMPC" in done.stdout
    # The 1 kHz hosting loop: 0.3 s through the lifecycle, inactive at the end.
    hosted = run([tmp_path / "consumer" / "hosting_loop", "0.3"])
    assert hosted.stdout.startswith("periods 300, deadlines missed ")
    assert "after deactivate: mode SAFE_STOP, reason inactive, active no" in hosted.stdout
    # The 7-joint chain's 1 kHz loop on the simulated Panda: the payload taken
    # on, the failed actuator (joint 1) flagged as a total fault, and the arm
    # tracked to within 5 mrad before it.
    panda = run([tmp_path / "consumer" / "panda_loop", "8"])
    assert panda.stdout.startswith("periods 8000, deadlines missed ")
    assert "flagged: joint 1 (total" in panda.stdout and " joint 0 " not in panda.stdout
    changes = int(re.search(r"payload changes (\d+)", panda.stdout).group(1))
    worst = float(re.search(r"to the fault (\S+) rad", panda.stdout).group(1))
    assert changes >= 1 and worst < 5e-3


def test_one_version_number():
    import anmpc
    text = (ROOT / "pyproject.toml").read_text()
    assert f'\nversion = "{anmpc.__version__}"' in text
