"""Task + config -> the vectorised SB3 environment used for training and for evaluation."""

from __future__ import annotations

import signal
from pathlib import Path
from typing import Any

import gymnasium as gym
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import (
    DummyVecEnv,
    SubprocVecEnv,
    VecEnv,
    VecFrameStack,
    VecNormalize,
)

from tasks import Task, TrueReward
from tasks.randomize import Randomized
from tasks.shaping import Shaped
from zoo.config.schema import Hyperparams
from zoo.config.sections import NormalizeKwargs
from zoo.core import bounds
from zoo.learners.sb3.overlap import Overlap
from zoo.runs import weights


def _monitor(env: gym.Env) -> gym.Env:
    """What sits on the real env: SB3's Monitor (true episode returns) and the true step reward."""
    return TrueReward(Monitor(env))


def _leave_signals_to_parent() -> None:
    """In a ``SubprocVecEnv`` worker: ignore Ctrl-C and SIGTERM. The terminal sends them to the
    whole process group, and a worker that exits on its own makes the parent's next step raise
    outside its interrupt path (no checkpoint, no model); the parent stops at its next step, saves,
    and closes the workers. A worker still ends when its parent dies: its pipe closes."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)


def make_vec_env(task: Task, hp: Hyperparams, seed: int, n_envs: int | None = None,
                 training: bool = True, render_mode: str | None = None,
                 stats: Path | None = None, render_size: tuple[int, int] | None = None,
                 randomize: bool | None = None) -> VecEnv:
    """Build ``n_envs`` copies of the task, each with a ``Monitor`` on the true reward.

    A config's ``randomize:`` block applies to training envs (and to ``randomize=True`` ones, such
    as recordings); evaluations see the nominal physics unless asked, and the task's own episode
    starts (a task's ``training_only`` options are at their defaults there).

    Evaluation envs (``training=False``) never normalise rewards, so returns are the task's own;
    ``stats`` is a saved ``vecnormalize.npz (zoo.runs.weights)`` to start from: frozen for evaluation, still updated
    for training (a resumed run).
    ``DummyVecEnv`` is the default: on a 2-core machine it beats ``SubprocVecEnv`` for light
    simulators; ``overlap_updates`` (``zoo.learners.sb3.overlap``) runs a learner's updates while its
    subprocess envs step.
    """
    n = n_envs or hp.n_envs
    randomized = hp.randomize is not None and (training if randomize is None else randomize)
    options: dict[str, Any] = dict(hp.env_kwargs)
    task.resolve_options(options)  # fail on a bad option here, in the parent, with a clear error
    if not training:  # judged on the task's own episodes (tasks.registry.Task.training_only)
        options = task.evaluation_options(options)

    subproc = hp.vec_env == "subproc" and n > 1

    def factory(rank: int, worker: bool = subproc):
        def build():
            if worker:
                _leave_signals_to_parent()
            env = task.make(render_mode=render_mode, monitor=_monitor, render_size=render_size,
                            **options)
            if hp.shaping is not None:  # above the true-reward monitor: evaluation stays unshaped
                env = Shaped(env, hp.shaping.to_shaping(), hp.gamma if hp.gamma is not None else 0.99)
            if randomized:  # the policy sees (and acts through) the randomised physics and sensors
                env = Randomized(env, hp.randomize.to_randomization(), task.name)
            env.action_space.seed(seed + rank)
            return env
        return build

    bounds.check_env_count(n, subproc)
    builders = [factory(i) for i in range(n)]
    if not subproc and n > 1:
        builders[1] = bounds.measured(builders[1], n)
    # subprocess envs: one built here first, so that an option its builder refuses (a negative
    # distance_reward) fails in this process with its one-line error, not as a worker's traceback;
    # a training run with overlap_updates keeps it as its local copy, anything else closes it
    local = factory(n, worker=False)() if subproc else None
    try:
        venv: VecEnv = (SubprocVecEnv if subproc else DummyVecEnv)(builders)
    except BaseException:
        if local is not None:
            local.close()
        raise
    keep = hp.overlap_updates and training
    if local is not None and not keep:
        local.close()
    if hp.overlap_updates:  # evaluation envs wrapped alike (SB3 copies the statistics wrapper by wrapper)
        venv = Overlap(venv, local if keep else None)
    venv.seed(seed)
    if task.frame_stack:
        venv = VecFrameStack(venv, task.frame_stack)
    if hp.normalize and stats is not None:
        venv = weights.load_stats(stats, venv, stats.parent)
        venv.training = training
        venv.norm_reward = venv.norm_reward and training
    elif hp.normalize:
        norm = hp.normalize if isinstance(hp.normalize, NormalizeKwargs) else NormalizeKwargs()
        gamma = hp.gamma if hp.gamma is not None else 0.99
        venv = VecNormalize(venv, training=training, norm_obs=norm.norm_obs,
                            norm_reward=norm.norm_reward and training, clip_obs=norm.clip_obs,
                            clip_reward=norm.clip_reward, gamma=gamma)
    return venv



def first_env(venv: VecEnv) -> gym.Env:
    """The first env of a vectorised env built in this process (``vec_env: dummy``), under any wrapper:
    what a recording or a video renders and reads the simulator of."""
    base = venv.unwrapped
    if not isinstance(base, DummyVecEnv):
        raise TypeError(f"{type(base).__name__} keeps its envs in other processes")
    return base.envs[0]
