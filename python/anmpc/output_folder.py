"""An output folder written whole or not at all: files go into a temporary
folder beside the target, which replaces the target only once every file is
written. A failed or interrupted run leaves the previous folder as it was."""

from __future__ import annotations

import contextlib
import os
import pathlib
import shutil
import tempfile
from typing import Collection, Iterator


def check_target(out: pathlib.Path, ours: Collection[str]) -> None:
    """ValueError (naming --out) unless `out` can be written or replaced:
    a folder that is new, empty or holds only files named in `ours`."""
    if out.exists() and not out.is_dir():
        raise ValueError(f"--out: {out} is a file, not a folder")
    if out.is_dir():
        foreign = sorted(p.name for p in out.iterdir() if p.name not in ours)
        if foreign:
            raise ValueError(f"--out: {out} holds files anmpc did not write ({', '.join(foreign[:3])}); "
                             "give a new folder or an earlier run's")
    parent = out.absolute().parent
    existing = next(p for p in (parent, *parent.parents) if p.exists())
    if not existing.is_dir():
        raise ValueError(f"--out: {existing} is a file, not a folder")
    try:  # the one sure test of writability (permissions, read-only or pseudo file systems)
        os.rmdir(tempfile.mkdtemp(prefix=".anmpc-check.", dir=existing))
    except OSError as error:
        raise ValueError(f"--out: cannot write into {existing} ({error.strerror})") from None


@contextlib.contextmanager
def replaced_folder(out: pathlib.Path) -> Iterator[pathlib.Path]:
    """Yields a temporary folder; on success it becomes `out` (the old `out`,
    if any, is removed), on any exception it is removed and `out` is untouched."""
    out = out.absolute()
    out.parent.mkdir(parents=True, exist_ok=True)
    staging = pathlib.Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(staging, 0o777 & ~umask)  # mkdtemp's 0700 is for temporary folders, not results
    try:
        yield staging
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    if out.exists():
        # rename(2) may replace an empty folder: move the old one aside, then the new one in.
        retired = pathlib.Path(tempfile.mkdtemp(prefix=f".{out.name}.old.", dir=out.parent))
        os.replace(out, retired)
        os.replace(staging, out)
        shutil.rmtree(retired, ignore_errors=True)
    else:
        os.replace(staging, out)
