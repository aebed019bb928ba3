"""What every benchmark shares: where results go and how they are written."""

from __future__ import annotations

import csv
import os
import sys
from pathlib import Path

# BENCH_RESULTS redirects the output (the tests' tiny runs write to a temporary folder)
RESULTS = Path(os.environ.get("BENCH_RESULTS") or Path(__file__).resolve().parent / "results")


def write_csv(name: str, rows: list[dict]) -> Path:
    """Write ``rows`` to ``benchmarks/results/<name>`` (header from the first row)."""
    path = RESULTS / name
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print(f"wrote {path}", file=sys.stderr)
    return path
