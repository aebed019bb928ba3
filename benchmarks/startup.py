"""CLI start-up: wall seconds of ``zoo --help`` and ``zoo tasks`` (with an empty task-spaces
cache, which builds every env, and with a warm one), each the median of ``--repeats`` fresh
processes. Writes ``benchmarks/results/startup.csv``."""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from benchmarks.common import write_csv

ZOO = [sys.executable, "-m", "zoo.cli"]


def timed(args: list[str], env: dict[str, str]) -> float:
    start = time.perf_counter()
    subprocess.run([*ZOO, *args], env=env, capture_output=True, check=True)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "XDG_CACHE_HOME": cache}
        cases = {"zoo --help": (["--help"], False), "zoo tasks (cold cache)": (["tasks"], True),
                 "zoo tasks (warm cache)": (["tasks"], False)}
        for name, (cli, cold) in cases.items():
            times = []
            for _ in range(args.repeats):
                if cold:  # an empty cache: every env is built for its spaces
                    for cached in Path(cache, "robot-zoo").glob("task-spaces-*.json"):
                        cached.unlink()
                times.append(timed(cli, env))
            rows.append({"command": name, "median_s": round(statistics.median(times), 3),
                         "min_s": round(min(times), 3), "max_s": round(max(times), 3), "repeats": args.repeats})
            print(rows[-1], flush=True)
    write_csv("startup.csv", rows)


if __name__ == "__main__":
    main()
