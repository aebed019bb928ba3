"""Pixel tasks on the Arcade Learning Environment (v5) with the usual Atari preprocessing.

``ALE/*-v5`` already repeats each action for 4 frames (with sticky actions), so SB3's
``AtariWrapper`` chain is built without its frame skip: skipping again would act every 16 frames.
The 4-frame stack is applied by the vectorised env (``Task.frame_stack``).

``protocol: noframeskip-v4`` builds the protocol most published Atari numbers use (RL Zoo's and
CleanRL's ``*NoFrameskip-v4``): the emulator steps one frame at a time with no sticky actions, and
SB3's max-pooled skip of 4 (``MaxAndSkipEnv``) repeats each action, in ``AtariWrapper``'s order.
"""

from __future__ import annotations

from functools import partial

import gymnasium as gym

from tasks import _gym
from tasks.registry import Task, TaskError, register

PROTOCOLS = {"v5": {}, "noframeskip-v4": {"frameskip": 1, "repeat_action_probability": 0.0}}


def _atari(env_id: str, render_mode: str | None = None, render_size: tuple[int, int] | None = None,
           protocol: str = "v5") -> gym.Env:
    if protocol not in PROTOCOLS:
        raise TaskError(f"Atari task option protocol must be one of {', '.join(PROTOCOLS)}, got {protocol!r}")
    return _gym.make(env_id, render_mode=render_mode, render_size=render_size, **PROTOCOLS[protocol])


def _preprocess(env: gym.Env) -> gym.Env:
    """84x84 grey frames, no-op starts, FIRE on reset, end of episode on a lost life, clipped reward;
    the max-pooled skip of 4 where the emulator steps single frames (``noframeskip-v4``)."""
    from tasks._atari_wrappers import preprocess

    spec = env.unwrapped.spec
    return preprocess(env, skip=4 if spec is not None and spec.kwargs.get("frameskip") == 1 else 1)


for name, game, what in [
    ("pong", "Pong", "Atari Pong from pixels"),
    ("breakout", "Breakout", "Atari Breakout from pixels"),
]:
    env_id = f"ALE/{game}-v5"
    register(Task(
        name=name, family="pixels", env_id=env_id, default_algo="ppo",
        builder=partial(_atari, env_id), options={"protocol": "v5"}, preprocess=_preprocess, frame_stack=4,
        description=f"{what} (84x84 grey, 4-frame stack)",
    ))
