"""DeepMind Control Suite tasks through the maintained Gymnasium bridge (shimmy).

Observations are dicts of arrays in dm_control; they are flattened to one float32 vector so that
MLP policies apply directly.
"""

from __future__ import annotations

from functools import partial
from typing import Any

import gymnasium as gym
import numpy as np

from tasks import _gym
from tasks.registry import Task, register


def _build(env_id: str, render_mode: str | None = None, render_size: tuple[int, int] | None = None,
           **kwargs: Any) -> gym.Env:
    env = _gym.make(env_id, render_mode=render_mode, render_size=render_size or (240, 240), **kwargs)
    env = gym.wrappers.FlattenObservation(env)
    space = gym.spaces.Box(-np.inf, np.inf, env.observation_space.shape, np.float32)
    return gym.wrappers.TransformObservation(env, _to_float32, space)


def _to_float32(obs: np.ndarray) -> np.ndarray:
    return obs.astype(np.float32)


for name, domain_task, family, what in [
    ("cartpole-swingup", "cartpole-swingup", "cart-pole", "swing a pole up from hanging, then balance"),
    ("walker-walk", "walker-walk", "locomotion", "planar walker, walk at 1 m/s"),
    ("cheetah-run", "cheetah-run", "locomotion", "planar cheetah, run as fast as possible"),
]:
    env_id = f"dm_control/{domain_task}-v0"
    register(Task(
        name=name, family=family, env_id=env_id, default_algo="sac",
        builder=partial(_build, env_id),
        description=f"dm_control: {what}, 1000 steps",
    ))
