"""train(task, algo, ...) -> run folder: the one function behind ``zoo train``."""

from __future__ import annotations

import os
import signal
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import FrameType
from typing import Any

import torch

import tasks
from zoo import config, runs
from zoo.algos import Algo, get_algo
from zoo.callbacks import Checkpoint, Evaluation, Progress, RecordEvery, save_model
from zoo.config import Hyperparams
from zoo.envs import make_vec_env
from zoo.errors import ZooError
from zoo.evaluate import EvalResult
from zoo.model import build_model, check_action_space, check_compatible


@dataclass(frozen=True)
class TrainResult:
    """What a finished (or interrupted) training run left behind."""

    run: Path
    steps: int
    final: EvalResult | None
    interrupted: bool
    evaluations: tuple[tuple[int, EvalResult], ...] = ()
    record_seconds: float = 0.0  # wall time spent recording Rerun episodes during training


def default_threads(algo: Algo, hp: Hyperparams) -> int:
    """Measured on 2 cores: small on-policy MLPs run fastest on one thread, SAC-style updates and
    CNNs on two."""
    if not algo.off_policy and hp.policy != "CnnPolicy":
        return 1
    return max(1, min(2, os.cpu_count() or 1))


def resolve_device(requested: str) -> str:
    """``auto`` uses a CUDA GPU where there is one; nothing requires it."""
    if requested == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    if requested == "cuda" and not torch.cuda.is_available():
        raise ZooError("device: cuda was asked for but no CUDA GPU is available; use device: auto")
    return requested


def _raise_interrupt(signum: int, frame: FrameType | None) -> None:
    raise KeyboardInterrupt


def train(task_name: str, algo_name: str | None = None, steps: int | None = None, seed: int = 0,
          runs_dir: Path = Path("runs"), overrides: Sequence[str] = (), quiet: bool = False,
          argv: list[str] | None = None, config_file: Path | None = None,
          updates: dict[str, Any] | None = None,
          on_eval: Callable[[EvalResult, int], None] | None = None) -> TrainResult:
    """Train ``task_name`` with its tuned config and write a complete run folder.

    Everything that can be wrong with the request is checked before the run folder is created.
    Ctrl-C (or SIGTERM) stops training cleanly and saves the model so far.

    :param config_file: read the task's block from this YAML file instead of ``hyperparams/``.
    :param updates: hyperparameters applied over the config before ``overrides`` (a tuning trial).
    :param on_eval: called after every periodic evaluation with the result and the step; an
        exception it raises (``optuna.TrialPruned``) stops training and propagates.
    """
    task = tasks.get(task_name)
    algo = get_algo(algo_name or task.default_algo)
    check_action_space(task, algo)
    hp = config.load(task.name, algo.name, list(overrides), updates=updates, file=config_file)
    if steps is not None:
        hp = hp.model_copy(update={"n_timesteps": steps})
    torch.set_num_threads(hp.torch_threads or default_threads(algo, hp))
    device = resolve_device(hp.device)

    env = make_vec_env(task, hp, seed)
    eval_env = make_vec_env(task, hp, seed + 10_000, n_envs=1, training=False)
    try:
        check_compatible(task, algo, hp, env)
        model = build_model(algo, hp, env, seed, device)
        return _learn(task.name, algo, hp, seed, device, model, eval_env, runs_dir, quiet, argv, on_eval)
    finally:
        env.close()
        eval_env.close()


def _learn(task: str, algo: Algo, hp: Hyperparams, seed: int, device: str, model, eval_env,
           runs_dir: Path, quiet: bool, argv: list[str] | None,
           on_eval: Callable[[EvalResult, int], None] | None) -> TrainResult:
    """Create the run folder and train into it."""
    run = runs.new_run_dir(runs_dir, task, algo.name, seed)
    runs.write_run_files(runs.RunSpec(run, task, algo.name, seed, hp), device, argv)
    model.tensorboard_log = str(run / "tb")

    progress = Progress(hp.n_timesteps, disable=quiet)
    evaluation = Evaluation(eval_env, run, every=min(hp.eval_freq, hp.n_timesteps),
                            episodes=hp.eval_episodes, progress=progress, on_eval=on_eval)
    callbacks = [progress, evaluation, Checkpoint(run, hp.checkpoint_freq)]
    recorder = RecordEvery(run, hp.record_every, seed + 40_000) if hp.record_every else None
    if recorder is not None:
        callbacks.append(recorder)
    interrupted = False
    previous = signal.signal(signal.SIGTERM, _raise_interrupt)
    try:
        model.learn(total_timesteps=hp.n_timesteps, callback=callbacks, tb_log_name=algo.cls)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        signal.signal(signal.SIGTERM, previous)
        progress._on_training_end()
        if recorder is not None:
            recorder.wait()
    save_model(model, run)
    if not interrupted and evaluation.last_eval != model.num_timesteps:
        evaluation.run_evaluation()
    if interrupted:
        print(f"interrupted at {model.num_timesteps:,d} steps; model saved to {run / runs.MODEL}",
              file=sys.stderr, flush=True)
    return TrainResult(run=run, steps=model.num_timesteps, final=evaluation.latest,
                       interrupted=interrupted, evaluations=tuple(evaluation.history),
                       record_seconds=recorder.seconds if recorder else 0.0)
