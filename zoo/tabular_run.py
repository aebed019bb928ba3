"""Tabular algorithms through the same CLI and run folders as SB3: ``zoo train mine-field --algo
q-learning`` writes config.yml, the learned table (``q_table.npy``, NumPy's own format, loaded
without pickle), evaluations.csv (true and shaped return) and status.yml; ``zoo eval`` rolls the
greedy policy out on fresh episodes."""

from __future__ import annotations

import csv
import io
import time
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import Field, ValidationError

import tasks
from tasks._gym import TrueReward
from tasks.grids import mdp_of
from tasks.shaping import Shaped, shaped_rewards
from zoo import config, runs
from zoo.alarm import HackingAlarm
from zoo.config import ShapingConfig, _Strict
from zoo.errors import ZooError, nearest
from zoo.evaluate import EvalResult
from zoo.tabular import LEARNERS, SOLVERS, TABULAR, Exploration, Learner, greedy, optimal_policy, q_values

Q_TABLE = "q_table.npy"


class ExplorationConfig(_Strict):
    kind: Literal["epsilon", "decay", "softmax"] = "decay"
    epsilon: Annotated[float, Field(ge=0, le=1)] = 1.0
    epsilon_final: Annotated[float, Field(ge=0, le=1)] = 0.0
    decay_fraction: Annotated[float, Field(gt=0, le=1)] = 0.7
    temperature: Annotated[float, Field(gt=0)] = 1.0


class TabularHyperparams(_Strict):
    """One task's block in ``hyperparams/<tabular algo>.yml``."""

    n_timesteps: Annotated[int, Field(gt=0)] = 1
    alpha: Annotated[float, Field(gt=0, le=1)] = 0.5
    gamma: Annotated[float, Field(gt=0, le=1)] | None = None  # default: the task's own
    n: Annotated[int, Field(gt=0)] = 3
    lam: Annotated[float, Field(ge=0, le=1)] = 0.8
    exploration: ExplorationConfig = ExplorationConfig()
    eval_freq: Annotated[int, Field(gt=0)] = 5_000
    eval_episodes: Annotated[int, Field(gt=0)] = 10
    shaping: ShapingConfig | None = None


def is_tabular(algo: str | None) -> bool:
    return algo in TABULAR


def load_config(task: str, algo: str, overrides: list[str], file: Path | None = None) -> TabularHyperparams:
    if file is None:
        path, blocks = config.find_blocks(task, algo)
    else:
        path, blocks = file, config.read_yaml(file) if file.exists() else {}
    if not isinstance(blocks, dict) or task not in blocks:
        raise ZooError(f"no {algo} config for task {task!r} in {path}; tabular algorithms run on the "
                       f"grid worlds: {', '.join(t.name for t in tasks.all_tasks() if t.family == 'grid')}")
    return validate(config.apply_overrides(blocks[task] or {}, overrides, TabularHyperparams),
                     f"{path.name}: {task}")


def validate(block: Any, where: str) -> TabularHyperparams:
    if not isinstance(block, dict):
        raise ZooError(f"{where}: expected a mapping of hyperparameters")
    for key in block:
        if key not in TabularHyperparams.model_fields:
            raise ZooError(f"{where}: unknown key {key!r}{nearest(key, TabularHyperparams.model_fields)}")
    try:
        return TabularHyperparams.model_validate(block)
    except ValidationError as exc:
        err = exc.errors()[0]
        raise ZooError(f"{where}: {'.'.join(map(str, err['loc']))}: {err['msg']} "
                       f"(got {err.get('input')!r})") from None


def make_env(task: str, hp: TabularHyperparams, gamma: float):
    from stable_baselines3.common.monitor import Monitor

    env = tasks.get(task).make(monitor=lambda e: TrueReward(Monitor(e)))
    if hp.shaping is not None:
        env = Shaped(env, hp.shaping.to_shaping(), gamma)
    return env


def evaluate_table(task: str, Q: np.ndarray, episodes: int, seed: int,
                   algo: str | None = None) -> tuple[EvalResult, float]:
    """Greedy rollouts on the unshaped env: true returns; and the mean shaped return if shaped.

    A solver's table is exact, so its ties are real: the policy breaks them toward finishing
    (``optimal_policy``; on the chain, "stay" and "go" are worth the same at gamma 1). A learner's
    table is evaluated with the plain greedy argmax, without the model."""
    env = tasks.get(task).make()
    pi = optimal_policy(mdp_of(task), Q) if algo in SOLVERS else greedy(Q)
    returns, lengths = [], []
    for k in range(episodes):
        s, _ = env.reset(seed=seed + k)
        total, steps, done = 0.0, 0, False
        while not done:
            s, r, terminated, truncated, _ = env.step(int(pi[s]))
            total, steps, done = total + float(r), steps + 1, terminated or truncated
        returns.append(total)
        lengths.append(steps)
    return EvalResult(tuple(returns), tuple(lengths), ()), float(np.mean(returns))


def train_tabular(task_name: str, algo: str, steps: int | None, seed: int, runs_dir: Path,
                  overrides: list[str], quiet: bool, argv: list[str] | None,
                  config_file: Path | None = None):
    from zoo.train import STATUS, TrainResult

    task = tasks.get(task_name)
    if task.family != "grid":
        raise ZooError(f"{algo} is tabular: it runs on the grid worlds, not {task.name}")
    hp = load_config(task.name, algo, overrides, config_file)
    if steps is not None:
        hp = hp.model_copy(update={"n_timesteps": steps})
    mdp = mdp_of(task.name)
    gamma = hp.gamma if hp.gamma is not None else mdp.gamma
    run = runs.new_run_dir(runs_dir, task.name, algo, seed)
    data = hp.model_dump(mode="json", exclude_none=True)
    runs.write_yaml(run / runs.CONFIG, {"task": task.name, "algo": algo, "seed": seed, "hyperparams": data})
    runs.write_text(run / "command.txt", " ".join(argv or ["zoo", "train", task.name, "--algo", algo]) + "\n")
    rows: list[dict] = []
    alarm = HackingAlarm(run, hp.shaping.alarm_window) if hp.shaping else None
    start = time.monotonic()
    training_returns: list[float] = []

    def record(step: int, Q: np.ndarray) -> None:
        result, _ = evaluate_table(task.name, Q, hp.eval_episodes, seed + 20_000, algo)
        shaped = float(np.mean(training_returns[-20:])) if training_returns else float("nan")
        rows.append({"timesteps": step, "mean_return": result.mean, "std_return": result.std,
                     "success_rate": "", "episodes": len(result.returns),
                     "wall_s": round(time.monotonic() - start, 3),
                     "shaped_return": round(shaped, 4) if hp.shaping else ""})
        if alarm is not None and np.isfinite(shaped):
            alarm.update(step, shaped, result.mean)
        if not quiet:
            print(f"eval @ {step:>9,d} steps: {result.line()}", flush=True)

    if algo in SOLVERS:
        R = shaped_rewards(mdp, hp.shaping.to_shaping(), gamma) if hp.shaping else None
        V, _ = SOLVERS[algo](mdp, R=R, gamma=gamma)
        Q = q_values(mdp, V, R, gamma)
        record(0, Q)
    else:
        env = make_env(task.name, hp, gamma)
        next_eval = [hp.eval_freq]

        def hook(step: int, Q: np.ndarray) -> None:
            training_returns.append(float(env_returns.pop()) if env_returns else float("nan"))
            if step >= next_eval[0] or step >= hp.n_timesteps:
                next_eval[0] += hp.eval_freq
                record(step, Q)

        env_returns: list[float] = []
        env = _EpisodeReturns(env, env_returns)
        e = hp.exploration
        learner = Learner(steps=hp.n_timesteps, alpha=hp.alpha, gamma=gamma, n=hp.n, lam=hp.lam,
                          explore=Exploration(e.kind, e.epsilon, e.epsilon_final, e.decay_fraction,
                                              e.temperature))
        Q = LEARNERS[algo](env, learner, seed=seed, hook=hook)
    with runs.atomic_path(run / Q_TABLE) as tmp, tmp.open("wb") as fh:
        np.save(fh, Q, allow_pickle=False)
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=list(rows[0]))
    writer.writeheader()
    writer.writerows(rows)
    runs.write_text(run / runs.EVALUATIONS, buf.getvalue())
    runs.write_yaml(run / STATUS, {"status": "finished", "steps": rows[-1]["timesteps"]})
    final, _ = evaluate_table(task.name, Q, hp.eval_episodes, seed + 20_000, algo)
    return TrainResult(run=run, steps=int(rows[-1]["timesteps"]), final=final, interrupted=False)


class _EpisodeReturns:
    """Collects the (shaped) return of every training episode for the alarm, passing all else."""

    def __init__(self, env, sink: list[float]) -> None:
        self._env, self._sink, self._total = env, sink, 0.0

    def __getattr__(self, name: str):
        return getattr(self._env, name)

    def reset(self, **kwargs):
        self._total = 0.0
        return self._env.reset(**kwargs)

    def step(self, action):
        obs, r, terminated, truncated, info = self._env.step(action)
        self._total += float(r)
        if terminated or truncated:
            self._sink.append(self._total)
        return obs, r, terminated, truncated, info


def load_table(run: Path) -> np.ndarray:
    path = run / Q_TABLE
    if not path.is_file():
        raise ZooError(f"{run} has no {Q_TABLE}; the run may not have finished")
    try:
        return np.load(path, allow_pickle=False)
    except (ValueError, OSError) as exc:
        raise ZooError(f"{path} could not be loaded ({type(exc).__name__}); retrain the run") from None
