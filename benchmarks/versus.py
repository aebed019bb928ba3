"""Time to solve, side by side: this suite, RL Zoo 2.9 and a plain SB3 script, same machine, same run.

Each system trains as its own process, as a user would start it, with the same evaluation cadence
(every ``eval_freq`` steps, ``episodes`` deterministic episodes on a separate env). The clock runs
from the process start (imports included) to the line that reports the first evaluation at or
above the threshold; then the process group is killed. A run that does not get there within
``max_steps`` or ``max_s`` is reported unsolved, and its time as a lower bound.

- suite: ``zoo train TASK`` with the shipped config (only the evaluation cadence is set);
- RL Zoo: ``python -m rl_zoo3.train`` in its own virtual environment (``make-venv.sh``; it pins
  gymnasium < 1.3), with the config it ships for the env, or the same hyperparameters for the
  current env version in ``benchmarks/rlzoo/*.yml`` where it ships none;
- plain SB3: ``benchmarks/plain_sb3.py``, SB3's default hyperparameters.

Writes ``benchmarks/results/time_to_solve.csv`` (one row per run), ``time_to_solve_summary.csv``
(median and range per task and system, with the ratios) and ``time_to_solve.md`` (the table in
README.md). ``make bench-versus``; ``--tasks``, ``--seeds``, ``--systems`` narrow it.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import re
import selectors
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from benchmarks.common import RESULTS, write_csv

ROOT = Path(__file__).resolve().parent.parent
# RL Zoo's own virtual environment, built on first use and kept in the user's cache (XDG_CACHE_HOME,
# or ZOO_BENCH_VENVS), so that every clone on a machine, CI's fresh ones too, builds it once
VENVS = Path(os.environ.get("ZOO_BENCH_VENVS") or
             Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "robot-zoo" / "venvs")
RLZOO_VENV = VENVS / "rlzoo-2.9.0"
SYSTEMS = ("suite", "rlzoo", "plain")


@dataclass(frozen=True)
class Case:
    env_id: str
    algo: str
    metric: str  # "return" or "success"
    threshold: float
    eval_freq: int
    episodes: int
    max_steps: int
    max_s: float
    rlzoo_conf: str | None = None  # our translation of RL Zoo's hyperparameters, where it ships none
    gym_packages: str | None = None
    rlzoo_algo: str | None = None  # RL Zoo's recipe for the env uses another algorithm than the suite's

    def algo_of(self, system: str) -> str:
        return self.rlzoo_algo if system == "rlzoo" and self.rlzoo_algo else self.algo


CASES = {
    "cartpole": Case("CartPole-v1", "ppo", "return", 500.0, 5_000, 10, 300_000, 600),
    "fetch-reach": Case("FetchReach-v4", "sac", "success", 1.0, 1_000, 10, 20_000, 600,
                        "fetch-reach-sac.yml", "gymnasium_robotics"),
    "half-cheetah": Case("HalfCheetah-v5", "sac", "return", 1_000.0, 5_000, 5, 60_000, 900,
                         "half-cheetah-sac.yml"),
    # the shipped SBX SAC + HER recipe against RL Zoo's TQC + HER one, for the suite's validated
    # wall-clock (the fetch-push record: 400k steps in about 3,000 s); plain SB3 is not run here.
    # Evaluations every 5k steps: RL Zoo's recipe makes about 2-3 env steps/s on this CPU.
    "fetch-push": Case("FetchPush-v4", "sac", "success", 0.5, 5_000, 10, 400_000, 3_000,
                       "fetch-push-tqc.yml", "gymnasium_robotics", rlzoo_algo="tqc"),
}

SUITE_LINE = re.compile(r"eval @\s+([\d,]+) steps: return (-?[\d.]+) .*?(?:, success ([\d.]+))?$")
SB3_LINE = re.compile(r"Eval num_timesteps=(\d+), episode_reward=(-?[\d.]+)")
SB3_SUCCESS = re.compile(r"Success rate: ([\d.]+)%")
SB3_STEPS = re.compile(r"\|\s+total_timesteps\s+\|\s+(\d+)")  # SB3's log table: how far a run got


def command(system: str, task: str, case: Case, seed: int, tmp: Path) -> list[str]:
    if system == "suite":
        return [sys.executable, "-m", "zoo.cli", "train", task, "--seed", str(seed), "--steps", str(case.max_steps),
                "--runs-dir", str(tmp), "--set", f"eval_freq={case.eval_freq}",
                "--set", f"eval_episodes={case.episodes}"]
    if system == "plain":
        return [sys.executable, "-m", "benchmarks.plain_sb3", "--env", case.env_id, "--algo", case.algo,
                "--seed", str(seed), "--steps", str(case.max_steps), "--eval-freq", str(case.eval_freq),
                "--eval-episodes", str(case.episodes)]
    return [*rlzoo_command(case.algo_of(system), case, seed, tmp), "-n", str(case.max_steps),
            "--eval-freq", str(case.eval_freq), "--eval-episodes", str(case.episodes), "--vec-env", "dummy"]


def rlzoo_command(algo: str, case: Case, seed: int, tmp: Path) -> list[str]:
    """``rl_zoo3.train`` for the case's env at RL Zoo's own settings (its config, or ours for the
    current env version), logging into ``tmp``."""
    cmd = [str(RLZOO_VENV / "bin/python"), "-m", "rl_zoo3.train", "--algo", algo, "--env", case.env_id,
           "--seed", str(seed), "--log-folder", str(tmp)]
    if case.gym_packages:
        cmd += ["--gym-packages", case.gym_packages]
    if case.rlzoo_conf:
        cmd += ["-conf", str(ROOT / "benchmarks" / "rlzoo" / case.rlzoo_conf)]
    return cmd


class Evaluations:
    """Turns a system's output lines into (step, score) evaluations."""

    def __init__(self, system: str, metric: str) -> None:
        self.system, self.metric = system, metric
        self.pending: tuple[int, float] | None = None

    def feed(self, line: str) -> tuple[int, float] | None:
        if self.system == "suite":
            m = SUITE_LINE.search(line)
            if not m:
                return None
            step = int(m.group(1).replace(",", ""))
            if self.metric == "success":
                return (step, float(m.group(3))) if m.group(3) else None
            return step, float(m.group(2))
        m = SB3_LINE.search(line)
        if m:
            if self.metric == "return":
                return int(m.group(1)), float(m.group(2))
            self.pending = (int(m.group(1)), float(m.group(2)))
            return None
        m = SB3_SUCCESS.search(line)
        if m and self.pending is not None:
            step, self.pending = self.pending[0], None
            return step, float(m.group(1)) / 100.0
        return None


def solve(system: str, task: str, seed: int) -> dict:
    """One run: the seconds and steps until the threshold, or unsolved."""
    case = CASES[task]
    with tempfile.TemporaryDirectory() as tmp:
        cmd = command(system, task, case, seed, Path(tmp))
        env = {**os.environ, "PYTHONUNBUFFERED": "1", "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
        start = time.monotonic()
        proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                env=env, start_new_session=True, bufsize=1)
        parser, solved, last, best, tail = Evaluations(system, case.metric), None, None, None, []
        reached = None  # the last step SB3's log table showed, for a run too slow to reach an evaluation
        sel = selectors.DefaultSelector()
        sel.register(proc.stdout, selectors.EVENT_READ)
        try:
            while solved is None and time.monotonic() - start < case.max_s:
                if not sel.select(timeout=1.0):
                    if proc.poll() is not None:
                        break
                    continue
                line = proc.stdout.readline()
                if not line:
                    break
                tail = (tail + [line.rstrip()])[-5:]
                for piece in line.split("\r"):
                    steps = SB3_STEPS.search(piece)
                    reached = int(steps.group(1)) if steps else reached
                    found = parser.feed(piece.strip())
                    if found is not None:
                        last = found
                        best = found[1] if best is None else max(best, found[1])
                        if found[1] >= case.threshold:
                            solved = (time.monotonic() - start, found[0])
        finally:
            elapsed = time.monotonic() - start
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            sel.close()
    if solved is None and last is None and reached is None:
        raise RuntimeError(f"{system} on {task} (seed {seed}) printed no evaluation: {' | '.join(tail)}")
    return {"task": task, "system": system, "algo": case.algo_of(system), "seed": seed, "metric": case.metric,
            "threshold": case.threshold, "solved": solved is not None,
            "seconds": round(solved[0] if solved else elapsed, 1),
            "steps": solved[1] if solved else (last[0] if last else reached),
            "best_eval_seen": best if best is not None else "", "eval_freq": case.eval_freq,
            "eval_episodes": case.episodes}


def summarise(rows: list[dict]) -> list[dict]:
    """Median and range per task and system; unsolved runs count as infinitely slow."""
    out = []
    for task in dict.fromkeys(r["task"] for r in rows):
        medians, waited = {}, {}
        for system in SYSTEMS:
            mine = [r for r in rows if r["task"] == task and r["system"] == system]
            if not mine:
                continue
            times = [r["seconds"] if r["solved"] else math.inf for r in mine]
            medians[system] = statistics.median(times)
            out.append({"task": task, "system": system, "runs": len(mine),
                        "solved": sum(r["solved"] for r in mine),
                        "median_s": medians[system], "min_s": min(times), "max_s": max(times),
                        "median_steps": statistics.median([float(r["steps"] or 0) for r in mine]),
                        "best_seen": max((float(r["best_eval_seen"]) for r in mine if r["best_eval_seen"] != ""),
                                         default="no evaluation"),
                        "ratio_vs_rlzoo": "", "ratio_vs_plain": ""})
            waited[system] = statistics.median(r["seconds"] for r in mine)
        for row in out:
            if row["task"] == task and row["system"] == "suite":
                for other in ("rlzoo", "plain"):
                    if other in medians and math.isfinite(medians[other]):
                        row[f"ratio_vs_{other}"] = round(medians["suite"] / medians[other], 2)
                    elif other in medians and math.isfinite(medians["suite"]):
                        # the other never got there in the time it was given: a bound, not a ratio
                        row[f"ratio_vs_{other}"] = f"<{medians['suite'] / waited[other]:.2f}"
    return out


def markdown(summary: list[dict], machine: str) -> str:
    def fmt(x: float) -> str:
        return "unsolved" if not math.isfinite(x) else f"{x:.1f}"

    lines = [f"Measured on {machine}.", "",
             "| task | threshold | system | solved | median s (min–max) | median steps | best seen | suite / this |",
             "|---|---|---|---|---|---|---|---|"]
    for row in summary:
        case = CASES[row["task"]]
        if row["system"] == "suite":
            ratio = "—"
        else:
            suite = next((r for r in summary if r["task"] == row["task"] and r["system"] == "suite"), {})
            value = suite.get(f"ratio_vs_{row['system']}", "")  # none where the suite was not run
            ratio = f"{value}" if value != "" else "n/a"
        what = f"{case.metric} ≥ {case.threshold:g}"
        lines.append(f"| {row['task']} | {what} | {row['system']} | {row['solved']}/{row['runs']} | "
                     f"{fmt(row['median_s'])} ({fmt(row['min_s'])}–{fmt(row['max_s'])}) | "
                     f"{row['median_steps']:,.0f} | {_score(row['best_seen'])} | {ratio} |")
    return "\n".join(lines) + "\n"


def _score(value: float | str) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", nargs="*", default=list(CASES), choices=list(CASES))
    parser.add_argument("--systems", nargs="*", default=list(SYSTEMS), choices=list(SYSTEMS))
    parser.add_argument("--seeds", type=int, default=3, help="how many seeds (default 3)")
    parser.add_argument("--first-seed", type=int, default=0, help="seeds FIRST..FIRST+N-1 (default 0)")
    parser.add_argument("--max-steps", type=int, help="cap every run at this many steps (a smoke run)")
    parser.add_argument("--out", default="time_to_solve", help="results file stem (default time_to_solve)")
    parser.add_argument("--combine", nargs="*", metavar="STEM",
                        help="run nothing: merge earlier results/<STEM>.csv files into --out")
    args = parser.parse_args()
    if args.combine:
        rows = [_typed(r) for stem in args.combine for r in _read(RESULTS / f"{stem}.csv")]
        _write(rows, args.out)
        return
    if "rlzoo" in args.systems:
        ensure_rlzoo()
    if args.max_steps:
        for task in args.tasks:
            c = CASES[task]
            CASES[task] = Case(**{**c.__dict__, "max_steps": args.max_steps,
                                  "eval_freq": min(c.eval_freq, args.max_steps)})
    rows = []
    for task in args.tasks:
        for seed in range(args.first_seed, args.first_seed + args.seeds):
            for system in args.systems:  # interleaved, so drift in the machine hits every system alike
                row = solve(system, task, seed)
                print(row, flush=True)
                rows.append(row)
    _write(rows, args.out)


def ensure_rlzoo() -> None:
    """RL Zoo 2.9's own virtual environment (built on first use, reused after)."""
    subprocess.run(["bash", str(ROOT / "benchmarks/make-venv.sh"), str(RLZOO_VENV), "rl-zoo3==2.9.0"], check=True)


def machine() -> str:
    return f"{os.cpu_count()} CPU cores, {sys.platform}, no GPU used"


def _read(path: Path) -> list[dict]:
    with path.open() as fh:
        return list(csv.DictReader(fh))


def _typed(row: dict) -> dict:
    """A row read back from CSV, with the types ``solve`` gave it."""
    return {**row, "solved": row["solved"] == "True", "seconds": float(row["seconds"]),
            "threshold": float(row["threshold"]), "seed": int(row["seed"])}


def _write(rows: list[dict], stem: str) -> None:
    write_csv(f"{stem}.csv", rows)
    summary = summarise(rows)
    write_csv(f"{stem}_summary.csv", summary)
    (RESULTS / f"{stem}.md").write_text(markdown(summary, machine()))
    print(markdown(summary, machine()))


if __name__ == "__main__":
    main()
