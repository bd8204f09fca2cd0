"""The README and the pages under docs/ run: every fenced python and sh block
is executed (in a copy of the source tree, with a temporary HOME), and the
printed output and metrics they quote are compared with a fresh run.

A block may be preceded by one HTML comment that says how it is run:
  <!-- not run by tests: REASON -->   (e.g. the set-up, which .ci/run runs)
  <!-- needs: PATH-OR-COMMAND -->     skipped with a message where it is missing
                                      (python:MODULE: a module Python cannot import)
  <!-- long tier: PATH-OR-COMMAND --> the same, in the long tier (it builds C++, or
                                      needs an extra that .ci/run installs for it)
  <!-- output of: COMMAND -->         a plain block, compared with COMMAND's output
  <!-- same as: FILE -->               a block quoting the repository's FILE (toml: its data)
"""

import importlib.util
import json
import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys

import pytest

from cmake_tools import build_env

ROOT = pathlib.Path(__file__).resolve().parents[1]
DOCUMENTS = [ROOT / "README.md", ROOT / "CHANGELOG.md", *sorted((ROOT / "docs").glob("*.md"))]
KEYS = (None, "not run by tests", "needs", "long tier", "output of", "same as")
FENCE = re.compile(r"(?:<!-- (?P<key>[a-z ]+): (?P<value>.*?) -->\n)?^```(?P<lang>\w*)\n(?P<code>.*?)^```$",
                   re.M | re.S)
SOURCE_IGNORE = shutil.ignore_patterns(".git", "build", "out", "__pycache__", "*.egg-info", ".venv", "site",
                                       "*.so")


def blocks():
    found = []
    for document in DOCUMENTS:
        text = document.read_text()
        for match in FENCE.finditer(text):
            line = text.count("\n", 0, match.start("lang")) + 1
            found.append(dict(where=f"{document.relative_to(ROOT)}:{line}", lang=match["lang"],
                              code=match["code"], key=match["key"], value=match["value"]))
    return found


def _param(block):
    marks = [pytest.mark.long] if block["key"] == "long tier" else []
    return pytest.param(block, id=f"{block['where']}-{block['lang']}", marks=marks)


RUNNABLE = [_param(b) for b in blocks() if b["lang"] in ("python", "sh")]


def test_every_block_is_accounted_for():
    """A block is run, explicitly not run (with a reason), or an output that is compared."""
    for block in blocks():
        assert block["key"] in KEYS, block
        if block["lang"] not in ("python", "sh"):
            assert block["key"] == ("output of" if block["lang"] == "" else "same as"), \
                f"{block['where']}: a block that is not run must be an output or a repository file"


def _available(need: str) -> bool:
    if need.startswith("python:"):
        return importlib.util.find_spec(need.removeprefix("python:")) is not None
    return bool(pathlib.Path(need).exists() if need.startswith("/") else shutil.which(need))


@pytest.fixture(scope="module")
def source_copy(tmp_path_factory):
    """The tracked sources, so that blocks that build (cmake -S .) never write into the checkout."""
    copy = tmp_path_factory.mktemp("readme") / "anmpc"
    shutil.copytree(ROOT, copy, ignore=SOURCE_IGNORE)
    return copy


@pytest.mark.parametrize("block", RUNNABLE)
def test_block_runs(block, source_copy, tmp_path, progress):
    if block["key"] == "not run by tests":
        pytest.skip(block["value"])
    if block["key"] in ("needs", "long tier"):
        need = block["value"]
        if not _available(need):
            pytest.skip(f"needs {need}")
    home = tmp_path / "home"
    home.mkdir()
    env = dict(build_env(), HOME=str(home), MPLBACKEND="Agg", ANMPC_FUZZ_SECONDS="20")
    if block["lang"] == "python":
        command = [sys.executable, "-c", block["code"]]
    else:
        command = ["bash", "-euo", "pipefail", "-c", block["code"]]
    if block["key"] == "long tier":
        progress(f"{block['where']}: running its {block['lang']} block")
    done = subprocess.run(command, cwd=source_copy, env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, f"{block['where']}\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"


OUTPUTS = [b for b in blocks() if b["key"] == "output of"]


@pytest.mark.parametrize("block", OUTPUTS, ids=[b["where"] for b in OUTPUTS])
def test_printed_output_and_metrics_are_a_fresh_runs(block, source_copy):
    """The numbers the README and the committed metrics.json quote, from a fresh run."""
    args = shlex.split(block["value"])
    assert args[:2] == ["anmpc", "run"]
    done = subprocess.run([sys.executable, "-m", "anmpc", *args[1:]], cwd=source_copy,
                          capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"))
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == block["code"].strip()
    out = args[args.index("--out") + 1]
    fresh = flatten(json.loads((source_copy / out / "metrics.json").read_text()))
    quoted = flatten(json.loads((ROOT / out / "metrics.json").read_text()))
    assert fresh.keys() == quoted.keys()
    for key, value in quoted.items():
        assert fresh[key] == (pytest.approx(value, rel=1e-9, abs=1e-15) if isinstance(value, float) else value), key


def test_quoted_files_are_the_repositorys():
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover
        import tomli as tomllib
    for block in (b for b in blocks() if b["key"] == "same as"):
        original = (ROOT / block["value"]).read_text()
        if block["lang"] == "toml":  # quoted without the file's comments
            assert tomllib.loads(block["code"]) == tomllib.loads(original), block["where"]
        else:
            assert block["code"] == original, block["where"]


def flatten(value, prefix=""):
    """{"a": {"b": [1, 2]}} -> {"a.b.0": 1, "a.b.1": 2}"""
    if isinstance(value, dict):
        items = value.items()
    elif isinstance(value, list):
        items = enumerate(value)
    else:
        return {prefix: value}
    flat = {}
    for key, item in items:
        flat.update(flatten(item, f"{prefix}.{key}" if prefix else str(key)))
    return flat


def test_site_builds_with_warnings_as_errors(tmp_path):
    """The MkDocs site (mkdocs.yml): every page, link, image and API entry resolves."""
    pytest.importorskip("mkdocs")
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "site")],
                          cwd=ROOT, capture_output=True, text=True, env=dict(os.environ, NO_MKDOCS_2_WARNING="1"))
    assert done.returncode == 0, done.stderr[-4000:]
    api = (tmp_path / "site" / "api" / "index.html").read_text()
    for name in ("ControllerConfig", "ArmParams", "simulate", "momentum_chain", "from_physical", "PlantEffects",
                 "tilted", "configure"):
        assert name in api, name
