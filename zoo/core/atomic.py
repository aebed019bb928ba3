"""Durable, atomic file writes: a file is the old one or the new one, whole, after a crash or a
power cut, and a full disk is one line that names what was kept."""

from __future__ import annotations

import contextlib
import errno
import os
from collections.abc import Iterator
from pathlib import Path

from zoo.core.errors import DiskFull


@contextlib.contextmanager
def atomic_path(path: Path) -> Iterator[Path]:
    """Yield a temporary sibling of ``path``; on success flush it to disk (fsync), rename it over
    ``path`` and flush the folder's entry, else remove it: after a crash or a power cut ``path`` is
    the old file or the new one, whole. A full disk is a ``DiskFull`` naming the file kept. The
    temporary keeps ``path``'s suffix last, for writers that pick their format by it (imageio)."""
    tmp = path.with_name(f".{path.stem}.tmp{os.getpid()}{path.suffix}")
    try:
        yield tmp
        fsync(tmp)
        os.replace(tmp, path)
        fsync(path.parent)
    except OSError as exc:
        if exc.errno == errno.ENOSPC:
            raise DiskFull(disk_full(path)) from None
        raise
    finally:
        tmp.unlink(missing_ok=True)


def disk_full(path: Path) -> str:
    kept = f"the previous {path.name} is intact" if path.exists() else f"nothing was written to {path}"
    return f"disk full while writing {path}; {kept}: free space, then try again"


def fsync(path: Path) -> None:
    """Flush a file's data, or a folder's entries (the renames in it), to disk; a folder's is
    skipped where the OS cannot open one (Windows)."""
    flags = os.O_RDONLY | (getattr(os, "O_DIRECTORY", 0) if path.is_dir() else 0)
    try:
        fd = os.open(path, flags)
    except (IsADirectoryError, PermissionError):
        return
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
