"""Fetch arm tasks (Gymnasium-Robotics v4): goal-conditioned, sparse reward unless ``dense``."""

from __future__ import annotations

from functools import partial

import gymnasium as gym

from tasks import _gym
from tasks.registry import Task, register


def _build(base: str, render_mode: str | None = None, render_size: tuple[int, int] | None = None,
           dense: bool = False) -> gym.Env:
    return _gym.make(f"{base}{'Dense' if dense else ''}-v4", render_mode=render_mode,
                     render_size=render_size)


for name, base, what in [
    ("fetch-reach", "FetchReach", "move the gripper to a target point"),
    ("fetch-push", "FetchPush", "push a block to a target on the table"),
    ("fetch-slide", "FetchSlide", "slide a puck to a target out of reach"),
    ("fetch-pick-place", "FetchPickAndPlace", "pick a block up and place it at a target, maybe in the air"),
]:
    register(Task(
        name=name, family="arm", env_id=f"{base}-v4", default_algo="sac",
        builder=partial(_build, base),
        options={"dense": False}, success=True, goal_conditioned=True, description=what,
    ))
