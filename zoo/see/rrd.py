"""The Rerun command-line tool that ships with the SDK: where its binary is, and compacting a
finished recording (``rerun rrd optimize``).

A recording logged a step at a time holds a chunk per entity per step (981 for two FetchReach
episodes); the web viewer ingests a few chunks a frame, so under a software rasteriser it took
minutes to show a recording it shows in seconds once the chunks are merged (88 for the same file,
2.6 MiB down to 1.0 MiB). ``zoo record`` compacts every recording it writes."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from zoo.core.errors import ZooError


def rerun_binary() -> list[str]:
    """The Rerun CLI itself, not ``python -m rerun`` (a wrapper that would run it as a grandchild,
    out of reach of a parent-death signal)."""
    import rerun_cli

    binary = Path(rerun_cli.__file__).with_name("rerun")
    return [str(binary)] if binary.is_file() else [sys.executable, "-m", "rerun"]


def compact(path: Path) -> None:
    """Rewrite the ``.rrd`` at ``path`` with its chunks merged; the file is replaced only once the
    compacted one is complete."""
    out = path.with_name(f"{path.name}.compacting")
    done = subprocess.run([*rerun_binary(), "rrd", "optimize", str(path), "-o", str(out)],
                          capture_output=True, text=True, check=False)
    if done.returncode != 0 or not out.is_file():
        out.unlink(missing_ok=True)
        last = (done.stderr.strip().splitlines() or ["no output"])[-1]
        raise ZooError(f"rerun rrd optimize could not compact {path.name}: {last}")
    os.replace(out, path)
