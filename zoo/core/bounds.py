"""Sizes checked against the machine before they are built: env counts and replay buffers.

A config can ask for more than a machine holds (``--set n_envs=100000``, ``buffer_size=1e9``):
NumPy allocates a replay buffer lazily, so it fails hours later when the buffer fills, and
building 100,000 envs never answers. These checks refuse such a config in one line, naming the
memory it would need and the memory there is, before anything is built.
"""

from __future__ import annotations

import inspect
import os
from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np
import psutil

from zoo.core.errors import ZooError

MAX_ENVS = 1024  # far above any published recipe (RL Zoo's largest: 64 for Atari PPO... 2048 on GPU sims)
SUBPROC_ENVS_PER_CPU = 8  # a SubprocVecEnv worker is a process: more than this per core only waits
MEASURE_FROM = 16  # below this many envs their memory is not worth measuring


def usable_cpus() -> int:
    """The cores this process may run on: its affinity (``taskset``, a campaign's pinned cell), not
    the machine's count, which would put two threads on one pinned core."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


def thread_budget() -> int:
    """The compute threads a run may take: its cores (``usable_cpus``), or fewer where
    ``OMP_NUM_THREADS`` says so (a user's, a campaign cell's, a test worker's)."""
    asked = os.environ.get("OMP_NUM_THREADS", "")
    return min(usable_cpus(), int(asked)) if asked.isdigit() and int(asked) > 0 else usable_cpus()


def gigabytes(n: float) -> str:
    return f"{n / 1e9:.1f} GB"


def available() -> int:
    return int(psutil.virtual_memory().available)


def check_env_count(n: int, subproc: bool) -> None:
    """Refuse an env count no machine runs, or (subprocess envs) more processes than the cores serve."""
    if n > MAX_ENVS:
        raise ZooError(f"n_envs={n:,d} is more than {MAX_ENVS:,d} envs in one process; lower n_envs "
                       f"(or train on more machines: zoo tune --storage)")
    cpus = usable_cpus()
    if subproc and n > SUBPROC_ENVS_PER_CPU * cpus:
        raise ZooError(f"n_envs={n:,d} with vec_env: subproc is {n:,d} processes for {cpus} CPU core"
                       f"{'s' if cpus > 1 else ''}; lower n_envs to {SUBPROC_ENVS_PER_CPU * cpus} or fewer, "
                       f"or use vec_env: dummy")


def measured(build: Callable[[], gym.Env], n: int) -> Callable[[], gym.Env]:
    """``build`` (the second env's builder), checking that ``n`` envs of the memory it took fit in
    the memory that is free (the first env pays for the imports, so the second is measured)."""
    if n < MEASURE_FROM:
        return build

    def build_and_measure() -> gym.Env:
        me = psutil.Process()
        before = me.memory_info().rss
        env = build()
        each = max(me.memory_info().rss - before, 0)
        need, free = each * (n - 2), available()
        if need > free:
            env.close()
            raise ZooError(f"n_envs={n:,d} needs about {gigabytes(need + 2 * each)} ({each / 1e6:.0f} MB an env, "
                           f"measured), more than the {gigabytes(free)} free here; lower n_envs")
        return env

    return build_and_measure


def _bytes(space: gym.Space) -> int:
    if isinstance(space, gym.spaces.Dict):
        return sum(_bytes(s) for s in space.spaces.values())
    shape = space.shape or (1,)
    return int(np.prod(shape)) * np.dtype(space.dtype or np.float32).itemsize


def replay_bytes(buffer_size: int, observation: gym.Space, action: gym.Space, optimize: bool = False) -> int:
    """What SB3's replay buffer of ``buffer_size`` transitions holds: observations and next
    observations (one copy with ``optimize_memory_usage``), actions, rewards, dones and timeouts."""
    obs = _bytes(observation)
    return buffer_size * (obs * (1 if optimize else 2) + _bytes(action) + 4 + 4 + 4)


def check_buffer(cls: type, kwargs: dict[str, Any], observation: gym.Space, action: gym.Space) -> None:
    """Refuse a replay buffer (``cls``'s default size unless ``kwargs`` give one) larger than the
    memory that is free (SB3 only warns, then fails when the buffer fills)."""
    default = inspect.signature(cls).parameters.get("buffer_size")
    size = kwargs.get("buffer_size") or (default.default if default is not None else inspect.Parameter.empty)
    if not isinstance(size, int | float) or size is inspect.Parameter.empty:
        return
    need, free = replay_bytes(int(size), observation, action, bool(kwargs.get("optimize_memory_usage"))), available()
    if need > free:
        raise ZooError(f"buffer_size={int(size):,d} needs about {gigabytes(need)} for its replay buffer "
                       f"({_bytes(observation):,d} bytes an observation), more than the {gigabytes(free)} "
                       f"free here; lower buffer_size")
