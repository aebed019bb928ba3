"""Figures on a headless machine: matplotlib's pyplot on the Agg backend (no display needed), and
PNGs written atomically, so a reader never sees half a file and an error leaves the old one."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from zoo.core.atomic import atomic_path


def pyplot() -> Any:
    """``matplotlib.pyplot``, imported (only by the commands that draw) on the Agg backend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_png(fig: Any, path: Path, dpi: int = 100, **savefig: Any) -> Path:
    """Write ``fig`` to ``path`` as a PNG through a temporary file, then close it."""
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=dpi, **savefig)
    pyplot().close(fig)
    return path
