"""Training callbacks that watch the run: progress bar, shaped returns and training episodes into
TensorBoard, TensorBoard's time, divergence. The evaluation is ``scorekeeping``, checkpoints
``saving``, signals ``signals``."""

from __future__ import annotations

import math
from collections import defaultdict, deque
from typing import Any, cast

import numpy as np
import torch
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import KVWriter
from tqdm import tqdm

from zoo.core.errors import Diverged
from zoo.core.timing import Phases


class Progress(BaseCallback):
    """A tqdm bar over environment steps: steps done, steps/s and ETA (tqdm is maintained and
    prints cleanly to pipes as well as terminals)."""

    def __init__(self, total: int, disable: bool = False) -> None:
        super().__init__()
        self.total = total
        self.disable = disable
        self.bar: tqdm | None = None

    def _on_training_start(self) -> None:
        self.bar = tqdm(total=self.total, initial=self.num_timesteps, unit="step", unit_scale=True,
                        dynamic_ncols=True, mininterval=1.0, disable=self.disable)

    def _on_step(self) -> bool:
        assert self.bar is not None
        self.bar.update(min(self.num_timesteps, self.total) - self.bar.n)
        return True

    def _on_training_end(self) -> None:
        if self.bar is not None:
            self.bar.close()

    def write(self, line: str) -> None:
        """Print a line above the bar without breaking it (nothing when the bar is disabled)."""
        if not self.disable:
            tqdm.write(line)


class ShapedReturns(BaseCallback):
    """The shaped returns of the training episodes as they end (``info["shaped_return"]`` from
    the ``Shaped`` wrapper), beside the true returns the ``Monitor`` keeps, for the hacking alarm."""

    def __init__(self, keep: int = 20) -> None:
        super().__init__()
        self.returns: deque[float] = deque(maxlen=keep)

    def _on_step(self) -> bool:
        for done, info in zip(self.locals["dones"], self.locals["infos"]):
            if done and "shaped_return" in info:
                self.returns.append(float(info["shaped_return"]))
        return True

    def mean(self) -> float:
        return float(np.mean(self.returns)) if self.returns else math.nan


class TrainingEpisodes(BaseCallback):
    """TensorBoard for the training episodes as they end, matching what ``zoo show`` plots and what
    Rerun recordings hold: every named reward term summed over the episode (``reward/<term>``:
    ``reward/true``, the env's own terms such as ``reward/forward``, and the shaping terms), the
    shaped return (``episode/shaped_return``) and, for tasks with a success signal, the success of
    training episodes (``episode/success``, and ``episode/success_by_goal/<kind>`` where the task
    names its kinds of goal). SB3 writes them with its own scalars at each log dump."""

    def _on_training_start(self) -> None:
        self.sums: list[defaultdict[str, float]] = [defaultdict(float) for _ in range(self.training_env.num_envs)]

    def _on_step(self) -> bool:
        for sums, done, info in zip(self.sums, self.locals["dones"], self.locals["infos"]):
            for key, value in info.items():
                if key.startswith("reward_") and np.isscalar(value):
                    sums[key.removeprefix("reward_")] += float(cast(float, value))
            if not done:
                continue
            for term, total in sums.items():
                self.logger.record_mean(f"reward/{term}", total)
            sums.clear()
            if "shaped_return" in info:
                self.logger.record_mean("episode/shaped_return", float(info["shaped_return"]))
            if "is_success" in info:
                self.logger.record_mean("episode/success", float(info["is_success"]))
                if "goal_kind" in info:  # which goals it is learning, as it learns
                    self.logger.record_mean(f"episode/success_by_goal/{info['goal_kind'].replace(' ', '_')}",
                                            float(info["is_success"]))
        return True


class TensorBoardClock(BaseCallback):
    """Times SB3's TensorBoard writes (its logger's dumps) into ``phases`` as ``tensorboard``: the
    model's logger gets the writer wrapped (``_TimedWriter``), nothing is patched."""

    def __init__(self, phases: Phases) -> None:
        super().__init__()
        self.phases = phases

    def _on_training_start(self) -> None:
        from stable_baselines3.common.logger import TensorBoardOutputFormat

        formats = self.model.logger.output_formats
        formats[:] = [_TimedWriter(fmt, self.phases) if isinstance(fmt, TensorBoardOutputFormat) else fmt
                      for fmt in formats]

    def _on_step(self) -> bool:
        return True


class _TimedWriter(KVWriter):
    """A logger output format whose writes count into ``phases`` as ``tensorboard``."""

    def __init__(self, inner: KVWriter, phases: Phases) -> None:
        self.inner, self.phases = inner, phases

    def write(self, key_values: dict[str, Any], key_excluded: dict[str, tuple[str, ...]], step: int = 0) -> None:
        with self.phases("tensorboard"):
            self.inner.write(key_values, key_excluded, step)

    def close(self) -> None:
        self.inner.close()


class DivergenceGuard(BaseCallback):
    """Stop on a NaN or inf action or reward (every step) or parameter (at the end of a rollout,
    at most every ``param_every`` steps: off-policy rollouts end every step) instead of training on
    garbage."""

    def __init__(self, param_every: int = 1_000) -> None:
        super().__init__()
        self.param_every, self.checked = param_every, -param_every

    def _on_step(self) -> bool:
        for key in ("actions", "rewards"):
            value = self.locals.get(key)
            if value is not None and not np.all(np.isfinite(value)):
                raise Diverged(f"non-finite {key[:-1]} at step {self.num_timesteps}")
        return True

    def _on_rollout_end(self) -> None:
        if self.num_timesteps - self.checked < self.param_every:
            return
        self.checked = self.num_timesteps
        for name, param in self.model.policy.named_parameters():
            if not torch.isfinite(param).all():
                raise Diverged(f"non-finite parameter {name} at step {self.num_timesteps}")
        for name, state in vars(self.model.policy).items():  # SBX: flax train states hold the weights
            params = getattr(state, "params", None)
            if params is not None:
                from jax import tree_util

                if not all(np.all(np.isfinite(np.asarray(leaf))) for leaf in tree_util.tree_leaves(params)):
                    raise Diverged(f"non-finite parameter in {name} at step {self.num_timesteps}")
