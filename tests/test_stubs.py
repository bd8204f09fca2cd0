"""The checked-in python/anmpc/_core.pyi is what pybind11-stubgen makes of the built module."""

import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]


def test_stubs_are_current(tmp_path):
    pytest.importorskip("pybind11_stubgen")
    subprocess.run([sys.executable, "-m", "pybind11_stubgen", "anmpc._core", "-o", str(tmp_path)],
                   check=True, capture_output=True, cwd=tmp_path)
    generated = (tmp_path / "anmpc" / "_core.pyi").read_text()
    assert generated == (ROOT / "python" / "anmpc" / "_core.pyi").read_text(), (
        "stubs are stale: python -m pybind11_stubgen anmpc._core -o python")
