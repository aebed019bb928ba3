"""Gymnasium-Robotics' Fetch and Shadow-hand envs read the robot's joint state on every step through
``mujoco_utils.robot_get_obs``, which looks each joint up by name (15 joints on Fetch, 24 on the hand)
and copies its entries one by one: a tenth of a Fetch training run's time (``benchmarks/joint_reads.py``
measures it). The addresses never change for a model, so :func:`index_joint_reads` finds them once for
one env and reads the same entries with one indexed copy, giving the same arrays bit for bit. Only that env's
own reference to the helper module is replaced; the library itself is left as it is."""

from __future__ import annotations

from types import ModuleType
from typing import Any

import gymnasium as gym
import numpy as np

# qpos and qvel entries per joint: hinge and slide joints have one of each (free and ball joints
# have more, and a robot with them keeps the library's own reads)
_ONE_ENTRY = frozenset({2, 3})  # mujoco.mjtJoint.mjJNT_SLIDE, mjJNT_HINGE


class _IndexedUtils:
    """``mujoco_utils`` as one env sees it: every helper the module's own, ``robot_get_obs`` indexed."""

    def __init__(self, utils: ModuleType, model: Any, joint_names: list[str]) -> None:
        import mujoco

        self.utils, self.model, self.joint_names = utils, model, joint_names
        ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in joint_names if n.startswith("robot")]
        indexable = len(ids) > 1 and all(i >= 0 and int(model.jnt_type[i]) in _ONE_ENTRY for i in ids)
        self.qpos = np.asarray(model.jnt_qposadr[ids]) if indexable else None
        self.qvel = np.asarray(model.jnt_dofadr[ids]) if indexable else None

    def __getattr__(self, name: str) -> Any:
        utils = self.__dict__.get("utils")  # absent while copy or pickle builds the object
        if utils is None:
            raise AttributeError(name)
        return getattr(utils, name)

    def robot_get_obs(self, model: Any, data: Any, joint_names: list[str]) -> tuple[np.ndarray, np.ndarray]:
        if self.qpos is None or model is not self.model or joint_names is not self.joint_names:
            return self.utils.robot_get_obs(model, data, joint_names)
        return data.qpos[self.qpos], data.qvel[self.qvel]


def index_joint_reads(env: gym.Env) -> gym.Env:
    """``env`` with its robot's joint reads indexed, where it is a Gymnasium-Robotics MuJoCo robot
    env (Fetch, Shadow hand); any other env is returned untouched."""
    base: Any = env.unwrapped
    utils = getattr(base, "_utils", None)
    names = getattr(getattr(base, "_model_names", None), "joint_names", None)
    if isinstance(utils, ModuleType) and utils.__name__ == "gymnasium_robotics.utils.mujoco_utils" and names:
        base._utils = _IndexedUtils(utils, base.model, names)
    return env
