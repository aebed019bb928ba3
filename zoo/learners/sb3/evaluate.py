"""Deterministic evaluation of SB3 models on the true (unshaped, unclipped, unnormalised) return,
and loading a run's saved SB3 model back."""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any, cast

from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.vec_env import VecEnv

import tasks
from zoo.config.algos import get_algo
from zoo.core.errors import ZooError
from zoo.core.results import EvalResult
from zoo.learners.sb3.envs import make_vec_env
from zoo.learners.sb3.model import build_model
from zoo.runs import layout, weights


def evaluate(model: BaseAlgorithm, env: VecEnv, episodes: int, deterministic: bool = True) -> EvalResult:
    """Run ``episodes`` whole episodes; success is ``info["is_success"]`` at each episode's end, and
    its kind of goal ``info["goal_kind"]`` where the task names one (``tasks.Task.goal_kind``)."""
    successes: list[float] = []
    kinds: list[str] = []

    def on_step(local: dict[str, Any], _: dict[str, Any]) -> None:
        info = local["info"]
        if local["done"] and "episode" in info and "is_success" in info:
            successes.append(float(info["is_success"]))
            if "goal_kind" in info:
                kinds.append(info["goal_kind"])

    returns, lengths = cast(tuple[list[float], list[int]],  # what return_episode_rewards gives
                            evaluate_policy(model, env, n_eval_episodes=episodes, deterministic=deterministic,
                                            return_episode_rewards=True, callback=on_step, warn=False))
    return EvalResult(tuple(map(float, returns)), tuple(map(int, lengths)), tuple(successes),
                      tuple(kinds) if len(kinds) == len(successes) else ())


def load_model(spec: layout.RunSpec, env: VecEnv, which: str = layout.MODEL, device: str = "auto",
               run: Path | None = None) -> BaseAlgorithm:
    """Rebuild the run's model from its config and put the saved weights in, reading the file as
    data only (``zoo.runs.weights``); a missing, unreadable or pickle-only file is a ZooError. ``run`` is
    the run folder to name in messages (``spec.path`` may be one of its checkpoints)."""
    path = spec.path / which
    if not path.is_file():
        raise ZooError(f"{spec.path} has no {which}; the run may not have saved a model yet")
    algo = get_algo(spec.algo)
    with warnings.catch_warnings():  # PPO's mini-batch advice concerns training envs, not this one
        warnings.simplefilter("ignore", UserWarning)
        # no seed: SB3 would reseed ``env`` with it, replacing the fresh episodes the caller chose
        model = build_model(algo, spec.deep, env, None, device)
    put_weights(model, spec, which, run)
    return model


def put_weights(model: BaseAlgorithm, spec: layout.RunSpec, which: str = layout.MODEL, run: Path | None = None) -> None:
    """Load the run's saved ``which`` into ``model``, built from a config of the same networks."""
    path = spec.path / which
    try:
        weights.load_weights(model, path, run or spec.path)
    except weights.Unsafe:
        raise
    except Exception as exc:  # zip, torch weights-only, msgpack and state-dict errors for bad files
        raise ZooError(f"{path} could not be loaded ({type(exc).__name__}: {str(exc).splitlines()[0][:120]}); "
                       f"the file is corrupt or not the {spec.algo} model its config.yml describes: "
                       f"retrain or pick another run") from None


def load_for_rollout(spec: layout.RunSpec, which: Path, stats: Path | None) -> BaseAlgorithm:
    """The model file ``which`` of the run (its ``model.zip`` or a snapshot), built against a throw-away
    evaluation env of the task with the statistics ``stats``, for code that steps envs of its own."""
    probe = make_vec_env(tasks.get(spec.task), spec.deep, spec.seed, n_envs=1, training=False,
                         stats=stats)
    try:
        return load_model(spec, env=probe, which=str(which.relative_to(spec.path)))
    finally:
        probe.close()
