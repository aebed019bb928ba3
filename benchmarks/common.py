"""What every benchmark shares: where results go and how they are written."""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

from zoo.runs import layout

# BENCH_RESULTS redirects the output (the tests' tiny runs write to a temporary folder)
RESULTS = Path(os.environ.get("BENCH_RESULTS") or Path(__file__).resolve().parent / "results")


def write_csv(name: str, rows: list[dict]) -> Path:
    """Write ``rows`` to ``benchmarks/results/<name>`` (header from the first row)."""
    path = RESULTS / name
    path.parent.mkdir(parents=True, exist_ok=True)
    layout.write_csv(path, rows)  # atomically: a killed benchmark leaves the previous results
    print(f"wrote {path}", file=sys.stderr)
    return path


def steps_per_s(env, seconds: float) -> float:
    """Steps/s of ``env`` (already reset) with random actions for ``seconds``, resetting at episode ends."""
    n, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        _, _, terminated, truncated, _ = env.step(env.action_space.sample())
        n += 1
        if terminated or truncated:
            env.reset()
    return n / (time.perf_counter() - start)
