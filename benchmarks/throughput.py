"""Training throughput per task family with the shipped configs.

Trains each family's representative task for a short budget and writes
``benchmarks/results/throughput.csv``: env steps/s and gradient updates/s of training beside the
raw simulator rate with random actions, so the cost of learning is visible. (Time to solve, against
RL Zoo and plain SB3, is ``versus.py``.) Run with ``make bench``.
"""

from __future__ import annotations

import argparse
import csv
import tempfile
import time
import warnings
from pathlib import Path

import torch

import tasks
from benchmarks.common import RESULTS, steps_per_s, write_csv
from zoo.config import loading
from zoo.train import train

CASES = [  # (task, algo, steps)
    ("cartpole", "ppo", 20_000),
    ("inverted-pendulum", "ppo", 10_000),
    ("half-cheetah", "sac", 3_000),
    ("cartpole-swingup", "sac", 3_000),
    ("fetch-reach", "sac", 3_000),
    ("hand-manipulate", "tqc", 2_000),
    ("adroit-door", "sac", 3_000),
    ("pong", "ppo", 4_096),
]


def raw_rate(task_name: str, seconds: float = 3.0) -> float:
    """Simulator steps/s with random actions (one env, no learning)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = tasks.get(task_name).make()
    env.reset(seed=0)
    rate = steps_per_s(env, seconds)
    env.close()
    return rate


def gradient_steps(task: str, algo: str, n_updates: int) -> int:
    """SB3 counts epochs for PPO; each epoch takes ``n_steps * n_envs / batch_size`` minibatch steps."""
    hp = loading.load(task, algo)
    if algo != "ppo":
        return n_updates
    return n_updates * max((hp.n_steps or 2048) * hp.n_envs // (hp.batch_size or 64), 1)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="*", help="measure only these tasks' throughput (merged into the CSV)")
    args = parser.parse_args()
    rows = []
    for task, algo, steps in CASES:
        if args.only is not None and task not in args.only:
            continue
        threads = torch.get_num_threads()
        with tempfile.TemporaryDirectory() as tmp:
            # learning starts after 200 steps (HER needs whole episodes) and evaluation is pushed past the budget: pure training rate
            start = time.perf_counter()
            result = train(task, algo, steps=steps, runs_dir=Path(tmp), quiet=True,
                           overrides=[f"eval_freq={10 * steps}", "eval_episodes=1"]
                           + (["learning_starts=200"] if algo in ("sac", "tqc") else []))
            wall = time.perf_counter() - start
        row = {"task": task, "family": tasks.get(task).family, "algo": algo,
               "steps": result.steps, "wall_s": round(wall, 1),
               "train_steps_per_s": round(result.steps / wall, 1),
               "updates_per_s": round(gradient_steps(task, algo, result.updates) / wall, 1),
               "raw_env_steps_per_s": round(raw_rate(task)), "torch_threads": torch.get_num_threads()}
        torch.set_num_threads(threads)
        rows.append(row)
        print(row, flush=True)
    if args.only is not None and (RESULTS / "throughput.csv").exists():
        with (RESULTS / "throughput.csv").open() as fh:
            kept = [r for r in csv.DictReader(fh) if r["task"] not in args.only]
        order = [c[0] for c in CASES]
        rows = sorted(kept + rows, key=lambda r: order.index(r["task"]))
    if rows:
        write_csv("throughput.csv", rows)


if __name__ == "__main__":
    main()
