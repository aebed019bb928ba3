"""The suite's own machinery as a share of training time: periodic evaluation, checkpoints and the
progress bar (periodic Rerun recording is ``record_overhead.py``).

Trains each task with its shipped config for a fixed budget, once bare (no evaluation before the
end, no checkpoint, no bar) and once with one piece of machinery switched on at a stated cadence,
and reports the extra wall time as a percentage of the bare run (after one warm-up run, the
fastest of ``--repeats`` runs each, so first-run costs and noise do not pose as machinery). Writes
``benchmarks/results/machinery.csv``.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import tempfile
import time
from pathlib import Path

from benchmarks.common import write_csv
from zoo.train import train

CASES = {"cartpole": ("ppo", 30_000), "fetch-reach": ("sac", 3_000)}


def pieces(steps: int) -> dict[str, tuple[list[str], bool]]:
    """name -> (overrides, show the progress bar); 'bare' switches everything off."""
    off = [f"eval_freq={10 * steps}", "eval_episodes=1", f"checkpoint_freq={10 * steps}", "checkpoint_minutes=0",
           "stop_when=null"]  # every variant trains the whole budget
    return {
        "bare": (off, False),
        "evaluation (shipped cadence)": ([o for o in off if not o.startswith("eval_")], False),
        "checkpoint every 10% of the run": (
            [o for o in off if not o.startswith("checkpoint_freq")] + [f"checkpoint_freq={steps // 10}"], False),
        "progress bar": (off, True),
    }


def timed(task: str, algo: str, steps: int, overrides: list[str], bar: bool) -> float:
    with tempfile.TemporaryDirectory() as tmp, contextlib.redirect_stderr(io.StringIO()), \
            contextlib.redirect_stdout(io.StringIO()):
        start = time.perf_counter()
        train(task, algo, steps=steps, runs_dir=Path(tmp), quiet=not bar, overrides=overrides)
        return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scale", type=float, default=1.0, help="multiply every budget (a smoke run: 0.05)")
    parser.add_argument("--repeats", type=int, default=2, help="runs per variant; the fastest counts (default 2)")
    parser.add_argument("--tasks", nargs="*", default=list(CASES), choices=list(CASES),
                        help="which tasks to time (default: all)")
    args = parser.parse_args()
    rows = []
    for task in args.tasks:
        algo, steps = CASES[task]
        steps = max(int(steps * args.scale), 200)
        bare = None
        variants = pieces(steps)
        timed(task, algo, steps, *variants["bare"])  # warm-up: first-run import and allocation costs
        for name, (overrides, bar) in variants.items():
            wall = min(timed(task, algo, steps, overrides, bar) for _ in range(args.repeats))
            bare = wall if bare is None else bare
            rows.append({"task": task, "algo": algo, "steps": steps, "machinery": name, "wall_s": round(wall, 2),
                         "overhead_pct": round(100 * (wall - bare) / bare, 1)})
            print(rows[-1], flush=True)
    write_csv("machinery.csv", rows)


if __name__ == "__main__":
    main()
