"""CMake as the C++ tests find it: the venv's cmake/ctest first, cmeel-eigen's prefix."""

import importlib.util
import os
import shutil
import sys

import pytest

VENV_BIN = os.path.dirname(sys.executable)


def cmake_prefix():
    # Located without importing cmeel, whose import leaves a temporary directory behind.
    spec = importlib.util.find_spec("cmeel")
    return os.path.join(os.path.dirname(spec.submodule_search_locations[0]), "cmeel.prefix")


def tool(name):
    """The path of cmake or ctest, preferring the venv's; skips the test without it."""
    found = shutil.which(name, path=VENV_BIN) or shutil.which(name)
    if found is None:
        pytest.skip(f"{name} not installed")
    return found


def build_env():
    return dict(os.environ, CMAKE_BUILD_PARALLEL_LEVEL="2", PATH=VENV_BIN + os.pathsep + os.environ.get("PATH", ""))
