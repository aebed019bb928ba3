"""The whole default job, as a user waits for it: ``zoo train TASK`` against RL Zoo's
``python -m rl_zoo3.train --algo ALGO --env ENV``, each at its own defaults, whole process.

Each seed runs the pair back to back (the suite, then RL Zoo) on the same machine, so a slower
spell slows both. The suite's run stops where its config says (``stop_when`` where one is shipped,
else its budget); RL Zoo has no early stop and trains its full ``n_timesteps`` with its own
evaluation cadence. The clock runs from the process start to its exit. The suite's run folder
says where its seconds went (``status.yml``, ``zoo.core.timing``: start-up, training, evaluation,
checkpoints, model saves, TensorBoard); ``exit`` is the process's remainder (interpreter start and
shut-down). The suite's fresh ``final:`` evaluation is kept beside it, to show what the early stop
handed over.

Writes ``benchmarks/results/default_job.csv`` (one row per run), ``default_job_summary.csv`` and
``default_job.md`` (the table in README.md). ``python -m benchmarks.default_job --tasks cartpole``.

``--steps N`` gives both systems the same shorter budget (the suite's ``--steps``, RL Zoo's ``-n``)
where a default job is longer than a sitting: half-cheetah's 1M steps are hours for each. Its rows
say the budget. Past their random warm-up steps both spend each step alike (one env step, one
update), so the ratio at N steps tells the full job's but for the share start-up has in each; it is
a shorter job, not the default one, and the table says so.
"""

from __future__ import annotations

import argparse
import csv
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

from benchmarks.common import RESULTS, write_csv
from benchmarks.versus import CASES, ROOT, ensure_rlzoo, machine, rlzoo_command
from zoo.cli import positive_int
from zoo.core.timing import PHASES

# half-cheetah's default job is 1M steps for both systems: hours each on a small CPU
TASKS = ("cartpole", "fetch-reach", "half-cheetah")
DEFAULT = "default"  # the budget of a row run at each system's own n_timesteps
FINAL = re.compile(r"final: return (-?[\d.]+) ± [\d.]+ over \d+ episodes(?:, success ([\d.]+))?")


def command(system: str, task: str, seed: int, tmp: Path, steps: int | None = None) -> list[str]:
    if system == "suite":
        budget = ["--steps", str(steps)] if steps else []
        return [sys.executable, "-m", "zoo.cli", "train", task, "--seed", str(seed), "--runs-dir", str(tmp), *budget]
    return rlzoo_command(CASES[task].algo, CASES[task], seed, tmp) + (["-n", str(steps)] if steps else [])


def run(system: str, task: str, seed: int, steps: int | None = None) -> dict:
    """One whole process, timed; the suite's phases read from its run folder."""
    with tempfile.TemporaryDirectory() as tmp:
        env = {**os.environ, "PYTHONUNBUFFERED": "1", "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
        start = time.monotonic()
        out = subprocess.run(command(system, task, seed, Path(tmp), steps), cwd=ROOT, env=env, capture_output=True,
                             text=True, check=False)
        seconds = time.monotonic() - start
        if out.returncode != 0:
            raise SystemExit(f"{system} on {task} (seed {seed}) failed: "
                             f"{(out.stderr.strip().splitlines() or ['no output'])[-1]}")
        row = {"task": task, "budget": steps or DEFAULT, "system": system, "algo": CASES[task].algo, "seed": seed,
               "seconds": round(seconds, 1)}
        if system == "suite":
            status = yaml.safe_load(next(Path(tmp).glob("*/*/*/status.yml")).read_text())
            spent = status.get("seconds", {})
            row.update(steps=status["steps"], solved=status.get("solved", ""),
                       **{p: spent.get(p, 0.0) for p in PHASES},
                       exit=round(seconds - spent.get("total", seconds), 2))
            final = FINAL.search(out.stdout + out.stderr)
            if final:
                row.update(final_return=float(final.group(1)),
                           final_success=float(final.group(2)) if final.group(2) else "")
        return row


def summarise(rows: list[dict]) -> list[dict]:
    """Per task and budget: each system's median seconds and range, and the suite's median over RL Zoo's."""
    groups: dict[tuple, dict[str, list[dict]]] = {}
    for r in rows:  # rows of CSVs written before --steps existed carry no budget: their own defaults
        groups.setdefault((r["task"], r.get("budget", DEFAULT)), {"suite": [], "rlzoo": []})[r["system"]].append(r)
    out = []
    for (task, budget), mine in groups.items():
        medians = {s: statistics.median(r["seconds"] for r in v) for s, v in mine.items() if v}
        suite = mine["suite"]
        row = {"task": task, "budget": budget, "seeds": len(suite), **{f"{s}_median_s": m for s, m in medians.items()},
               **{f"{s}_range_s": f"{min(r['seconds'] for r in v):.1f}-{max(r['seconds'] for r in v):.1f}"
                  for s, v in mine.items() if v},
               "ratio": round(medians["suite"] / medians["rlzoo"], 2) if len(medians) == 2 else ""}
        if suite:
            row.update({p: round(statistics.median(float(r[p]) for r in suite), 2) for p in (*PHASES, "exit")})
            steps = [int(r["steps"]) for r in suite]
            row["suite_steps"] = f"{min(steps):,d}" + (f"-{max(steps):,d}" if max(steps) != min(steps) else "")
        out.append(row)
    return out


def markdown(summary: list[dict], machine: str) -> str:
    lines = [f"Measured on {machine}.", "",
             ("| task | seeds | `zoo train TASK` s (median, range) | RL Zoo s (median, range) | suite / RL Zoo | "
              "suite's steps | suite's median s: start-up, training, evaluation, saves + checkpoints, TensorBoard, exit |"),
             "|---|---:|---:|---:|---:|---:|---|"]
    for r in summary:
        parts = ", ".join(f"{r[p]:.1f}" for p in ("start_up", "training", "evaluation"))
        parts += f", {r['model_saves'] + r['checkpoints']:.1f}, {r['tensorboard']:.1f}, {r['exit']:.1f}"
        name = r["task"] if r["budget"] == DEFAULT else f"{r['task']} ({int(r['budget']):,d} steps each)"
        lines.append(f"| {name} | {r['seeds']} | {r.get('suite_median_s', 0):.1f} ({r.get('suite_range_s', '')}) | "
                     f"{r.get('rlzoo_median_s', 0):.1f} ({r.get('rlzoo_range_s', '')}) | {r['ratio']} | "
                     f"{r.get('suite_steps', '')} | {parts} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", nargs="*", default=["cartpole", "fetch-reach"], choices=TASKS)
    parser.add_argument("--seeds", type=int, default=3, help="how many seeds (default 3)")
    parser.add_argument("--systems", nargs="*", default=["suite", "rlzoo"], choices=["suite", "rlzoo"])
    parser.add_argument("--first-seed", type=int, default=0, help="seeds FIRST..FIRST+N-1 (default 0)")
    parser.add_argument("--steps", type=positive_int, help="the same shorter budget for both systems (default: their own)")
    parser.add_argument("--combine", nargs="*", metavar="CSV", help="run nothing: merge earlier default_job CSVs")
    args = parser.parse_args()
    if args.combine:
        _write([_typed(r) for path in args.combine for r in csv.DictReader(Path(path).read_text().splitlines())])
        return
    if "rlzoo" in args.systems:
        ensure_rlzoo()
    rows: list[dict] = []
    for task in args.tasks:
        for seed in range(args.first_seed, args.first_seed + args.seeds):
            for system in args.systems:
                rows.append(run(system, task, seed, args.steps))
                print(rows[-1], flush=True)
    _write(rows)


def _typed(row: dict) -> dict:
    """A row read back from CSV, numbers as numbers; a row from before ``--steps`` ran at the defaults."""
    typed = {k: (float(v) if k in ("seconds", "exit", *PHASES) else int(v) if k in ("seed", "steps") else v)
             for k, v in row.items() if v != "" or k in ("solved", "final_success")}
    budget = typed.get("budget", DEFAULT)
    return {**typed, "budget": budget if budget == DEFAULT else int(budget)}


def _write(rows: list[dict]) -> None:
    write_csv("default_job.csv", rows)
    summary = summarise(rows)
    write_csv("default_job_summary.csv", summary)
    (RESULTS / "default_job.md").write_text(markdown(summary, machine()))
    print(markdown(summary, machine()))


if __name__ == "__main__":
    main()
