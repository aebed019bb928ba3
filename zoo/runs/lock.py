"""One writer per run folder: ``zoo train`` and ``zoo train --resume`` hold ``<run>/.lock`` while they
write, so a second resume, or a resume of a run that is still training, is refused in one line.

The lock is filelock's (the maintained cross-platform file-lock library, already a torch
dependency): an OS lock on the file (``fcntl.flock`` on Linux), which the kernel releases when its
process dies, so a crash or SIGKILL leaves no stale lock to clean. ``.lock.owner`` beside it says
which process on which host holds it, for the message.
"""

from __future__ import annotations

import contextlib
import os
import socket
from collections.abc import Iterator
from pathlib import Path

from filelock import FileLock, Timeout

from zoo.core.errors import ZooError

LOCK = ".lock"
OWNER = ".lock.owner"


@contextlib.contextmanager
def writing(run: Path) -> Iterator[None]:
    """Hold the run's lock for the block, or raise ZooError at once if another process holds it."""
    lock = FileLock(run / LOCK)
    try:
        lock.acquire(timeout=0)
    except Timeout:
        owner = run / OWNER
        who = owner.read_text().strip() if owner.is_file() else "another process"
        raise ZooError(f"{run} is being written by {who}: one writer at a time; wait for it to finish or "
                       f"stop it (Ctrl-C saves a checkpoint), then resume") from None
    try:
        (run / OWNER).write_text(f"zoo pid {os.getpid()} on {socket.gethostname()}\n")
        yield
    finally:
        (run / OWNER).unlink(missing_ok=True)
        lock.release()


def held(run: Path) -> bool:
    """Whether a process holds the run's lock now (it is training); asks the OS without waiting, and
    lets go at once."""
    if not (run / LOCK).is_file():
        return False
    lock = FileLock(run / LOCK)
    try:
        lock.acquire(timeout=0)
    except Timeout:
        return True
    lock.release()
    return False
