"""The fault-injection matrix: ``zoo train`` SIGKILLed at each of the points below, then
``zoo train --resume`` to the end, in fresh processes.

    python -m benchmarks.faults [POINT ...]      (make bench-faults; all points: about 5 minutes)

Each point is armed in the killed process only (``python -m benchmarks.faults POINT --child ARGS``
patches the named function and calls ``zoo.cli.main``): the suite's code has no fault hooks. Per
point it checks what the safety page claims: the run is not lost (the resume exits 0 at the planned
step count with ``status: finished``), no evaluation row is lost (one row at every evaluation step,
none twice), and the resume did not start over (``command.txt`` says it resumed at a step above 0).
Results: ``benchmarks/results/faults.csv`` and the table on ``docs/benchmarks/faults.md``.
"""

from __future__ import annotations

import argparse
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
STEPS, EVERY = 8192, 1024  # cartpole PPO: 8 envs x 128 steps a rollout (1024 env steps)


def _die() -> None:
    os.kill(os.getpid(), signal.SIGKILL)


def _on_call(module: object, name: str, after: int = 1, when: Callable[..., bool] = lambda *a, **k: True,
             before: bool = True) -> None:
    """Replace ``module.name`` so its ``after``-th matching call is SIGKILLed, before it runs or
    (``before=False``) once it has returned."""
    real, calls = getattr(module, name), {"n": 0}

    def armed(*args, **kwargs):
        if when(*args, **kwargs):
            calls["n"] += 1
            if calls["n"] == after and before:
                _die()
            out = real(*args, **kwargs)
            if calls["n"] == after:
                _die()
            return out
        return real(*args, **kwargs)

    setattr(module, name, armed)


def _renaming(name: str) -> Callable[..., bool]:
    return lambda src, dst, *a, **k: Path(dst).name == name


def _arm_update() -> None:
    from stable_baselines3 import PPO

    _on_call(PPO, "train", after=4)  # inside the 4th PPO update (its first line)


def _arm_rollout() -> None:
    from stable_baselines3.common.on_policy_algorithm import OnPolicyAlgorithm

    real, armed = OnPolicyAlgorithm.collect_rollouts, []

    def collect(self, env, *args, **kwargs):  # the training env's steps only, not the evaluations'
        if self.num_timesteps >= 3 * EVERY and not armed:
            _on_call(env, "step_wait", after=20)
            armed.append(env)
        return real(self, env, *args, **kwargs)

    OnPolicyAlgorithm.collect_rollouts = collect  # mid-rollout, after the third checkpoint


def _arm_evaluation() -> None:
    from zoo.learners.sb3 import callbacks

    _on_call(callbacks, "evaluate", after=3)  # inside the third evaluation


def _arm_csv() -> None:
    _on_call(os, "replace", after=3, when=_renaming("evaluations.csv"))  # its temporary written, not renamed


def _arm_checkpoint() -> None:
    from zoo.runs import checkpoint

    _on_call(checkpoint, "rng_state", after=3)  # model and statistics in the temporary folder, no RNG yet


def _arm_latest() -> None:
    from zoo.runs import layout

    _on_call(layout, "write_text", after=3, when=lambda path, text: path.name == "latest")  # renamed, unnamed


def _arm_model_stats() -> None:
    _on_call(os, "replace", after=2, when=_renaming("model.zip"), before=False)  # model renamed, statistics not


def _arm_best_model() -> None:
    _on_call(os, "replace", after=2, when=_renaming("best_model.zip"))


def _arm_pruning() -> None:
    import shutil

    _on_call(shutil, "rmtree", after=1, when=lambda path, *a, **k: Path(path).name.startswith("step-"))


def _arm_snapshot() -> None:
    from zoo.runs import weights

    _on_call(weights, "save_model", after=1, when=lambda model, path: Path(path).name.startswith(".snapshot-"),
             before=False)  # a --record-every snapshot written, its worker not started


def _arm_final_save() -> None:
    _on_call(os, "replace", after=1, when=_renaming("status.yml"))  # trained to the end, status unwritten


def _arm_resume() -> None:
    from zoo.runs import checkpoint

    _on_call(checkpoint, "restore", after=1, before=False)  # the resume itself, checkpoint loaded


ARMS = {"update": _arm_update, "rollout": _arm_rollout, "evaluation": _arm_evaluation, "csv": _arm_csv,
        "checkpoint": _arm_checkpoint, "latest": _arm_latest, "model-stats": _arm_model_stats,
        "best-model": _arm_best_model, "pruning": _arm_pruning, "snapshot": _arm_snapshot,
        "final-save": _arm_final_save, "resume": _arm_resume}


@dataclass(frozen=True)
class Point:
    name: str
    what: str
    arm: str  # of ARMS: where the training process is killed
    args: tuple[str, ...] = ()
    task: str = "cartpole"
    resume_arm: str | None = None  # and then where its first resume is killed


POINTS = [
    Point("mid-update", "inside the 4th PPO update", "update"),
    Point("mid-rollout", "mid-rollout, between env steps", "rollout"),
    Point("mid-evaluation", "inside the 3rd periodic evaluation", "evaluation"),
    Point("csv-write", "evaluations.csv written to its temporary, not renamed", "csv"),
    Point("mid-checkpoint", "3rd checkpoint half-written (model, statistics; no RNG, state)", "checkpoint"),
    Point("checkpoint-latest", "3rd checkpoint renamed, `latest` not yet updated", "latest"),
    Point("model-stats", "model.zip renamed, its statistics not (inverted-pendulum, normalised)", "model-stats",
          task="inverted-pendulum"),
    Point("best-model", "best_model.zip written, not renamed", "best-model"),
    Point("pruning", "pruning the oldest checkpoint", "pruning"),
    Point("record-snapshot", "a --record-every snapshot written, its worker not started", "snapshot",
          args=("--record-every", "2048")),
    Point("final-save", "trained to the end, status.yml not written", "final-save"),
    Point("during-resume", "mid-checkpoint, then the resume itself once it loaded the checkpoint",
          "checkpoint", resume_arm="resume"),
]
BY_NAME = {p.name: p for p in POINTS}


def _zoo(runs_dir: Path, *args: str, arm: str | None = None) -> subprocess.CompletedProcess:
    head = [sys.executable, "-m", "benchmarks.faults", arm, "--child"] if arm else \
        [sys.executable, "-m", "zoo.cli"]
    return subprocess.run([*head, *args], cwd=ROOT, capture_output=True, text=True, timeout=600,
                          env={**os.environ, "PYTHONHASHSEED": "0"})


def run_point(point: Point, folder: Path) -> dict:
    """Kill at ``point``, resume to the end; what was lost."""
    runs_dir = folder / point.name
    algo = ["--algo", "ppo"] if point.task == "inverted-pendulum" else []
    train = ["train", point.task, *algo, "--steps", str(STEPS), "--seed", "0", "--runs-dir", str(runs_dir),
             "--quiet", "--set", "stop_when=null", "--set", f"eval_freq={EVERY}", "--set", f"checkpoint_freq={EVERY}",
             *(["--set", "n_steps=128"] if point.task == "inverted-pendulum" else []), *point.args]
    start = time.monotonic()
    killed = _zoo(runs_dir, *train, arm=point.arm)
    (run,) = [p.parent for p in runs_dir.rglob("config.yml")]
    killed_twice = True
    if point.resume_arm:
        again = _zoo(runs_dir, "train", "--resume", str(run), "--quiet", arm=point.resume_arm)
        killed_twice = again.returncode == -signal.SIGKILL
    resumed = _zoo(runs_dir, "train", "--resume", str(run), "--quiet")
    from zoo.runs import layout

    rows = [int(r["timesteps"]) for r in layout.evaluations(run)]
    expected = list(range(EVERY, STEPS + 1, EVERY))
    status = (run / "status.yml").read_text() if (run / "status.yml").is_file() else ""
    starts = [int(s) for s in re.findall(r"# resumed at step (\d+)", (run / "command.txt").read_text())]
    return {
        "point": point.name, "what": point.what,
        "killed": killed.returncode == -signal.SIGKILL and killed_twice,
        "resumed_from": starts[-1] if starts else "",
        "restarted_from_zero": any(s == 0 for s in starts),
        "finished": resumed.returncode == 0 and "status: finished" in status and f"steps: {STEPS}" in status,
        "rows_lost": len(set(expected) - set(rows)), "rows_twice": len(rows) - len(set(rows)),
        "left_behind": len([p for p in run.rglob(".*") if p.name != ".lock" and p.name != ".lock.owner"]),
        "error": resumed.stderr.strip().splitlines()[-1] if resumed.returncode else "",
        "seconds": round(time.monotonic() - start, 1),
    }


def ok(row: dict) -> bool:
    return bool(row["killed"] and row["finished"] and not row["restarted_from_zero"] and not row["rows_lost"]
                and not row["rows_twice"] and not row["left_behind"])


def _child(arm: str, argv: list[str]) -> int:
    ARMS[arm]()
    from zoo.cli import main

    return main(argv)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if "--child" in argv:
        i = argv.index("--child")
        return _child(argv[0], argv[i + 1:])
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("points", nargs="*", choices=[[], *BY_NAME], help="which (default: all)")
    args = parser.parse_args(argv)
    from benchmarks.common import write_csv

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for point in [BY_NAME[n] for n in args.points] or POINTS:
            row = run_point(point, Path(tmp))
            rows.append(row)
            print(f"{row['point']:<18s} {'ok' if ok(row) else 'FAILED'}  resumed from {row['resumed_from']}, "
                  f"rows lost {row['rows_lost']}, {row['seconds']} s {row['error']}", flush=True)
    if not args.points:  # the whole matrix: the results the docs cite
        write_csv("faults.csv", rows)
    return 0 if all(ok(r) for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
