"""Building real Gymnasium environments by id, with the packages that register them loaded lazily."""

from __future__ import annotations

from typing import Any, SupportsFloat

import gymnasium as gym

_PLUGINS = {"ALE/": "ale_py", "dm_control/": "shimmy", "Fetch": "gymnasium_robotics",
            "Hand": "gymnasium_robotics", "Adroit": "gymnasium_robotics"}


def make(env_id: str, render_mode: str | None = None, **kwargs: Any) -> gym.Env:
    """``gym.make`` after registering the plug-in package that provides ``env_id``.

    Heavy simulators (ALE, dm_control, Gymnasium-Robotics) are imported only when one of their
    tasks is built, so ``zoo tasks`` and ``zoo --help`` start quickly.
    """
    for prefix, module in _PLUGINS.items():
        if env_id.startswith(prefix):
            gym.register_envs(__import__(module))
    return gym.make(env_id, render_mode=render_mode, **kwargs)


class SuccessInfo(gym.Wrapper):
    """Report a task's own success flag under the standard ``info["is_success"]`` key.

    Adroit envs say ``info["success"]``; SB3's callbacks and our evaluation read ``is_success``.
    """

    def __init__(self, env: gym.Env, key: str) -> None:
        super().__init__(env)
        self._key = key

    def step(self, action: Any) -> tuple[Any, SupportsFloat, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        info["is_success"] = float(bool(info.get(self._key, False)))
        return obs, reward, terminated, truncated, info
