"""Dexterous hands: the Shadow hand (Gymnasium-Robotics) and the Adroit hand (D4RL tasks, v1)."""

from __future__ import annotations

from functools import partial
from typing import Any

import gymnasium as gym
import numpy as np

from tasks import _gym
from tasks.registry import Task, TaskError, register, reward_weight

_OBJECTS = {"block": "Block", "egg": "Egg", "pen": "Pen"}
# target option -> env-id fragment; "full" is position and rotation, which the ids spell as nothing.
_TARGETS = {"rotate-z": "RotateZ", "rotate-parallel": "RotateParallel", "rotate-xyz": "RotateXYZ",
            "full": ""}
_ROTATE_ONLY = {"egg": {"rotate-xyz": "Rotate", "full": ""}, "pen": {"rotate-xyz": "Rotate", "full": ""}}
_TOUCH = {"none": "", "boolean": "_BooleanTouchSensors", "continuous": "_ContinuousTouchSensors"}


def manipulate_env_id(obj: str, target: str, dense: bool, touch_sensors: str) -> str:
    """The Gymnasium-Robotics id for a Shadow-hand manipulation variant, or a TaskError."""
    if obj not in _OBJECTS:
        raise TaskError(f"hand-manipulate object must be one of {', '.join(_OBJECTS)}, got {obj!r}")
    targets = _ROTATE_ONLY.get(obj, _TARGETS)
    if target not in targets:
        raise TaskError(f"hand-manipulate target for the {obj} must be one of {', '.join(targets)}, "
                        f"got {target!r}")
    if touch_sensors not in _TOUCH:
        raise TaskError(f"hand-manipulate touch_sensors must be one of {', '.join(_TOUCH)}, "
                        f"got {touch_sensors!r}")
    return f"HandManipulate{_OBJECTS[obj]}{targets[target]}{_TOUCH[touch_sensors]}{'Dense' if dense else ''}-v1"


Size = tuple[int, int] | None


def manipulate_gap(env: gym.Env, achieved_goal: np.ndarray, desired_goal: np.ndarray) -> np.ndarray:
    """How far the object is from its target pose as the env's dense reward measures it: 10 per
    metre of position (where the target has one) plus 1 per radian of rotation. Taken from the env's
    own goal distance (a private method of Gymnasium-Robotics, pinned), the one success thresholds,
    so the shaping and the success test can never disagree about which pose is the target."""
    base: Any = env.unwrapped  # a Gymnasium-Robotics hand env
    d_pos, d_rot = base._goal_distance(np.asarray(achieved_goal), np.asarray(desired_goal))
    return 10.0 * d_pos + d_rot


def _batched_pen_distance(base: Any) -> Any:
    """The pen's goal distance (which ignores rotation about the pen's own axis) for batches too.
    Gymnasium-Robotics 1.4.2 aligns the z Euler angle with ``euler_a[2] = euler_b[2]``, which for a
    batch overwrites the third goal instead of each goal's z: batches of one or two goals raise
    IndexError and larger ones (HER's relabelling) get wrong rewards (Farama-Foundation/
    Gymnasium-Robotics#338, open). The same computation with the axis fixed; one goal gives the
    library's own result (tests/test_tasks.py checks both)."""
    from gymnasium_robotics.utils import rotations

    def distance(goal_a: np.ndarray, goal_b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        goal_a, goal_b = np.asarray(goal_a), np.asarray(goal_b)
        assert goal_a.shape == goal_b.shape and goal_a.shape[-1] == 7
        d_pos = (np.linalg.norm(goal_a[..., :3] - goal_b[..., :3], axis=-1) if base.target_position != "ignore"
                 else np.zeros_like(goal_a[..., 0]))
        euler_a, euler_b = rotations.quat2euler(goal_a[..., 3:]), rotations.quat2euler(goal_b[..., 3:])
        euler_a[..., 2] = euler_b[..., 2]
        diff = rotations.quat_mul(rotations.euler2quat(euler_a), rotations.quat_conjugate(goal_b[..., 3:]))
        return d_pos, 2 * np.arccos(np.clip(diff[..., 0], -1.0, 1.0))

    return distance


def _manipulate(render_mode: str | None = None, render_size: Size = None, object: str = "block",
                target: str = "rotate-z", dense: bool = False, touch_sensors: str = "none",
                distance_reward: float = 0.0) -> gym.Env:
    weight = reward_weight("distance_reward", distance_reward,
                           "per radian between the object's orientation and its target")
    env = _gym.make(manipulate_env_id(object, target, dense, touch_sensors), render_mode=render_mode,
                    render_size=render_size)
    base: Any = env.unwrapped
    if base.ignore_z_target_rotation and base.target_rotation != "ignore":  # the pen
        base._goal_distance = _batched_pen_distance(base)  # this env's only: compute_reward and success read it
    return _gym.GoalDistanceReward(env, weight, partial(manipulate_gap, env)) if weight else env


def _reach(render_mode: str | None = None, render_size: Size = None, dense: bool = False,
           distance_reward: float = 0.0) -> gym.Env:
    weight = reward_weight("distance_reward", distance_reward,
                           "per metre between the fingertips and their targets")
    env = _gym.make(f"HandReach{'Dense' if dense else ''}-v3", render_mode=render_mode, render_size=render_size)
    return _gym.GoalDistanceReward(env, weight) if weight else env


_FINGERS = ("index", "middle", "ring", "little")  # HandReach's fingertip order: ff, mf, rf, lf, then the thumb


def reach_goal_kind(env: Any, goal: np.ndarray) -> str:  # the unwrapped HandReach env
    """Which finger a HandReach goal brings to the thumb (its targets move a finger and the thumb to
    a meeting point above the palm), or ``rest pose`` (every fingertip back to the start, 1 in 10)."""
    moved = np.linalg.norm(np.reshape(goal, (5, 3)) - np.reshape(env.initial_goal, (5, 3)), axis=1) > 1e-6
    fingers = [finger for finger, away in zip(_FINGERS, moved) if away]
    return f"thumb+{fingers[0]}" if fingers else "rest pose"


def _adroit(base: str, render_mode: str | None = None, render_size: Size = None,
            dense: bool = True) -> gym.Env:
    env = _gym.make(f"{base}{'' if dense else 'Sparse'}-v1", render_mode=render_mode,
                    render_size=render_size)
    return _gym.SuccessInfo(env, "success")


register(Task(
    name="hand-reach", family="dexterous", env_id="HandReach-v3", default_algo="sac",
    builder=_reach, options={"dense": False, "distance_reward": 0.0}, success=True, goal_conditioned=True,
    goal_kind=reach_goal_kind,
    description="Shadow hand: bring each fingertip to its target",
))
register(Task(
    name="hand-manipulate", family="dexterous", env_id="HandManipulateBlockRotateZ-v1",
    default_algo="tqc", builder=_manipulate,
    options={"object": "block", "target": "rotate-z", "dense": False, "touch_sensors": "none",
             "distance_reward": 0.0},
    success=True, goal_conditioned=True,
    description="Shadow hand: rotate an object (block/egg/pen) in hand to a target pose",
))
# the other in-hand objects at full rotation, each a task of its own so that each has its own
# recipe and record (a config block is per task); hand-manipulate's options still reach every variant
for obj, what in [("block", "a block"), ("egg", "an egg"), ("pen", "a pen")]:
    register(Task(
        name=f"hand-{obj}", family="dexterous", env_id=manipulate_env_id(obj, "rotate-xyz", False, "none"),
        default_algo="tqc", builder=partial(_manipulate, object=obj, target="rotate-xyz"),
        options={"dense": False, "touch_sensors": "none", "distance_reward": 0.0},
        success=True, goal_conditioned=True,
        description=f"Shadow hand: rotate {what} in hand to a target orientation about all three axes",
    ))
for name, base, what in [
    ("adroit-door", "AdroitHandDoor", "unlatch and swing a door open"),
    ("adroit-hammer", "AdroitHandHammer", "hammer a nail into a board"),
    ("adroit-pen", "AdroitHandPen", "reorient a pen to a target orientation"),
    ("adroit-relocate", "AdroitHandRelocate", "pick a ball up and move it to a target"),
]:
    register(Task(
        name=name, family="dexterous", env_id=f"{base}-v1", default_algo="sac",
        builder=partial(_adroit, base), options={"dense": True}, success=True,
        description=f"Adroit hand: {what}",
    ))
