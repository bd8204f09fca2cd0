"""Optional dependencies, imported only where they are used. A missing one is
a `MissingExtra` (an ImportError) whose message is one line naming the extra
that installs it; the command line prints that line and exits 2."""

from __future__ import annotations

import importlib
from types import ModuleType


class MissingExtra(ImportError):
    """An optional dependency is not installed."""


def require(module: str, extra: str, purpose: str) -> ModuleType:
    """Import `module`, or raise MissingExtra saying that `purpose` needs the
    `extra` extra."""
    try:
        return importlib.import_module(module)
    except ImportError as error:
        raise MissingExtra(f"{purpose} need the '{extra}' extra ({module} is missing): "
                           f"pip install 'anmpc[{extra}]'") from error


def plotting(module: str = "matplotlib") -> ModuleType:
    return require(module, "plot", "figures and animations")


def analysis(module: str) -> ModuleType:
    return require(module, "analysis", "tables (to_pandas, to_xarray)")


def sweeping(module: str) -> ModuleType:
    return require(module, "sweep", "sweeps")
