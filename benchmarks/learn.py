"""Validation records of shipped configs: train one config on several seeds, evaluate every final
model afresh, and write what a user needs to trust it.

``make bench-learn TASK=cartpole ALGO=ppo [SEEDS=3] [STEPS=N]`` writes, under
``hyperparams/records/`` (``RECORDS_DIR`` redirects it):

- ``<task>.<algo>.yml``: the command, seeds, budget in steps (and whether it is the config's full
  budget) and wall-clock, the final true return and success rate per seed with their mean and
  spread over seeds, the machine and package versions, and the resolved config with its hash
  (a record whose hash no longer matches the shipped config is stale, and the tests say so);
- ``<task>.<algo>.csv``: the learning curves, one row per evaluation and seed;
- ``<task>.<algo>.png``: the curves, mean over seeds with the min–max band.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import io
import json
import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np

import tasks
from zoo import config, runs
from zoo.errors import KNOWN_ERRORS
from zoo.evaluate import evaluate_run
from zoo.train import train

ROOT = Path(__file__).resolve().parent.parent
RECORDS = Path(os.environ.get("RECORDS_DIR") or ROOT / "hyperparams" / "records")
EVAL_SEED = 100_000  # fresh episodes: none of training's or its periodic evaluations' seeds


def config_hash(task: str, algo: str) -> tuple[dict, str]:
    """The shipped config as data, and a hash of it that changes when any setting does."""
    data = runs.resolved(config.load(task, algo))
    return data, hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()[:16]


def spread(values: list[float]) -> dict:
    return {"mean": round(statistics.fmean(values), 4), "std": round(float(np.std(values)), 4),
            "min": round(min(values), 4), "max": round(max(values), 4),
            "per_seed": [round(v, 4) for v in values]}


def plot(curves: list[dict], path: Path, title: str, metric: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps = sorted({int(r["timesteps"]) for r in curves})
    by_step = [[float(r[metric]) for r in curves if int(r["timesteps"]) == s and r[metric] != ""] for s in steps]
    keep = [(s, v) for s, v in zip(steps, by_step) if v]
    fig, ax = plt.subplots(figsize=(6, 3.5))
    xs = [s for s, _ in keep]
    ax.plot(xs, [np.mean(v) for _, v in keep], marker="o")
    ax.fill_between(xs, [min(v) for _, v in keep], [max(v) for _, v in keep], alpha=0.25)
    ax.set(xlabel="environment steps", ylabel=metric.replace("_", " "), title=title)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    with runs.atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("task")
    parser.add_argument("algo", nargs="?", help="default: the task's default algorithm")
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--steps", type=int, help="budget (default: the config's n_timesteps)")
    parser.add_argument("--episodes", type=int, default=20, help="fresh evaluation episodes per seed")
    parser.add_argument("--runs-dir", type=Path, default=ROOT / "runs" / "bench-learn")
    args = parser.parse_args()
    task = tasks.get(args.task)
    args.algo = args.algo or task.default_algo
    data, digest = config_hash(task.name, args.algo)
    budget = args.steps or data["n_timesteps"]
    walls, returns, successes, curves = [], [], [], []
    for seed in range(args.seeds):
        start = time.perf_counter()
        result = train(task.name, args.algo, steps=budget, seed=seed, runs_dir=args.runs_dir, quiet=True)
        walls.append(time.perf_counter() - start)
        fresh = evaluate_run(result.run, args.episodes, seed=EVAL_SEED + seed)
        returns.append(fresh.mean)
        if fresh.successes:
            successes.append(fresh.success_rate)
        with (result.run / runs.EVALUATIONS).open() as fh:
            curves += [{"seed": seed, **row} for row in csv.DictReader(fh)]
        print(f"seed {seed}: {fresh.line()} ({walls[-1]:.0f} s)", flush=True)
    command = f"make bench-learn TASK={task.name} ALGO={args.algo} SEEDS={args.seeds}"
    record = {
        "task": task.name, "algo": args.algo, "command": command + (f" STEPS={args.steps}" if args.steps else ""),
        "seeds": list(range(args.seeds)), "budget_steps": budget,
        "full_budget": budget >= data["n_timesteps"],
        "wall_s": spread([round(w, 1) for w in walls]),
        "fresh_evaluation": {"episodes": args.episodes, "seeds": f"{EVAL_SEED} + training seed",
                             "deterministic": True, "return": spread(returns),
                             **({"success_rate": spread(successes)} if successes else {})},
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "python": platform.python_version(),
                    "gpu": "none used" if data.get("device", "auto") != "cuda" else "cuda",
                    "packages": runs.package_versions()},
        "date": time.strftime("%Y-%m-%d"),
        "config_sha": digest, "config": data,
    }
    RECORDS.mkdir(parents=True, exist_ok=True)
    stem = f"{task.name}.{args.algo}"
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=list(curves[0]))
    writer.writeheader()
    writer.writerows(curves)
    runs.write_text(RECORDS / f"{stem}.csv", buf.getvalue())
    metric = "success_rate" if successes else "mean_return"
    plot(curves, RECORDS / f"{stem}.png", f"{task.name} · {args.algo} · seeds 0–{args.seeds - 1}", metric)
    runs.write_yaml(RECORDS / f"{stem}.yml", record)
    print(RECORDS / f"{stem}.yml")


if __name__ == "__main__":
    try:
        main()
    except KNOWN_ERRORS as exc:  # an unknown task, algorithm or config: one line, as the CLI says it
        raise SystemExit(f"bench-learn: error: {exc}") from None
