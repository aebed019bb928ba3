"""Helper processes that end with the process that started them, even when it is SIGKILLed."""

from __future__ import annotations

import ctypes
import os
import signal
import sys

_PR_SET_PDEATHSIG = 1


def die_with(parent: int) -> None:
    """In a child, before it runs (``Popen(preexec_fn=...)``): on Linux, get SIGTERM when ``parent``
    dies, even by SIGKILL, which leaves it no chance to stop its children; exit at once if the parent
    is already gone (it died before this was set)."""
    if sys.platform.startswith("linux"):
        ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)
    if os.getppid() != parent:
        os._exit(1)
