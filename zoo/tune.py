"""tune(task, algo, ...) -> an Optuna study: TPE sampling, pruning on periodic evaluations.

A trial samples hyperparameters from ``zoo.spaces``, applies them over the task's shipped config,
trains on ``seeds`` seeds with ``zoo.train.train`` and scores the mean true return (or success
rate) of the last evaluations. ``--trials N`` is the study's target of complete-or-pruned trials,
shared by every worker on the same storage, so a rerun resumes and a larger N extends.
"""

from __future__ import annotations

import math
import os
import socket
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np
import optuna
from optuna.study import MaxTrialsCallback
from optuna.trial import TrialState

import tasks
from zoo import config, runs
from zoo.algos import get_algo
from zoo.errors import Diverged, ZooError
from zoo.results import EvalResult
from zoo.storage import DB_SCHEMES, existing_studies, masked, open_storage
from zoo.train import train, train_command

DONE = (TrialState.COMPLETE, TrialState.PRUNED)
LAST_EVALS = 2  # the objective averages the last evaluations, not the single final one


class Surplus(Exception):
    """The study already has enough finished and live trials; this one is not needed."""


def _surplus(trial: optuna.Trial, target: int, heartbeats: bool) -> bool:
    """Would this trial overshoot the target? With heartbeats, stale trials were already failed
    and re-queued before this trial started, so running ones are alive and count; without (the
    journal file), a running trial may be a killed process's leftover and does not count."""
    busy_states = (*DONE, TrialState.WAITING, *((TrialState.RUNNING,) if heartbeats else ()))
    others = [t for t in trial.study.get_trials(deepcopy=False) if t.number != trial.number]
    return sum(t.state in busy_states for t in others) >= target


@dataclass(frozen=True)
class TuneSpec:
    """What a study is asked to do; recorded in the study's user attributes."""

    task: str
    algo: str
    trials: int
    steps: int | None = None
    seeds: int = 1
    metric: Literal["return", "success"] = "return"
    pruner: Literal["median", "halving", "none"] = "median"
    evaluations: int = 5
    multi_objective: bool = False


def score(result: EvalResult, metric: str) -> float:
    return result.success_rate if metric == "success" else result.mean


def _pruner(name: str, evaluations: int) -> optuna.pruners.BasePruner:
    if name == "median":
        # judge a trial from its second evaluation on, against at least 3 finished trials
        return optuna.pruners.MedianPruner(n_startup_trials=3, n_warmup_steps=max(1, evaluations // 3))
    if name == "halving":
        return optuna.pruners.SuccessiveHalvingPruner(min_resource=1, reduction_factor=3)
    return optuna.pruners.NopPruner()


def study_dir(runs_dir: Path, name: str) -> Path:
    return runs_dir / "tune" / name


def objective(spec: TuneSpec, runs_dir: Path, heartbeats: bool = False,
              block: config.Block | None = None):
    """The function Optuna calls once per trial. The task's block is read once per study
    (``block``); each trial resolves its sample over it."""
    task = tasks.get(spec.task)
    block = block or config.block(spec.task, spec.algo)
    base = block.resolve().hyperparams
    space = block.algo.search_space()
    steps = spec.steps or base.n_timesteps
    eval_freq = max(1, steps // spec.evaluations)

    def run(trial: optuna.Trial) -> float | tuple[float, float]:
        if _surplus(trial, spec.trials, heartbeats):
            trial.set_user_attr("reason", "not needed: the study has its trials")
            trial.study.stop()
            raise Surplus
        sampled = space(trial, base.n_envs, task.goal_conditioned)
        cfg = block.resolve(updates=config.merge(sampled, {"n_timesteps": steps, "eval_freq": eval_freq}))
        trained = runs.resolved(cfg.hyperparams)
        # exported as the shipped block with the sampled values: the full budget, not the trial's
        trial.set_user_attr("config", {**trained, "n_timesteps": base.n_timesteps, "eval_freq": base.eval_freq})
        folder = study_dir(runs_dir, trial.study.study_name) / "trials"
        folder.mkdir(parents=True, exist_ok=True)
        trial_file = folder / f"trial-{trial.number}.yml"  # what each seed's command.txt retrains
        runs.write_yaml(trial_file, {spec.task: trained})
        trial.set_user_attr("worker", f"{socket.gethostname()}:{os.getpid()}")
        start, scores = time.monotonic(), []
        for k in range(spec.seeds):
            reported = []

            def report(result: EvalResult, step: int, first_seed: bool = k == 0) -> None:
                """Pruning sees the evaluation index (0, 1, ...), so warm-up counts evaluations."""
                value = score(result, spec.metric)
                if not math.isfinite(result.mean):
                    raise Diverged(f"non-finite evaluation return {result.mean} at step {step}")
                if first_seed and not spec.multi_objective:
                    trial.report(value, len(reported))
                    reported.append(step)
                    if trial.should_prune():
                        raise optuna.TrialPruned(f"pruned at step {step} with {value:.3f}")

            try:
                command = train_command(spec.task, spec.algo, k, folder, config_file=trial_file)
                result = train(spec.task, spec.algo, seed=k, resolved=cfg, quiet=True, runs_dir=folder,
                               on_eval=report, command=command)
            except Diverged as exc:
                reason = f"diverged: NaN or inf in training ({str(exc).splitlines()[0][:160]})"
                trial.set_user_attr("reason", reason)
                raise optuna.TrialPruned(reason) from None
            trial.set_user_attr(f"run_seed{k}", str(result.run))
            last = [score(r, spec.metric) for _, r in result.evaluations[-LAST_EVALS:]]
            scores.append(float(np.mean(last)))
        value = float(np.mean(scores))
        if spec.multi_objective:
            return value, time.monotonic() - start
        return value

    return run


def _check_same_spec(study: optuna.Study, spec: TuneSpec) -> None:
    made_for = study.user_attrs.get("task"), study.user_attrs.get("algo")
    if made_for != (None, None) and made_for != (spec.task, spec.algo):
        raise ZooError(f"study {study.study_name!r} tunes {made_for[1]} on {made_for[0]}, not "
                       f"{spec.algo} on {spec.task}; pick another --study name")


def open_study(spec: TuneSpec, runs_dir: Path, name: str, storage_url: str | None,
               resume: bool = False, heartbeat: int = 60, seed: int | None = None) -> optuna.Study:
    """Create the study, or load it when it exists (``resume`` demands that it exists)."""
    folder = study_dir(runs_dir, name)
    if resume and storage_url is None and not (folder / "journal.log").is_file():
        raise ZooError(f"no study {name!r} to resume in {folder}; start it without --resume")
    storage = open_storage(storage_url, folder, heartbeat)
    names = existing_studies(storage)
    if resume and name not in names:
        raise ZooError(f"no study {name!r} to resume in {masked(storage_url) if storage_url else folder}; "
                       f"existing studies: {', '.join(names) or 'none'}")
    directions = ["maximize", "minimize"] if spec.multi_objective else ["maximize"]
    sampler = optuna.samplers.TPESampler(n_startup_trials=5, multivariate=True, seed=seed)
    study = optuna.create_study(storage=storage, study_name=name, directions=directions,
                                sampler=sampler, pruner=_pruner(spec.pruner, spec.evaluations),
                                load_if_exists=True)
    _check_same_spec(study, spec)
    for key, value in {"task": spec.task, "algo": spec.algo, "metric": spec.metric}.items():
        study.set_user_attr(key, value)
    folder.mkdir(parents=True, exist_ok=True)
    runs.write_yaml(folder / "study.yml", {
        "study": name, "task": spec.task, "algo": spec.algo, "metric": spec.metric,
        "storage": masked(storage_url) if storage_url else runs_dir_relative(folder),
        "multi_objective": spec.multi_objective})
    return study


def runs_dir_relative(folder: Path) -> str:
    return str(folder / "journal.log")


def done_count(study: optuna.Study) -> int:
    return len(study.get_trials(deepcopy=False, states=DONE))


def print_trial(study: optuna.Study, trial: optuna.trial.FrozenTrial) -> None:
    """One progress line per finished trial."""
    state = trial.state.name.lower()
    if trial.values:
        value = ", ".join(f"{v:.3f}" for v in trial.values)
    else:
        value = trial.user_attrs.get("reason", "")
    line = f"trial {trial.number:>3d} {state:<8s} {value}  [{done_count(study)} done]"
    if len(study.directions) == 1 and done_count(study) and any(
            t.state == TrialState.COMPLETE for t in study.get_trials(deepcopy=False)):
        line += f"  best {study.best_value:.3f} (trial {study.best_trial.number})"
    print(line, flush=True)


def summary(study: optuna.Study) -> str:
    """The best trial (or the Pareto front of a multi-objective study), in one or more lines."""
    complete = [t for t in study.get_trials(deepcopy=False) if t.state == TrialState.COMPLETE]
    counts = {s.name.lower(): len(study.get_trials(deepcopy=False, states=(s,))) for s in
              (TrialState.COMPLETE, TrialState.PRUNED, TrialState.FAIL)}
    head = f"study {study.study_name}: " + ", ".join(f"{n} {k}" for k, n in counts.items())
    if not complete:
        return head + "; no complete trial yet"
    best = study.best_trials if len(study.directions) > 1 else [study.best_trial]
    lines = [f"best trial {t.number}: " + ", ".join(f"{v:.4g}" for v in t.values) + f"  {t.params}"
             for t in best]
    return "\n".join([head, *lines])


def tune(spec: TuneSpec, runs_dir: Path = Path("runs"), name: str | None = None,
         storage_url: str | None = None, resume: bool = False, timeout: float | None = None,
         heartbeat: int = 60, seed: int | None = None) -> optuna.Study:
    """Run trials until the study holds ``spec.trials`` complete-or-pruned ones (or ``timeout``)."""
    algo = get_algo(spec.algo)
    algo.search_space()  # an algorithm without one (the tabular ones) fails here, in one line
    block = config.block(spec.task, algo)  # so does a task without a config for the algorithm
    heartbeats = storage_url is not None and storage_url.startswith(DB_SCHEMES)
    run_trial = objective(spec, runs_dir, heartbeats, block)  # and a block that does not validate
    if spec.metric == "success" and not tasks.get(spec.task).success:
        raise ZooError(f"{spec.task} has no success signal; use --metric return")
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = open_study(spec, runs_dir, name or f"{spec.task}-{spec.algo}", storage_url, resume,
                       heartbeat, seed)
    remaining = spec.trials - done_count(study)
    if remaining > 0:
        study.optimize(run_trial, timeout=timeout, gc_after_trial=True, catch=(Surplus,),
                       callbacks=[MaxTrialsCallback(spec.trials, states=DONE), print_trial])
    return study
