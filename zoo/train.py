"""train(task, algo, ...) -> run folder: the one function behind ``zoo train`` (and ``--resume``)."""

from __future__ import annotations

import os
import shlex
import signal
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import FrameType
from typing import Any

import torch

import tasks
from zoo import checkpoint, config, records, runs
from zoo.alarm import HackingAlarm
from zoo.algos import TABULAR_NAMES, Algo, get_algo
from zoo.callbacks import (
    Checkpoint,
    DivergenceGuard,
    Evaluation,
    Progress,
    RecordEvery,
    ShapedReturns,
    TrainingEpisodes,
    save_model,
)
from zoo.config import Hyperparams
from zoo.envs import make_vec_env
from zoo.errors import Diverged, ZooError
from zoo.evaluate import EvalResult, load_model
from zoo.model import build_model, check_action_space, check_compatible

STATUS = "status.yml"  # finished | interrupted | diverged, with the step reached
MAX_EVAL_ENVS = 10


def eval_envs(hp: Hyperparams) -> int:
    """Evaluation episodes run side by side, one policy forward pass for all of them: on
    CartPole this makes an evaluation several times cheaper than one env at a time."""
    return min(hp.eval_episodes, MAX_EVAL_ENVS)


@dataclass(frozen=True)
class TrainResult:
    """What a finished (or interrupted) training run left behind."""

    run: Path
    steps: int
    final: EvalResult | None
    interrupted: bool
    evaluations: tuple[tuple[int, EvalResult], ...] = ()
    record_seconds: float = 0.0  # wall time spent recording Rerun episodes during training
    updates: int = 0  # SB3's ``_n_updates``: gradient steps off-policy, epochs for PPO/A2C-style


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


def _say_what_to_expect(task: str, algo: str, hp: Hyperparams) -> None:
    """The validation record's result for this exact config, before the hours of training start."""
    record = records.read(task, algo)
    line = records.expectation(record, runs.resolved(hp)) if record else None
    if line:
        print(f"{line} (hyperparams/records/{task}.{algo}.yml)", file=sys.stderr, flush=True)


def _raise_interrupt(signum: int, frame: FrameType | None) -> None:
    raise KeyboardInterrupt


def train(task_name: str, algo_name: str | None = None, steps: int | None = None, seed: int = 0,
          runs_dir: Path = Path("runs"), overrides: Sequence[str] = (), quiet: bool = False,
          argv: list[str] | None = None, config_file: Path | None = None,
          updates: dict[str, Any] | None = None,
          on_eval: Callable[[EvalResult, int], None] | None = None) -> TrainResult:
    """Train ``task_name`` with its tuned config and write a complete run folder.

    Everything that can be wrong with the request is checked before the run folder is created.
    Ctrl-C (or SIGTERM) stops training cleanly with a checkpoint to resume from.

    :param config_file: read the task's block from this YAML file instead of ``hyperparams/``.
    :param updates: hyperparameters applied over the config before ``overrides`` (a tuning trial).
    :param on_eval: called after every periodic evaluation with the result and the step; an
        exception it raises (``optuna.TrialPruned``) stops training and propagates.
    """
    task = tasks.get(task_name)
    if (algo_name or task.default_algo) in TABULAR_NAMES:
        from zoo.tabular_run import train_tabular

        return train_tabular(task.name, algo_name or task.default_algo, steps, seed, runs_dir,
                             list(overrides), quiet, argv, config_file)
    algo = get_algo(algo_name or task.default_algo)
    check_action_space(task, algo)
    hp = config.load(task.name, algo.name, list(overrides), updates=updates, file=config_file)
    if config_file is None and not quiet and not config.is_validated(task.name, algo.name):
        print(f"note: the {algo.name} config for {task.name} is not validated yet (hyperparams/"
              f"{config.UNVALIDATED}/{algo.name}.yml): it has no record of a run on this suite",
              file=sys.stderr)
    if steps is not None:
        hp = hp.model_copy(update={"n_timesteps": steps})
    if config_file is None and not quiet:
        _say_what_to_expect(task.name, algo.name, hp)
    torch.set_num_threads(hp.torch_threads or default_threads(algo, hp))
    device = resolve_device(hp.device)
    env = make_vec_env(task, hp, seed)
    eval_env = make_vec_env(task, hp, seed + 10_000, n_envs=eval_envs(hp), training=False)
    try:
        check_compatible(task, hp, env)
        model = build_model(algo, hp, env, seed, device)
        run = runs.new_run_dir(runs_dir, task.name, algo.name, seed)
        runs.write_run_files(runs.RunSpec(run, task.name, algo.name, seed, hp), device, argv)
        return _learn(runs.RunSpec(run, task.name, algo.name, seed, hp), model, eval_env, quiet, on_eval)
    finally:
        env.close()
        eval_env.close()


def resume(run: Path, quiet: bool = False) -> TrainResult:
    """Continue an interrupted run to its planned step count from its latest checkpoint (or from
    the start, when it was stopped before its first one)."""
    spec = runs.load_run(run)
    status = config.read_yaml(run / STATUS) if (run / STATUS).is_file() else {}
    if isinstance(status, dict) and status.get("status") == "finished":
        raise ZooError(f"{run} already finished ({status.get('steps')} steps); nothing to resume. "
                       f"Start a new run with: zoo train {spec.task} --algo {spec.algo}")
    task, algo, hp = tasks.get(spec.task), get_algo(spec.algo), spec.hyperparams
    runs.clean_temporaries(run)
    ckpt = checkpoint.latest(run)
    torch.set_num_threads(hp.torch_threads or default_threads(algo, hp))
    device = resolve_device(hp.device)
    stats = ckpt / runs.VECNORMALIZE if ckpt is not None and hp.normalize else None
    step = int(ckpt.name.split("-")[1]) if ckpt is not None else 0
    env = make_vec_env(task, hp, spec.seed + step, stats=stats, training=True)
    eval_env = make_vec_env(task, hp, spec.seed + 10_000, n_envs=eval_envs(hp), training=False)
    try:
        if ckpt is None:
            model, state = build_model(algo, hp, env, spec.seed, device), {}
        else:
            model = load_model(runs.RunSpec(ckpt, spec.task, spec.algo, spec.seed, hp), env=env)
            state = checkpoint.restore(ckpt, model)
        with (run / "command.txt").open("a") as fh:
            fh.write(f"# resumed at step {model.num_timesteps}: {shlex.join(['zoo', *sys.argv[1:]])}\n")
        return _learn(spec, model, eval_env, quiet, None, state)
    finally:
        env.close()
        eval_env.close()


def _learn(spec: runs.RunSpec, model, eval_env, quiet: bool,
           on_eval: Callable[[EvalResult, int], None] | None, state: dict | None = None) -> TrainResult:
    """Train into the run folder ``spec.path``, from ``state`` when resuming."""
    run, hp, algo = spec.path, spec.hyperparams, get_algo(spec.algo)
    start = model.num_timesteps
    model.tensorboard_log = str(run / "tb")
    progress = Progress(hp.n_timesteps, disable=quiet)
    shaped = ShapedReturns() if hp.shaping else None
    alarm = HackingAlarm(run, hp.shaping.alarm_window) if hp.shaping else None
    evaluation = Evaluation(eval_env, run, every=min(hp.eval_freq, hp.n_timesteps),
                            episodes=hp.eval_episodes, progress=progress, on_eval=on_eval,
                            shaped=shaped, alarm=alarm)
    evaluation.restore(state or {}, start)
    saver = Checkpoint(run, hp.checkpoint_freq, hp.checkpoint_minutes, evaluation, start)
    callbacks = [progress, DivergenceGuard(), TrainingEpisodes(), *([shaped] if shaped else []), evaluation, saver]
    recorder = RecordEvery(run, hp.record_every, spec.seed + 40_000) if hp.record_every else None
    if recorder is not None:
        recorder.last = start
        callbacks.append(recorder)
    status = "finished"
    previous = signal.signal(signal.SIGTERM, _raise_interrupt)
    try:
        model.learn(total_timesteps=hp.n_timesteps - start, callback=callbacks, tb_log_name=algo.cls,
                    reset_num_timesteps=start == 0)
    except KeyboardInterrupt:
        status = "interrupted"
    except (Diverged, ValueError) as exc:
        if not isinstance(exc, Diverged) and "invalid values" not in str(exc):
            raise
        status = "diverged"
        reason = str(exc).splitlines()[0]
    finally:
        signal.signal(signal.SIGTERM, previous)
        progress._on_training_end()
        if recorder is not None:
            recorder.wait()
    if status == "diverged":
        runs.write_yaml(run / STATUS, {"status": status, "steps": model.num_timesteps})
        good = checkpoint.latest(run)
        raise Diverged(f"training diverged ({reason}); the last good checkpoint is "
                       f"{good or 'none (diverged before the first)'}: lower the learning rate, "
                       f"or resume from it with zoo train --resume {run}")
    if status == "interrupted":
        saver.save()
        runs.write_yaml(run / STATUS, {"status": status, "steps": model.num_timesteps})
        print(f"interrupted at {model.num_timesteps:,d} steps; checkpoint saved. Resume with: "
              f"zoo train --resume {run}", file=sys.stderr, flush=True)
    else:
        save_model(model, run)
        if evaluation.last_eval != model.num_timesteps:
            evaluation.run_evaluation()
        runs.write_yaml(run / STATUS, {"status": status, "steps": model.num_timesteps})
    return TrainResult(run=run, steps=model.num_timesteps, final=evaluation.latest,
                       interrupted=status == "interrupted", evaluations=tuple(evaluation.history),
                       record_seconds=recorder.seconds if recorder else 0.0,
                       updates=int(getattr(model, "_n_updates", 0)))
