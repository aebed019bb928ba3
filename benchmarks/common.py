"""What every benchmark shares: where results go and how they are written."""

from __future__ import annotations

import os
import re
import sys
import time
from pathlib import Path

from zoo.runs import layout

# BENCH_RESULTS redirects the output (the tests' tiny runs write to a temporary folder)
RESULTS = Path(os.environ.get("BENCH_RESULTS") or Path(__file__).resolve().parent / "results")


def _marked(mark: tuple[str, str]) -> re.Pattern[str]:
    start, end = mark
    return re.compile(re.escape(start) + r"\n(.*?)" + re.escape(end), re.DOTALL)


def marked_block(text: str, mark: tuple[str, str]) -> str | None:
    """What a page holds between its ``mark`` lines (a generated table), or None without them."""
    m = _marked(mark).search(text)
    return m.group(1).rstrip("\n") if m else None


def write_marked_block(path: Path, new: str, mark: tuple[str, str], tool: str) -> None:
    """Replace what ``path`` holds between its ``mark`` lines by ``new``; refuse a page without them."""
    text = path.read_text()
    if marked_block(text, mark) is None:
        raise SystemExit(f"{tool}: error: {path} has no {mark[0]} … {mark[1]} block to replace")
    path.write_text(_marked(mark).sub(lambda _: f"{mark[0]}\n{new}\n{mark[1]}", text, count=1))


def significant(x: float, digits: int = 3) -> float:
    """``x`` to ``digits`` significant figures: a rate or ratio on a slow machine stays non-zero,
    where rounding to fixed decimals wrote 0.0 (a busy host's of_peak of 0.004 read as zero)."""
    return float(f"{x:.{digits}g}")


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
