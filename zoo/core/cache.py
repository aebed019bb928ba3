"""Where the suite keeps what it can rebuild (task spaces, XLA's compiled programs):
``$XDG_CACHE_HOME/robot-zoo``, else ``~/.cache/robot-zoo``. Standard library only: the CLI reads it
before any heavy import."""

from __future__ import annotations

import os
from pathlib import Path


def cache_dir(*parts: str) -> Path:
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache", "robot-zoo", *parts)
