"""Building real Gymnasium environments by id, with the packages that register them loaded lazily."""

from __future__ import annotations

import contextlib
import io
import sys
from collections.abc import Callable
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np

from tasks._joint_reads import index_joint_reads
from tasks.extras import need


def _ale():
    need("ale_py", "the Atari tasks")
    import ale_py

    return ale_py


def _shimmy():
    need("dm_control", "the dm_control tasks")
    need("shimmy", "the dm_control tasks")
    import shimmy

    return shimmy


_notices: dict[str, str] = {}  # what a plug-in printed when imported, shown only where it applies


def _robotics():
    """Gymnasium-Robotics prints a notice about its Adroit dense rewards on import (through
    farama-notifications); it is kept here and shown for the Adroit tasks only, not for every Fetch
    and Shadow-hand run."""
    if "gymnasium_robotics" not in sys.modules:
        printed = io.StringIO()
        with contextlib.redirect_stderr(printed):
            import gymnasium_robotics  # noqa: F401
        _notices["Adroit"] = printed.getvalue()
    return sys.modules["gymnasium_robotics"]


# env-id prefix -> the package that registers it (imported explicitly, never by a name from input)
_PLUGINS = {"ALE/": _ale, "dm_control/": _shimmy, "Fetch": _robotics, "Hand": _robotics,
            "Adroit": _robotics}


def make(env_id: str, render_mode: str | None = None, render_size: tuple[int, int] | None = None,
         **kwargs: Any) -> gym.Env:
    """``gym.make`` after registering the plug-in package that provides ``env_id``.

    Heavy simulators (ALE, dm_control, Gymnasium-Robotics) are imported only when one of their
    tasks is built. ``render_size`` (width, height) asks MuJoCo-based envs to render offscreen at
    that size, without shadows or reflections where the env lets us say so (several times faster
    on a CPU); ALE frames keep the console's own 160x210. Fetch and Shadow-hand envs read their
    joints through addresses found once (``tasks._joint_reads``: the same observations, faster).
    """
    for prefix, plugin in _PLUGINS.items():
        if env_id.startswith(prefix):
            gym.register_envs(plugin())
        if env_id.startswith(prefix) and _notices.get(prefix):
            print(_notices.pop(prefix), end="", file=sys.stderr)  # once a process
    if render_mode and render_size and not env_id.startswith("ALE/"):
        width, height = render_size
        if env_id.startswith("dm_control/"):
            kwargs["render_kwargs"] = {"width": width, "height": height,
                                       "render_flag_overrides": {"shadow": False, "reflection": False}}
        elif env_id != "CartPole-v1":
            kwargs.update(width=width, height=height)
    return index_joint_reads(gym.make(env_id, render_mode=render_mode, **kwargs))


class SuccessInfo(gym.Wrapper, gym.utils.RecordConstructorArgs):
    """Report a task's own success flag under the standard ``info["is_success"]`` key.

    Adroit envs say ``info["success"]``; SB3's callbacks and our evaluation read ``is_success``.
    Its arguments are recorded so that the env can be re-created from its spec.
    """

    def __init__(self, env: gym.Env, key: str) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, key=key)
        super().__init__(env)
        self._key = key

    def step(self, action: Any) -> tuple[Any, SupportsFloat, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        info["is_success"] = float(bool(info.get(self._key, False)))
        return obs, reward, terminated, truncated, info


class GoalEnvInterface(gym.Wrapper, gym.utils.RecordConstructorArgs):
    """The outermost wrapper of a goal-conditioned task: ``compute_reward`` (HER's relabelling)
    reachable on the env itself. Gymnasium 1.x wrappers no longer forward attributes, so without it
    only ``env.unwrapped.compute_reward`` works and SB3's ``check_env`` fails on every goal task.
    The step reward comes out as a Python float (HandReach gives a NumPy float32)."""

    def __init__(self, env: gym.Env) -> None:
        gym.utils.RecordConstructorArgs.__init__(self)
        super().__init__(env)

    def step(self, action: Any) -> tuple[Any, SupportsFloat, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        return obs, float(reward), terminated, truncated, info

    def compute_reward(self, achieved_goal: Any, desired_goal: Any, info: Any) -> Any:
        # the nearest wrapper that defines it (a reward variant: GoalDistanceReward), else the env's own
        return self.env.get_wrapper_attr("compute_reward")(achieved_goal, desired_goal, info)


def euclidean_gap(achieved_goal: Any, desired_goal: Any, dims: tuple[int, ...] | None = None) -> Any:
    """Metres between achieved and desired goal over the goal coordinates ``dims`` (all when None)."""
    gap = np.asarray(achieved_goal) - np.asarray(desired_goal)
    if dims is not None:
        gap = gap[..., list(dims)]
    return np.linalg.norm(gap, axis=-1)


class GoalDistanceReward(gym.Wrapper, gym.utils.RecordConstructorArgs):
    """The task's reward minus ``weight`` times the ``distance`` between achieved and desired goal
    (metres over all goal coordinates unless told otherwise): the sparse goal stays what success
    means, and every step towards it pays. A function of the two goals only, so HER relabels it as
    it relabels the sparse reward."""

    def __init__(self, env: gym.Env, weight: float,
                 distance: Callable[[Any, Any], Any] = euclidean_gap) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, weight=weight, distance=distance)
        super().__init__(env)
        self.weight, self.distance = weight, distance

    def _penalty(self, achieved_goal: Any, desired_goal: Any) -> Any:
        return self.weight * self.distance(achieved_goal, desired_goal)

    def compute_reward(self, achieved_goal: Any, desired_goal: Any, info: Any) -> Any:
        inner = self.env.get_wrapper_attr("compute_reward")  # the env's own, or another distance term's
        return inner(achieved_goal, desired_goal, info) - self._penalty(achieved_goal, desired_goal)

    def step(self, action: Any) -> tuple[Any, SupportsFloat, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)  # the env's, less any inner term
        reward = float(reward - self._penalty(obs["achieved_goal"], obs["desired_goal"]))
        return obs, reward, terminated, truncated, info


class GoalKind(gym.Wrapper, gym.utils.RecordConstructorArgs):
    """``info["goal_kind"]``: the kind of goal this episode asks for, named at reset by the task's
    ``goal_kind(env, desired_goal)`` (which finger meets the thumb; on the table or how high), so an
    evaluation can say which goals a policy misses."""

    def __init__(self, env: gym.Env, kind_of: Callable[[gym.Env, Any], str]) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, kind_of=kind_of)
        super().__init__(env)
        self._kind_of, self._kind = kind_of, ""

    def reset(self, **kwargs: Any) -> tuple[Any, dict[str, Any]]:
        obs, info = self.env.reset(**kwargs)
        self._kind = self._kind_of(self.env.unwrapped, obs["desired_goal"])
        info["goal_kind"] = self._kind
        return obs, info

    def step(self, action: Any) -> tuple[Any, SupportsFloat, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        info["goal_kind"] = self._kind
        return obs, reward, terminated, truncated, info


class TrueReward(gym.Wrapper):
    """Copy the real env's reward into ``info["reward_true"]`` before any preprocessing or shaping
    changes it, so per-step logs and evaluations can always see the task's own reward."""

    def step(self, action: Any) -> tuple[Any, SupportsFloat, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        info["reward_true"] = float(reward)
        return obs, reward, terminated, truncated, info


def fast_offscreen(env: gym.Env) -> None:
    """Turn shadows and reflections off in a MuJoCo env's offscreen viewer (call after the first
    ``render()``, which creates it): about 10x faster frames on a CPU (Mesa)."""
    renderer = getattr(env.unwrapped, "mujoco_renderer", None)
    viewer = getattr(renderer, "viewer", None)
    if viewer is not None and hasattr(viewer, "scn"):
        import mujoco

        viewer.scn.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
        viewer.scn.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
