"""Validated config + env -> an SB3 (or SBX) model, resolving every name through ``zoo.config.algos``."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.noise import (
    NormalActionNoise,
    OrnsteinUhlenbeckActionNoise,
)
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
from stable_baselines3.common.vec_env import VecEnv

from tasks import Task
from zoo.config.algos import Algo, activation, replay_buffer
from zoo.config.cadence import cadence
from zoo.config.schema import Hyperparams, algo_kwargs
from zoo.core import bounds
from zoo.core.errors import ZooError
from zoo.learners.sb3 import overlap
from zoo.learners.sb3.conv_layout import channels_last
from zoo.learners.sb3.optim import eager, without_compiler_hooks

SCHEDULES = ("learning_rate", "clip_range", "clip_range_vf")


def schedule(value: float | str) -> float | Callable[[float], float]:
    """``lin_X`` -> ``progress_remaining * X`` (SB3 calls it with 1 at the start, 0 at the end)."""
    if isinstance(value, str):
        start = float(value.removeprefix("lin_"))
        return lambda progress_remaining: progress_remaining * start
    return value


def check_compatible(task: Task, hp: Hyperparams, env: VecEnv) -> None:
    """Refuse combinations SB3 would reject late or silently mis-train, with a line saying why.
    (The action space was checked by ``Algo.check_task`` before any config was read.)"""
    is_dict = isinstance(env.observation_space, spaces.Dict)
    if is_dict and hp.policy != "MultiInputPolicy":
        raise ZooError(f"{task.name} has dict observations: set policy: MultiInputPolicy")
    if hp.replay_buffer_class == "HerReplayBuffer" and not task.goal_conditioned:
        raise ZooError(f"HerReplayBuffer needs a goal-conditioned task; {task.name} is not one")
    if hp.replay_buffer_class == "HerReplayBuffer" and hp.learning_starts is not None:
        horizon = getattr(env.get_attr("spec")[0], "max_episode_steps", None) or 0
        if hp.learning_starts < hp.n_envs * horizon:  # SB3 raises mid-run otherwise
            raise ZooError(f"learning_starts {hp.learning_starts} ends before every one of the {hp.n_envs} envs "
                           f"has finished an episode ({horizon} steps), and HER samples whole episodes: "
                           f"set learning_starts to at least {hp.n_envs * horizon}")


def resolve_kwargs(hp: Hyperparams, env: VecEnv) -> dict[str, Any]:
    """The algorithm constructor's keyword arguments, names resolved to classes."""
    kwargs = algo_kwargs(hp)
    for key in SCHEDULES:
        if key in kwargs and kwargs[key] is not None:
            kwargs[key] = schedule(kwargs[key])
    if kwargs.get("replay_buffer_class"):
        kwargs["replay_buffer_class"] = replay_buffer(kwargs["replay_buffer_class"])
    if kwargs.get("replay_buffer_kwargs") is not None:
        kwargs["replay_buffer_kwargs"] = kwargs["replay_buffer_kwargs"].model_dump(exclude_none=True)
    if hp.updates_per_step is not None:
        kwargs["train_freq"], kwargs["gradient_steps"] = cadence(hp.updates_per_step, hp.n_envs)
    if isinstance(kwargs.get("train_freq"), tuple):
        kwargs["train_freq"] = tuple(kwargs["train_freq"])
    policy_kwargs = hp.policy_kwargs.model_dump(exclude_none=True)
    if "activation_fn" in policy_kwargs:
        policy_kwargs["activation_fn"] = activation(policy_kwargs["activation_fn"], hp.backend)
    if policy_kwargs:
        kwargs["policy_kwargs"] = policy_kwargs
    if hp.noise_type is not None:
        n = (env.action_space.shape or (1,))[-1]
        noise = NormalActionNoise if hp.noise_type == "normal" else OrnsteinUhlenbeckActionNoise
        kwargs["action_noise"] = noise(mean=np.zeros(n), sigma=hp.noise_std * np.ones(n))
    return kwargs


def build_model(algo: Algo, hp: Hyperparams, env: VecEnv, seed: int | None, device: str,
                tensorboard_log: str | None = None) -> BaseAlgorithm:
    """Construct the algorithm; SB3's own argument checks become one-line errors."""
    cls = algo.load_class(hp.backend)
    if hp.backend == "sb3":
        without_compiler_hooks()  # about a second less start-up: no torch._dynamo import (zoo.learners.sb3.optim)
    kwargs = resolve_kwargs(hp, env)
    if algo.off_policy:
        bounds.check_buffer(cls, kwargs, env.observation_space, env.action_space)
    try:
        model = cls(hp.policy, env, seed=seed, device=device, verbose=0,
                    tensorboard_log=tensorboard_log, **kwargs)
    except (AssertionError, ValueError, TypeError) as exc:
        raise ZooError(f"{algo.cls} rejected the config: {str(exc).splitlines()[0] or type(exc).__name__}") \
            from None
    if hp.backend == "sb3":
        eager(model)
        channels_last(model)  # CNN policies: oneDNN's faster conv layout (zoo.learners.sb3.conv_layout)
    if (queue := overlap.find(env)) is not None and isinstance(model, OffPolicyAlgorithm):  # overlap_updates
        overlap.attach(model, queue)
    return model
