"""What indexed joint reads (``tasks._joint_reads``) save: simulator steps/s of the Fetch and
Shadow-hand tasks with random actions, each env timed with its joints read through addresses found
once and through Gymnasium-Robotics' own by-name reads, in alternating rounds so that a busy machine
slows both alike. Writes ``benchmarks/results/joint_reads.csv``; ``make bench`` runs it.
"""

from __future__ import annotations

import argparse
import statistics
import warnings

import numpy as np

import tasks
from benchmarks.common import steps_per_s, write_csv
from tasks._joint_reads import _IndexedUtils

TASKS = ("fetch-push", "fetch-pick-place", "hand-reach", "hand-manipulate")


def measure(task: str, rounds: int, seconds: float) -> dict:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = tasks.get(task).make()
    base = env.unwrapped
    indexed = base._utils
    assert isinstance(indexed, _IndexedUtils), f"{task}: its joint reads are not indexed"
    env.reset(seed=0)
    env.action_space.seed(0)
    rates: dict[str, list[float]] = {"indexed": [], "by_name": []}
    for _ in range(rounds):
        for kind, utils in (("indexed", indexed), ("by_name", indexed.utils)):
            base._utils = utils
            rates[kind].append(steps_per_s(env, seconds))
    env.close()
    fast, slow = (statistics.median(rates[k]) for k in ("indexed", "by_name"))
    return {"task": task, "indexed_steps_per_s": round(fast, 1), "by_name_steps_per_s": round(slow, 1),
            "speedup": round(fast / slow, 3), "rounds": rounds,
            "spread_pct": round(100 * float(np.ptp(rates["indexed"])) / fast, 1)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", nargs="+", default=list(TASKS), choices=TASKS)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=2.0, help="per timing")
    args = parser.parse_args()
    rows = []
    for task in args.tasks:
        rows.append(measure(task, args.rounds, args.seconds))
        print(rows[-1], flush=True)
    write_csv("joint_reads.csv", rows)


if __name__ == "__main__":
    main()
