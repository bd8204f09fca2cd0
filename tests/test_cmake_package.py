"""The C++ core as an installed CMake package: configure, build and install it
into a temporary prefix, then build and run a consumer project against it with
find_package(anmpc CONFIG), once with cmeel-eigen and once with a system Eigen."""

import pathlib
import subprocess

import pytest

from cmake_tools import build_env, cmake_prefix, tool

ROOT = pathlib.Path(__file__).resolve().parents[1]
SYSTEM_EIGEN = pathlib.Path("/usr/share/eigen3/cmake/Eigen3Config.cmake")


def run(command, **kwargs):
    done = subprocess.run(command, capture_output=True, text=True, **kwargs)
    assert done.returncode == 0, " ".join(map(str, command)) + "\n" + done.stdout[-3000:] + done.stderr[-3000:]
    return done


@pytest.mark.parametrize("eigen", ["cmeel", "system"])
def test_installed_package_builds_and_runs_a_consumer(eigen, tmp_path):
    cmake = tool("cmake")
    if eigen == "system" and not SYSTEM_EIGEN.exists():
        pytest.skip("no system Eigen (apt-get install libeigen3-dev)")
    env = build_env()
    prefix = tmp_path / "prefix"
    eigen_args = ([f"-DCMAKE_PREFIX_PATH={cmake_prefix()}"] if eigen == "cmeel"
                  else ["-DCMAKE_DISABLE_FIND_PACKAGE_Python=ON"])  # no cmeel lookup: the system's Eigen
    run([cmake, "-S", ROOT, "-B", tmp_path / "core", "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
         "-DANMPC_BUILD_TESTS=OFF", f"-DCMAKE_INSTALL_PREFIX={prefix}", *eigen_args], env=env)
    run([cmake, "--build", tmp_path / "core"], env=env)
    run([cmake, "--install", tmp_path / "core"], env=env)
    assert (prefix / "include" / "anmpc" / "controller.hpp").exists()
    config_dir = next(prefix.glob("lib*/cmake/anmpc"))
    assert (config_dir / "anmpcConfig.cmake").exists() and (config_dir / "anmpcConfigVersion.cmake").exists()

    search = f"{prefix};{cmake_prefix()}" if eigen == "cmeel" else str(prefix)
    run([cmake, "-S", ROOT / "cpp" / "examples" / "consumer", "-B", tmp_path / "consumer", "-G", "Ninja",
         f"-DCMAKE_PREFIX_PATH={search}"], env=env)
    run([cmake, "--build", tmp_path / "consumer"], env=env)
    done = run([tmp_path / "consumer" / "paper_loop"])
    assert "mode ANMPC" in done.stdout


def test_one_version_number():
    import anmpc
    text = (ROOT / "pyproject.toml").read_text()
    assert f'\nversion = "{anmpc.__version__}"' in text
