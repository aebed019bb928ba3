"""Fetch arm tasks (Gymnasium-Robotics v4): goal-conditioned, sparse reward unless ``dense``."""

from __future__ import annotations

from functools import partial

import gymnasium as gym
import numpy as np

from tasks import _gym
from tasks.registry import Task, register, reward_weight


def _build(base: str, render_mode: str | None = None, render_size: tuple[int, int] | None = None,
           dense: bool = False, distance_reward: float = 0.0, lift_reward: float = 0.0) -> gym.Env:
    to_target = reward_weight("distance_reward", distance_reward, "per metre between the object and its target")
    lift = reward_weight("lift_reward", lift_reward, "per metre of height between block and target")
    env = _gym.make(f"{base}{'Dense' if dense else ''}-v4", render_mode=render_mode, render_size=render_size)
    if to_target:  # the sparse reward plus w times the env's dense one (minus the metres to go)
        env = _gym.GoalDistanceReward(env, to_target)
    if lift:  # the Real Robot Challenge 2021 winners' reward: sparse in x and y, dense in height
        env = _gym.GoalDistanceReward(env, lift, partial(_gym.euclidean_gap, dims=(2,)))
    return env


def lift_goal_kind(env: gym.Env, goal: np.ndarray) -> str:
    """Where a FetchPickAndPlace target is: ``on the table`` (half of them) or in the air, in bands
    of 15 cm above it (``air 0-15 cm``, ``air 15-30 cm``, ``air 30-45 cm``; heights are uniform up to 45 cm)."""
    height = float(goal[2]) - float(env.height_offset)
    if height < 1e-6:
        return "on the table"
    band = min(int(height // 0.15), 2) * 15
    return f"air {band}-{band + 15} cm"


for name, base, what in [
    ("fetch-reach", "FetchReach", "move the gripper to a target point"),
    ("fetch-push", "FetchPush", "push a block to a target on the table"),
    ("fetch-slide", "FetchSlide", "slide a puck to a target out of reach"),
    ("fetch-pick-place", "FetchPickAndPlace", "pick a block up and place it at a target, maybe in the air"),
]:
    register(Task(
        name=name, family="arm", env_id=f"{base}-v4", default_algo="sac",
        builder=partial(_build, base),
        options={"dense": False, **({} if name == "fetch-reach" else {"distance_reward": 0.0}),
                 **({"lift_reward": 0.0} if name == "fetch-pick-place" else {})},
        success=True, goal_conditioned=True, description=what,
        goal_kind=lift_goal_kind if name == "fetch-pick-place" else None,
    ))
