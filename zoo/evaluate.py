"""Deterministic evaluation of SB3 models on the true (unshaped, unclipped, unnormalised) return,
and loading a run's saved SB3 model back."""

from __future__ import annotations

from typing import Any

from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.vec_env import VecEnv

from zoo import runs
from zoo.algos import get_algo
from zoo.errors import ZooError
from zoo.results import EvalResult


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
