"""A sweep's rows on disk as they finish, so that an interrupted sweep resumes.

The folder holds `sweep.json` (the sweep's fingerprint: one digest per
scenario, in order, and one of the anmpc build that runs them, so that no
table mixes rows of two builds) and `chunk-*.json` files, each a whole set of finished
rows keyed by their position, written to a temporary name and renamed: a
chunk is whole or absent, however the process ends. A sweep of other
scenarios is refused rather than mixed in.
"""

from __future__ import annotations

import hashlib
import json
import os
import pathlib
import tempfile
from typing import Any, Dict, List, Sequence

from .scenario import Scenario

FINGERPRINT = "sweep.json"


def scenario_digest(scenario: Scenario) -> str:
    """SHA-256 of the scenario as its file holds it (its meta included): two
    scenarios with the same digest give the same row."""
    text = json.dumps(scenario.to_dict(), sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()


def build_digest() -> str:
    """SHA-256 of the package's own files (its Python modules and the
    compiled core): another build may give other rows."""
    sha = hashlib.sha256()
    package = pathlib.Path(__file__).parent
    for path in sorted(package.glob("*.py")) + sorted(package.glob("_core*")):
        sha.update(path.name.encode())
        sha.update(path.read_bytes())
    return sha.hexdigest()


def plain_row(row: Dict[str, Any]) -> Dict[str, Any]:
    """The row as a chunk stores and returns it (numpy scalars become Python
    numbers), so that a resumed table and an uninterrupted one are alike."""
    return json.loads(json.dumps(row, default=_number))


def _number(value):
    if hasattr(value, "item"):
        return value.item()
    raise TypeError(f"sweep rows hold numbers, strings and None, not {type(value).__name__}")


class SweepStore:
    """The folder `path` for the sweep of `scenarios`."""

    def __init__(self, path: pathlib.Path, scenarios: Sequence[Scenario]):
        self.path = pathlib.Path(path)
        self.fingerprint = {"digests": [scenario_digest(s) for s in scenarios], "build": build_digest()}
        self._chunks = 0

    def open(self) -> Dict[int, Dict[str, Any]]:
        """Creates the folder, or checks that it holds this sweep; returns the rows already there.
        Raises ValueError (one line) for a folder of another sweep."""
        self.path.mkdir(parents=True, exist_ok=True)
        fingerprint = self.path / FINGERPRINT
        if fingerprint.exists():
            if json.loads(fingerprint.read_text()) != self.fingerprint:
                raise ValueError(f"{self.path}: holds an interrupted sweep of other arguments (or of another "
                                 "anmpc build); give another --out or delete it")
        else:
            _atomic_text(fingerprint, json.dumps(self.fingerprint))
        done: Dict[int, Dict[str, Any]] = {}
        for chunk in sorted(self.path.glob("chunk-*.json")):
            done.update({int(i): row for i, row in json.loads(chunk.read_text()).items()})
            self._chunks += 1
        return done

    def save(self, rows: Dict[int, Dict[str, Any]]) -> None:
        """Writes `rows` (position -> row) as one more chunk."""
        if rows:
            name = f"chunk-{self._chunks:06d}-{os.getpid()}.json"
            _atomic_text(self.path / name, json.dumps({str(i): row for i, row in rows.items()}))
            self._chunks += 1



def discard(path: pathlib.Path) -> None:
    """Deletes a store's chunks, its fingerprint and then its folder if empty
    (once the finished table is written elsewhere)."""
    path = pathlib.Path(path)
    for chunk in path.glob("chunk-*.json"):
        chunk.unlink()
    (path / FINGERPRINT).unlink(missing_ok=True)
    try:
        path.rmdir()
    except OSError:
        pass


def _atomic_text(path: pathlib.Path, text: str) -> None:
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    try:
        with os.fdopen(handle, "w") as f:
            f.write(text)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def pending(count: int, done: Dict[int, Dict[str, Any]]) -> List[int]:
    """The positions of the runs still to do."""
    return [i for i in range(count) if i not in done]
