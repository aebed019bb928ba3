"""Fetch arm tasks (Gymnasium-Robotics v4): goal-conditioned, sparse reward unless ``dense``."""

from __future__ import annotations

from functools import partial
from typing import Any

import gymnasium as gym
import numpy as np

from tasks import _gym
from tasks.registry import Task, TaskError, register, reward_weight

# the block's half-width: a finger joint at this opening touches its side
BLOCK_HALF_WIDTH = 0.025
FINGERS = ("robot0:l_gripper_finger_joint", "robot0:r_gripper_finger_joint")
CLOSE = np.array([0.0, 0.0, 0.0, -1.0])  # stay put, close the gripper


class GraspStart(gym.Wrapper):
    """Begins a share of episodes with the block already held between the fingers, where the
    gripper starts: the HER paper's device for its pick-and-place task (Andrychowicz et al. 2017:
    half of the training episodes begin from a state with the box grasped), so that lifting, and
    the targets in the air that HER's relabelled goals otherwise never include, are seen from the
    first episodes. The goal is the env's own; a training-only option (``Task.training_only``)."""

    def __init__(self, env: gym.Env, share: float) -> None:
        super().__init__(env)
        self.share = share

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        base = self.env.unwrapped
        if base.np_random.uniform() >= self.share:
            return obs, info
        utils, model, data = base._utils, base.model, base.data
        block = utils.get_joint_qpos(model, data, "object0:joint").copy()
        block[:3] = utils.get_site_xpos(model, data, "robot0:grip")
        utils.set_joint_qpos(model, data, "object0:joint", block)
        for finger in FINGERS:  # a hair inside the block's faces, so the contacts grip it
            utils.set_joint_qpos(model, data, finger, BLOCK_HALF_WIDTH - 0.001)
        base._mujoco.mj_forward(model, data)
        for _ in range(3):  # the env's own closing action takes hold before the first observation
            base._set_action(CLOSE)
            base._mujoco_step(CLOSE)
        return base._get_obs(), info


def _build(base: str, render_mode: str | None = None, render_size: tuple[int, int] | None = None,
           dense: bool = False, distance_reward: float = 0.0, lift_reward: float = 0.0,
           grasp_start: float = 0.0) -> gym.Env:
    to_target = reward_weight("distance_reward", distance_reward, "per metre between the object and its target")
    lift = reward_weight("lift_reward", lift_reward, "per metre of height between block and target")
    if not 0.0 <= grasp_start <= 1.0:
        raise TaskError(f"task option grasp_start is the share of training episodes begun with the block "
                        f"grasped, from 0 to 1; got {grasp_start}")
    env = _gym.make(f"{base}{'Dense' if dense else ''}-v4", render_mode=render_mode, render_size=render_size)
    if grasp_start:
        env = GraspStart(env, grasp_start)
    if to_target:  # the sparse reward plus w times the env's dense one (minus the metres to go)
        env = _gym.GoalDistanceReward(env, to_target)
    if lift:  # the Real Robot Challenge 2021 winners' reward: sparse in x and y, dense in height
        env = _gym.GoalDistanceReward(env, lift, partial(_gym.euclidean_gap, dims=(2,)))
    return env


def lift_goal_kind(env: Any, goal: np.ndarray) -> str:  # the unwrapped FetchPickAndPlace env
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
                 **({"lift_reward": 0.0, "grasp_start": 0.0} if name == "fetch-pick-place" else {})},
        training_only=frozenset({"grasp_start"}),
        success=True, goal_conditioned=True, description=what,
        goal_kind=lift_goal_kind if name == "fetch-pick-place" else None,
    ))
