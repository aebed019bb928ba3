"""One training run's loop against its simulator's own rate: ``python -m benchmarks.loop``.

Trains a task's shipped config for ``--steps`` env steps in a fresh process per variant (in
alternating rounds), with the periodic evaluation pushed past the budget, and reads the loop's
own seconds from the run's ``status.yml`` (``seconds.training``: env steps, inference and
updates; start-up, the final evaluation and saves apart):

- ``dummy``: the envs stepped in the learner's process, in turn with the updates (SB3's loop);
- ``subproc``: the envs in worker processes (``vec_env: subproc``), the learner waiting on them;
- ``overlap``: the same, with the updates running while the workers step (``overlap_updates``).

Beside them, the simulator's own rate with random actions: one env on one core, and one env per
core on every core the benchmark may use (the most any loop on these cores can step). Writes
``benchmarks/results/loop.csv``.

    python -m benchmarks.loop [--task hand-manipulate] [--steps 16000] [--rounds 2] [--set n_envs=8]
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import subprocess
import sys
import tempfile
import warnings
from pathlib import Path

import tasks
from benchmarks.common import significant, steps_per_s, write_csv
from zoo.config.loading import read_yaml
from zoo.core.timing import cpu_model

ROOT = Path(__file__).resolve().parent.parent
VARIANTS = {"dummy": ["vec_env=dummy"], "subproc": ["vec_env=subproc"],
            "overlap": ["vec_env=subproc", "overlap_updates=true"]}


def loop_rate(task: str, algo: str | None, steps: int, variant: str, runs: Path, extra: list[str]) -> dict:
    """Train in a fresh process; the loop's steps/s from its status.yml."""
    overrides = [*VARIANTS[variant], *extra, f"eval_freq={10 * steps}", "eval_episodes=1", f"checkpoint_freq={10 * steps}",
                 "checkpoint_minutes=0"]
    command = [sys.executable, "-m", "zoo.cli", "train", task, *(["--algo", algo] if algo else []), "--steps",
               str(steps), "--runs-dir", str(runs / variant), "--quiet", *[a for o in overrides for a in ("--set", o)]]
    out = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, check=False,
                         env={**os.environ, "PYTHONUNBUFFERED": "1"})
    if out.returncode != 0:
        raise SystemExit(f"{variant}: {(out.stderr.strip().splitlines() or ['no output'])[-1]}")
    run = Path(out.stdout.strip().splitlines()[-1])
    status = read_yaml(run / "status.yml")
    training = float(status["seconds"]["training"])
    return {"steps": int(status["steps"]), "loop_s": round(training, 1),
            "env_steps_per_s": significant(int(status["steps"]) / training)}


def _simulate(task: str, seconds: float, core: int | None, out: multiprocessing.Queue) -> None:
    if core is not None:
        os.sched_setaffinity(0, [core])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = tasks.get(task).make()
    env.reset(seed=core or 0)
    out.put(steps_per_s(env, seconds))
    env.close()


def simulator_rate(task: str, cores: list[int], seconds: float) -> float:
    """Random-action steps/s of one env per core in ``cores``, all at once, summed."""
    context = multiprocessing.get_context("spawn")
    queue = context.Queue()
    workers = [context.Process(target=_simulate, args=(task, seconds, core, queue)) for core in cores]
    for worker in workers:
        worker.start()
    rates = [queue.get() for _ in workers]
    for worker in workers:
        worker.join()
    return sum(rates)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", default="hand-manipulate")
    parser.add_argument("--algo", help="default: the task's shipped algorithm")
    parser.add_argument("--steps", type=int, default=16000,
                        help="env steps per training run (default 16000: the first update's compilation, a few "
                             "seconds, is then a small part of the loop)")
    parser.add_argument("--rounds", type=int, default=2, help="alternating rounds of the variants (default 2)")
    parser.add_argument("--variants", nargs="*", default=list(VARIANTS), choices=list(VARIANTS))
    parser.add_argument("--sim-seconds", type=float, default=10.0, help="random-action stepping per reading")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a config override for every variant (n_envs=8)")
    parser.add_argument("--out", default="loop.csv")
    args = parser.parse_args(argv)
    cores = sorted(os.sched_getaffinity(0))
    cpu = cpu_model()
    rows = [{"task": args.task, "variant": f"simulator, {n} core{'s' if n > 1 else ''}", "round": 0, "overrides": "",
             "steps": "",
             "loop_s": "", "env_steps_per_s": significant(simulator_rate(args.task, cores[:n], args.sim_seconds)),
             "cpu": cpu} for n in sorted({1, len(cores)})]
    for row in rows:
        print(row, flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        for number in range(1, args.rounds + 1):
            for variant in args.variants:
                rows.append({"task": args.task, "variant": variant, "round": number, "overrides": " ".join(args.set),
                             **loop_rate(args.task, args.algo, args.steps, variant, Path(tmp), args.set), "cpu": cpu})
                print(rows[-1], flush=True)
    write_csv(args.out, rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
