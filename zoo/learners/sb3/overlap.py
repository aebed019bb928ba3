"""``overlap_updates: true``: an off-policy learner's gradient updates run while its subprocess envs
step, so one run keeps two cores busy: the simulator on the env workers, the updates in the
learner's process (SB3's loop takes turns: collect, then update, each leaving the other core idle).

SB3 (and SBX, which uses SB3's loop) calls ``model.train`` after each collection; here that call
only queues the updates, which run at the next ``step_wait`` of the training envs, after the
actions of the next step went to the workers and before their results are read. The updates read
the same replay buffer as without overlap (the step in flight is not in it yet); what changes is
that the actions of that one step come from the policy before those updates instead of after:
a lag of one vector step (the throughput page compares the learning curves per env step; one
seed so far, which does not settle whether the lag matters). HER's relabelling asks the env for ``compute_reward`` in the
middle of the updates, while the workers are busy: a local copy of the env, never stepped, answers
it (a reward is arithmetic on goals), which also saves a round trip to a worker per batch.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import gymnasium as gym
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper, unwrap_vec_wrapper
from stable_baselines3.common.vec_env.base_vec_env import VecEnvIndices, VecEnvStepReturn

LOCAL_METHODS = ("compute_reward",)  # answered by the local env: pure functions of their arguments


class Overlap(VecEnvWrapper):
    """Subprocess envs whose ``step_wait`` first runs the learner's queued updates; ``local`` is the
    env in this process that answers ``LOCAL_METHODS``, never stepped (None: an evaluation env, which
    nothing trains on but is wrapped as the training env is, so that SB3 finds the normalisation
    statistics to copy)."""

    def __init__(self, venv: VecEnv, local: gym.Env | None) -> None:
        super().__init__(venv)
        self.local = local
        self.pending: Callable[[], None] | None = None

    def flush(self) -> None:
        pending, self.pending = self.pending, None
        if pending is not None:
            pending()

    def reset(self) -> Any:
        self.flush()
        return self.venv.reset()

    def step_wait(self) -> VecEnvStepReturn:
        self.flush()  # the workers step meanwhile
        return self.venv.step_wait()

    def env_method(self, method_name: str, *args: Any, indices: VecEnvIndices = None, **kwargs: Any) -> list[Any]:
        if method_name in LOCAL_METHODS and self.local is not None:
            return [self.local.get_wrapper_attr(method_name)(*args, **kwargs) for _ in self._get_indices(indices)]
        return self.venv.env_method(method_name, *args, indices=indices, **kwargs)

    def close(self) -> None:
        self.pending = None
        if self.local is not None:
            self.local.close()
        self.venv.close()


def find(env: VecEnv) -> Overlap | None:
    return unwrap_vec_wrapper(env, Overlap)


def attach(model: OffPolicyAlgorithm, env: Overlap) -> None:
    """Make ``model.train`` queue its updates on ``env`` (one collection's at a time: a queued
    batch runs before the next is queued)."""
    train = model.train

    def queued(gradient_steps: int, batch_size: int = 100) -> None:
        env.flush()
        env.pending = lambda: train(gradient_steps=gradient_steps, batch_size=batch_size)

    model.train = queued  # type: ignore[method-assign]  # an instance attribute: weights.save_model leaves it out


def finish(model: BaseAlgorithm) -> None:
    """Run the updates still queued (the end of training: the final save and evaluation see them)."""
    env = find(model.env) if model.env is not None else None
    if env is not None:
        env.flush()
