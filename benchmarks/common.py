"""What every benchmark shares: where results go and how they are written."""

from __future__ import annotations

import os
import sys
from pathlib import Path

from zoo import runs

# BENCH_RESULTS redirects the output (the tests' tiny runs write to a temporary folder)
RESULTS = Path(os.environ.get("BENCH_RESULTS") or Path(__file__).resolve().parent / "results")


def write_csv(name: str, rows: list[dict]) -> Path:
    """Write ``rows`` to ``benchmarks/results/<name>`` (header from the first row)."""
    path = RESULTS / name
    path.parent.mkdir(parents=True, exist_ok=True)
    runs.write_csv(path, rows)  # atomically: a killed benchmark leaves the previous results
    print(f"wrote {path}", file=sys.stderr)
    return path
