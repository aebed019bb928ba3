"""Deterministic evaluation on the true (unshaped, unclipped, unnormalised) return."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.vec_env import VecEnv

import tasks
from zoo import runs
from zoo.algos import TABULAR_NAMES, get_algo
from zoo.envs import make_vec_env
from zoo.errors import ZooError


@dataclass(frozen=True)
class EvalResult:
    """Returns of whole episodes as the ``Monitor`` on the real env saw them."""

    returns: tuple[float, ...]
    lengths: tuple[int, ...]
    successes: tuple[float, ...]

    @property
    def mean(self) -> float:
        return float(np.mean(self.returns))

    @property
    def std(self) -> float:
        return float(np.std(self.returns))

    @property
    def success_rate(self) -> float:
        return float(np.mean(self.successes)) if self.successes else math.nan

    def line(self) -> str:
        text = f"return {self.mean:.2f} ± {self.std:.2f} over {len(self.returns)} episodes"
        return text + (f", success {self.success_rate:.2f}" if self.successes else "")


def evaluate(model: BaseAlgorithm, env: VecEnv, episodes: int, deterministic: bool = True) -> EvalResult:
    """Run ``episodes`` whole episodes; success is ``info["is_success"]`` at each episode's end."""
    successes: list[float] = []

    def on_step(local: dict[str, Any], _: dict[str, Any]) -> None:
        info = local["info"]
        if local["done"] and "episode" in info and "is_success" in info:
            successes.append(float(info["is_success"]))

    returns, lengths = evaluate_policy(model, env, n_eval_episodes=episodes, deterministic=deterministic,
                                       return_episode_rewards=True, callback=on_step, warn=False)
    return EvalResult(tuple(map(float, returns)), tuple(map(int, lengths)), tuple(successes))


def load_model(spec: runs.RunSpec, env: VecEnv | None = None, which: str = runs.MODEL) -> BaseAlgorithm:
    """Load a run's saved model; a missing or unreadable file is a ZooError."""
    path = spec.path / which
    if not path.is_file():
        raise ZooError(f"{spec.path} has no {which}; the run may not have saved a model yet")
    cls = get_algo(spec.algo).load_class(spec.hyperparams.backend)  # the backend that trained it
    try:
        return cls.load(str(path), env=env, device="auto")
    except Exception as exc:  # SB3 raises zip, pickle, torch and key errors for bad files
        raise ZooError(f"{path} could not be loaded ({type(exc).__name__}); the file is corrupt or "
                       f"not a {spec.algo} model: retrain or pick another run") from None


def evaluate_run(path: Path, episodes: int, which: str = runs.MODEL, seed: int | None = None) -> EvalResult:
    """Rebuild a run's environment from its folder alone and evaluate its saved model."""
    spec = runs.load_run(path)
    task = tasks.get(spec.task)
    if spec.algo in TABULAR_NAMES:
        from zoo.tabular_run import evaluate_table, load_table

        return evaluate_table(spec.task, load_table(path), episodes,
                              seed if seed is not None else spec.seed + 20_000, spec.algo)[0]
    stats = runs.stats_file(path, which)
    if spec.hyperparams.normalize and not stats.is_file():
        todo = (" (runs made before it was saved with best_model.zip); evaluate model.zip instead (no --best), "
                "or retrain" if which == runs.BEST_MODEL else "; retrain it")
        raise ZooError(f"{path} normalises observations but has no {stats.name}{todo}")
    env = make_vec_env(task, spec.hyperparams, seed=seed if seed is not None else spec.seed + 20_000,
                       n_envs=1, training=False, stats=stats if spec.hyperparams.normalize else None)
    try:
        # HER models need the env at load time (the buffer is rebuilt around it)
        model = load_model(spec, env=env, which=which)
        return evaluate(model, env, episodes)
    finally:
        env.close()
