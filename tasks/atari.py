"""Pixel tasks on the Arcade Learning Environment (v5) with the usual Atari preprocessing.

``ALE/*-v5`` already repeats each action for 4 frames (with sticky actions), so SB3's
``AtariWrapper`` chain is built without its frame skip: skipping again would act every 16 frames.
The 4-frame stack is applied by the vectorised env (``Task.frame_stack``).
"""

from __future__ import annotations

from functools import partial

import gymnasium as gym

from tasks import _gym
from tasks.registry import Task, register


def _preprocess(env: gym.Env) -> gym.Env:
    """84x84 grey frames, no-op starts, FIRE on reset, end of episode on a lost life, clipped reward."""
    from tasks._atari_wrappers import preprocess

    return preprocess(env)


for name, game, what in [
    ("pong", "Pong", "Atari Pong from pixels"),
    ("breakout", "Breakout", "Atari Breakout from pixels"),
]:
    env_id = f"ALE/{game}-v5"
    register(Task(
        name=name, family="pixels", env_id=env_id, default_algo="ppo",
        builder=partial(_gym.make, env_id), preprocess=_preprocess, frame_stack=4,
        description=f"{what} (84x84 grey, 4-frame stack)",
    ))
