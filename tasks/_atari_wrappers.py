"""SB3's Atari preprocessing wrappers, made re-creatable from an env's spec (Gymnasium's
``RecordConstructorArgs``, which its checker and ``env.spec`` need), and a life-loss wrapper that
honours a reset seed. Imported only when an Atari task is built: SB3 brings torch with it."""

from __future__ import annotations

from typing import Any, cast

import gymnasium as gym
from stable_baselines3.common import atari_wrappers as sb3


class NoopReset(sb3.NoopResetEnv, gym.utils.RecordConstructorArgs):
    """Up to ``noop_max`` no-ops at the start of a game."""

    def __init__(self, env: gym.Env, noop_max: int = 30) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, noop_max=noop_max)
        sb3.NoopResetEnv.__init__(self, env, noop_max=noop_max)


class EpisodicLife(sb3.EpisodicLifeEnv, gym.utils.RecordConstructorArgs):
    """SB3's ``EpisodicLifeEnv`` ends an episode on a lost life and, on the next reset, plays on
    from there instead of resetting the game. It did that for a reset that asks for a seed too
    (FIRE at the start has stepped it), so ``reset(seed=s)`` twice gave two different games. A seed
    always starts a new game here; resets without one behave as SB3's."""

    def __init__(self, env: gym.Env) -> None:
        gym.utils.RecordConstructorArgs.__init__(self)
        sb3.EpisodicLifeEnv.__init__(self, env)

    def reset(self, **kwargs: Any) -> Any:
        if kwargs.get("seed") is not None:
            self.was_real_done = True
        return super().reset(**kwargs)


class FireReset(sb3.FireResetEnv, gym.utils.RecordConstructorArgs):
    """Press FIRE after a reset, in games that wait for it."""

    def __init__(self, env: gym.Env) -> None:
        gym.utils.RecordConstructorArgs.__init__(self)
        sb3.FireResetEnv.__init__(self, env)


class Warp(sb3.WarpFrame, gym.utils.RecordConstructorArgs):
    """Grey frames of ``width`` x ``height``."""

    def __init__(self, env: gym.Env, width: int = 84, height: int = 84) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, width=width, height=height)
        sb3.WarpFrame.__init__(self, env, width=width, height=height)


class ClipReward(sb3.ClipRewardEnv, gym.utils.RecordConstructorArgs):
    """Rewards clipped to their sign."""

    def __init__(self, env: gym.Env) -> None:
        gym.utils.RecordConstructorArgs.__init__(self)
        sb3.ClipRewardEnv.__init__(self, env)


class MaxAndSkip(sb3.MaxAndSkipEnv, gym.utils.RecordConstructorArgs):
    """Each action repeated for ``skip`` frames, the observation the maximum of the last two."""

    def __init__(self, env: gym.Env, skip: int = 4) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, skip=skip)
        sb3.MaxAndSkipEnv.__init__(self, env, skip=skip)


def preprocess(env: gym.Env, skip: int = 1) -> gym.Env:
    """SB3's ``AtariWrapper`` chain: no-op starts, the max-pooled frame skip where ``skip`` > 1 (ALE
    v5 skips already, so it is 1 there), end of episode on a lost life, FIRE on reset, 84x84 grey
    frames, clipped reward."""
    env = NoopReset(env, noop_max=30)
    env = EpisodicLife(MaxAndSkip(env, skip=skip) if skip > 1 else env)
    if "FIRE" in cast(Any, env.unwrapped).get_action_meanings():  # an ALE env
        env = FireReset(env)
    return ClipReward(Warp(env, width=84, height=84))
