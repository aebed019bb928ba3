"""tune(task, algo, ...) -> an Optuna study: TPE sampling, pruning on periodic evaluations.

A trial samples hyperparameters from ``zoo.search.spaces``, applies them over the task's shipped config,
trains on ``seeds`` seeds with ``zoo.train.train`` and scores the mean true return (or success
rate) of the last evaluations. ``--trials N`` is the study's target of complete-or-pruned trials,
shared by every worker on the same storage, so a rerun resumes and a larger N extends.
"""

from __future__ import annotations

import contextlib
import logging
import math
import time
import warnings
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import optuna
from optuna.study import MaxTrialsCallback
from optuna.trial import TrialState

import tasks
from zoo.config import loading
from zoo.config.algos import get_algo
from zoo.config.schema import Hyperparams
from zoo.core.errors import Diverged, ZooError
from zoo.core.results import EvalResult
from zoo.runs import layout
from zoo.search import spaces, stale
from zoo.search.storage import DB_SCHEMES, existing_studies, masked, open_storage
from zoo.train import train, train_command

DONE = (TrialState.COMPLETE, TrialState.PRUNED)
LAST_EVALS = 2  # the objective averages the last evaluations, not the single final one


class Surplus(Exception):
    """The study already has enough finished and live trials; this one is not needed."""


class QuietStop(logging.Filter):
    """Optuna logs a trial that Ctrl-C or SIGTERM stopped as a failure, in two warnings, one with a
    traceback; the user asked for the stop and ``zoo tune`` says it in one line, so both are dropped."""

    def __init__(self) -> None:
        super().__init__()
        self.stopped = False

    def filter(self, record: logging.LogRecord) -> bool:
        if record.exc_info and isinstance(record.exc_info[1], KeyboardInterrupt):
            self.stopped = True
            return False
        return not (self.stopped and record.getMessage().endswith("failed with value None."))


@contextlib.contextmanager
def _quiet_optuna() -> Iterator[None]:
    """For one study's run: Optuna's INFO lines off, and the failures a stop caused dropped
    (``QuietStop``). Both are process-wide in Optuna, so both are put back afterwards."""
    verbosity, quiet = optuna.logging.get_verbosity(), QuietStop()
    logger = logging.getLogger("optuna.study._optimize")  # the logger that reports trials
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    logger.addFilter(quiet)
    try:
        yield
    finally:
        logger.removeFilter(quiet)
        optuna.logging.set_verbosity(verbosity)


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
    # each trial (and seed) trains for at most this many minutes of wall-clock: a search by time to
    # success, scored by what a trial reached within the limit; steps stay the upper bound
    minutes: float | None = None
    baseline: bool = False  # train the shipped config once first, the score the trials have to beat
    # search-space parameters held at one value (Optuna's PartialFixedSampler): a search around a
    # recipe rather than over the whole space; names and values as ``zoo tune --describe`` prints them
    fixed: tuple[tuple[str, Any], ...] = ()
    # trials to run first, each with these values (Optuna's enqueue_trial; what a trial leaves out is
    # sampled): known configs or the shipped config's neighbours, instead of TPE's random start-up
    enqueued: tuple[tuple[tuple[str, Any], ...], ...] = ()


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
              block: loading.Block | None = None):
    """The function Optuna calls once per trial. The task's block is read once per study
    (``block``); each trial resolves its sample over it."""
    block = block or loading.block(spec.task, spec.algo)
    space = spaces.space_for(block.algo)
    goal = tasks.get(spec.task).goal_conditioned
    resolved = block.resolve().hyperparams
    n_envs = resolved.n_envs if isinstance(resolved, Hyperparams) else 1  # a tabular search has no envs
    demos = isinstance(resolved, Hyperparams) and resolved.demos is not None

    def run(trial: optuna.Trial) -> float | tuple[float, float]:
        if _surplus(trial, spec.trials, heartbeats):
            trial.set_user_attr("reason", "not needed: the study has its trials")
            trial.study.stop()
            raise Surplus
        stale.mark(trial)
        value, wall = fit(spec, block, space(trial, n_envs, goal, demos), study_dir(runs_dir, trial.study.study_name),
                          f"trial-{trial.number}", trial)
        return (value, wall) if spec.multi_objective else value

    return run


def fit(spec: TuneSpec, block: loading.Block, sampled: dict, folder: Path, label: str,
        trial: optuna.Trial | None = None) -> tuple[float, float]:
    """Train ``sampled`` over the block on every seed of ``spec``; (mean score, wall seconds).
    With a ``trial``, its first seed reports each evaluation for pruning: by evaluation count, or
    under a time limit by the share of the limit that has passed, so trials are judged at equal
    wall-clock. ``label`` names the config file the seeds' ``command.txt`` retrains."""
    base = block.resolve().hyperparams
    steps = spec.steps or base.n_timesteps
    trial_only: dict = {"n_timesteps": steps, "eval_freq": max(1, steps // spec.evaluations)}
    if spec.minutes:
        trial_only["stop_when"] = {"minutes": spec.minutes}
    cfg = block.resolve(updates=loading.merge(sampled, trial_only))
    trained = layout.resolved(cfg.hyperparams)
    if trial is not None:  # exported as the shipped block with the sampled values: its budget, no time limit
        trial.set_user_attr("config", layout.resolved(block.resolve(updates=sampled).hyperparams))
    folder = folder / "trials"
    folder.mkdir(parents=True, exist_ok=True)
    trial_file = folder / f"{label}.yml"  # what each seed's command.txt retrains
    layout.write_yaml(trial_file, {spec.task: trained})
    start, scores = time.monotonic(), []
    for k in range(spec.seeds):
        shares: dict[int, float] = {}  # the value reported at each pruning step so far
        seed_start = time.monotonic()

        def report(result: EvalResult, step: int, first_seed: bool = k == 0, seed_start: float = seed_start,
                   shares: dict[int, float] = shares) -> None:
            value = score(result, spec.metric)
            if not math.isfinite(result.mean):
                raise Diverged(f"non-finite evaluation return {result.mean} at step {step}")
            if trial is None or not first_seed or spec.multi_objective:
                return
            if spec.minutes:  # pruning steps are shares of the limit, so trials compare at equal wall-clock
                at = min(spec.evaluations, int(spec.evaluations * (time.monotonic() - seed_start) / (60 * spec.minutes)))
            else:
                at = len(shares)
            if at in shares:  # a second evaluation in one share of the limit: the first one counts
                return
            if shares:  # the value at a share is the latest evaluation by then: fill those passed since
                last = max(shares)
                for share in range(last + 1, at):
                    trial.report(shares[last], share)
                    shares[share] = shares[last]
            trial.report(value, at)
            shares[at] = value
            if trial.should_prune():
                raise optuna.TrialPruned(f"pruned at step {step} with {value:.3f}")

        try:
            command = train_command(spec.task, spec.algo, k, folder, config_file=trial_file)
            result = train(spec.task, spec.algo, seed=k, resolved=cfg, quiet=True, runs_dir=folder,
                           on_eval=report, command=command)
        except Diverged as exc:
            reason = f"diverged: NaN or inf in training ({str(exc).splitlines()[0][:160]})"
            if trial is None:
                raise ZooError(f"the shipped config {reason}") from None
            trial.set_user_attr("reason", reason)
            raise optuna.TrialPruned(reason) from None
        if result.interrupted:  # Ctrl-C or SIGTERM stops the study, not only this trial's training
            raise KeyboardInterrupt
        if trial is not None:
            trial.set_user_attr(f"run_seed{k}", str(result.run))
        last = [score(r, spec.metric) for _, r in result.evaluations[-LAST_EVALS:]]
        scores.append(float(np.mean(last)))
    return float(np.mean(scores)), time.monotonic() - start


def baseline(study: optuna.Study, spec: TuneSpec, block: loading.Block, runs_dir: Path) -> dict:
    """The shipped config trained once with the trials' budget and scored as they are, kept in the
    study's user attributes (so every worker and report sees it) unless it is there already."""
    if "baseline" not in study.user_attrs:
        value, wall = fit(spec, block, {}, study_dir(runs_dir, study.study_name), "shipped")
        study.set_user_attr("baseline", {"value": round(value, 4), "wall_s": round(wall, 1)})
        print(f"shipped config: {value:.3f} in {wall:.0f} s", flush=True)
    return study.user_attrs["baseline"]


def _check_same_spec(study: optuna.Study, spec: TuneSpec) -> None:
    """Each attribute is compared only once it is there: a worker that starts while another is
    creating the study can see its task before its algorithm (each is its own storage write)."""
    attrs = study.user_attrs
    made_for = attrs.get("task", spec.task), attrs.get("algo", spec.algo)
    if made_for != (spec.task, spec.algo):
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
    directions: list[Literal["maximize", "minimize"]] = ["maximize", "minimize"] if spec.multi_objective else ["maximize"]
    sampler: optuna.samplers.BaseSampler = optuna.samplers.TPESampler(n_startup_trials=5, multivariate=True, seed=seed)
    if spec.fixed:
        with warnings.catch_warnings():  # experimental since Optuna 2.4, and unchanged since
            warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
            sampler = optuna.samplers.PartialFixedSampler(dict(spec.fixed), sampler)
    study = optuna.create_study(storage=storage, study_name=name, directions=directions,
                                sampler=sampler, pruner=_pruner(spec.pruner, spec.evaluations),
                                load_if_exists=True)
    _check_same_spec(study, spec)
    for key, value in {"task": spec.task, "algo": spec.algo, "metric": spec.metric}.items():
        study.set_user_attr(key, value)
    folder.mkdir(parents=True, exist_ok=True)
    layout.write_yaml(folder / "study.yml", {
        "study": name, "task": spec.task, "algo": spec.algo, "metric": spec.metric,
        "storage": masked(storage_url) if storage_url else runs_dir_relative(folder),
        "multi_objective": spec.multi_objective, **({"minutes_per_trial": spec.minutes} if spec.minutes else {}),
        **({"fixed": dict(spec.fixed)} if spec.fixed else {})})
    return study


def runs_dir_relative(folder: Path) -> str:
    return str(folder / "journal.log")


def done_count(study: optuna.Study) -> int:
    return len(study.get_trials(deepcopy=False, states=DONE))


def print_trial(study: optuna.Study, trial: optuna.trial.FrozenTrial) -> None:
    """One progress line per finished trial."""
    state = trial.state.name.lower()
    value = ", ".join(f"{v:.3f}" for v in trial.values) if trial.values else trial.user_attrs.get("reason", "")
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
    if "baseline" in study.user_attrs:
        head += f"; the shipped config scored {study.user_attrs['baseline']['value']:.4g}"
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
    space = spaces.space_for(algo)  # an algorithm without one (the tabular ones) fails here, in one line
    goal, fixed = tasks.get(spec.task).goal_conditioned, dict(spec.fixed)
    block = loading.block(spec.task, algo)  # so does a task without a config for the algorithm
    resolved = block.resolve().hyperparams  # and a block that does not validate
    demos = isinstance(resolved, Hyperparams) and resolved.demos is not None  # the space samples its share
    spaces.check_fixed(fixed, space, goal, algo.name, demos=demos)
    for values in spec.enqueued:
        spaces.check_fixed(dict(values), space, goal, algo.name, flag="--enqueue", demos=demos)
        clash = [f"{k}={v!r}" for k, v in values if k in fixed and fixed[k] != v]
        if clash:
            raise ZooError(f"--enqueue {', '.join(clash)}: --fix holds {'that' if len(clash) == 1 else 'those'} "
                           f"at another value; drop one of the two")
    heartbeats = storage_url is not None and storage_url.startswith(DB_SCHEMES)
    run_trial = objective(spec, runs_dir, heartbeats, block)
    if spec.metric == "success" and not tasks.get(spec.task).success:
        raise ZooError(f"{spec.task} has no success signal; use --metric return")
    with _quiet_optuna():
        study = open_study(spec, runs_dir, name or f"{spec.task}-{spec.algo}", storage_url, resume,
                           heartbeat, seed)
        if not heartbeats:  # a database fails a dead worker's trials by its heartbeats (zoo.search.storage)
            for number in stale.reclaim(study):
                print(f"trial {number} failed: its worker on this host died; its parameters are queued again",
                      flush=True)
        # once per study, and again when cut short: a rerun of the same command finds them tried
        stale.enqueue(study, [dict(values) for values in spec.enqueued])
        if spec.baseline:
            baseline(study, spec, block, runs_dir)
        remaining = spec.trials - done_count(study)
        if remaining > 0:
            study.optimize(run_trial, timeout=timeout, gc_after_trial=True, catch=(Surplus,),
                           callbacks=[MaxTrialsCallback(spec.trials, states=DONE), print_trial])
    return study
