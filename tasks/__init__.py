"""Task zoo: environment wrappers over the real simulators, found by kebab-case name.

Importing this package registers every task family. It knows nothing of SB3 or run folders.
"""

import os

# Offscreen MuJoCo rendering only works through EGL on a headless machine; respect a user's choice.
os.environ.setdefault("MUJOCO_GL", "egl")

# Registration order is the order of the task table: not sorted.
# isort: off
from tasks import classic, locomotion, dmc, hands, fetch, atari, grids  # noqa: E402,F401
# isort: on
from tasks._gym import TrueReward, fast_offscreen  # noqa: E402
from tasks.registry import Task, TaskError, all_tasks, get, register  # noqa: E402

# TrueReward: the wrapper whose info["reward_true"] every learner's statistics read; fast_offscreen:
# MuJoCo's offscreen viewer without shadows and reflections, about 10x faster frames (recordings, videos)
__all__ = ["Task", "TaskError", "TrueReward", "all_tasks", "fast_offscreen", "get", "register"]
