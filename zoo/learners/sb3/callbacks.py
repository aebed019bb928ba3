"""Training callbacks: progress bar, periodic true-return evaluation, atomic checkpoints."""

from __future__ import annotations

import contextlib
import csv
import math
import signal
import sys
import time
from collections import defaultdict, deque
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, cast

import numpy as np
import torch
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import KVWriter
from stable_baselines3.common.vec_env import VecEnv, sync_envs_normalization
from tqdm import tqdm

from zoo.config.sections import StopWhen
from zoo.core.errors import Diverged
from zoo.core.results import EvalResult
from zoo.core.timing import Phases
from zoo.learners.alarm import HackingAlarm
from zoo.learners.sb3.evaluate import evaluate
from zoo.runs import checkpoint, layout

EVAL_COLUMNS = ("timesteps", "mean_return", "std_return", "success_rate", "episodes", "wall_s",
                "shaped_return")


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


class Evaluation(BaseCallback):
    """Every ``every`` steps, evaluate deterministically on a separate env and record the result.

    Writes ``evaluations.csv``, keeps ``best_model.zip`` (best success rate, then best return),
    logs ``eval/*`` to TensorBoard and prints one line. With ``shaped`` (a shaped run) each row
    also holds the mean shaped return of the latest training episodes, and ``alarm`` compares it
    with the true return (or success rate, where the task has one).
    """

    def __init__(self, eval_env: VecEnv, run: Path, every: int, episodes: int, progress: Progress,
                 on_eval: Callable[[EvalResult, int], None] | None = None,
                 shaped: ShapedReturns | None = None, alarm: HackingAlarm | None = None,
                 stop_when: StopWhen | None = None, phases: Phases | None = None) -> None:
        super().__init__()
        self.phases = phases or Phases(time.monotonic())
        self.on_eval = on_eval
        self.stop_when = stop_when
        self.solved: str | None = None  # set when stop_when's threshold ended training
        self.timed_out: str | None = None  # set when stop_when's time or step limit did
        self.shaped, self.alarm = shaped, alarm
        self.history: list[tuple[int, EvalResult]] = []
        self.eval_env = eval_env
        self.run = run
        self.every = every
        self.episodes = episodes
        self.progress = progress
        self.rows: list[dict[str, Any]] = []  # evaluations.csv: numbers, "" where a column has none
        self.best: tuple[float, float] | None = None
        self.latest: EvalResult | None = None
        self.last_eval = 0
        self.start = time.monotonic()

    def _on_step(self) -> bool:
        if self.num_timesteps - self.last_eval >= self.every:
            self.run_evaluation()
            if self.stop_when is not None and self.stop_when.reached(self.rows):
                self.solved = self.stop_when.describe()
                return False  # SB3 ends learn() here
        if self.stop_when is not None and (self.stop_when.out_of_time(time.monotonic() - self.start)
                                           or self.stop_when.out_of_steps(self.num_timesteps)):
            if self.last_eval != self.num_timesteps:
                self.run_evaluation()  # what the run reached within its limit
            self.timed_out = self.stop_when.describe_limit(self.num_timesteps)
            return False
        return True

    def state(self) -> dict:
        """What a checkpoint needs to continue this callback without duplicate or missing rows."""
        return {"last_eval": self.last_eval, "best": self.best,
                "wall_s": round(time.monotonic() - self.start, 3)}

    def restore(self, state: dict, step: int) -> None:
        """Continue from a checkpoint at ``step``: keep the rows up to it, drop any after."""
        path = self.run / layout.EVALUATIONS
        if path.is_file():
            with path.open() as fh:
                rows = list(csv.DictReader(fh))
            self.rows = [r for r in rows if int(r["timesteps"]) <= step]
            if dropped := len(rows) - len(self.rows):
                print(f"resuming from the checkpoint at step {step:,d}: its {dropped} later evaluation "
                      f"row{'s' if dropped > 1 else ''} will be measured again", file=sys.stderr, flush=True)
        self.last_eval = state.get("last_eval", 0)
        self.best = tuple(state["best"]) if state.get("best") else None
        self.start = time.monotonic() - state.get("wall_s", 0.0)
        self._write_csv()

    def run_evaluation(self) -> EvalResult:
        """Evaluate now (also called once more at the end of training). ``last_eval`` moves only
        once the row is written, so an evaluation cut short is redone after a resume."""
        if self.model.get_vec_normalize_env() is not None:
            sync_envs_normalization(self.training_env, self.eval_env)
        with self.phases("evaluation"):
            result = self.latest = evaluate(self.model, self.eval_env, self.episodes)
        has_success = bool(result.successes)
        shaped = self.shaped.mean() if self.shaped is not None else math.nan
        self.rows.append({"timesteps": self.num_timesteps, "mean_return": result.mean,
                          "std_return": result.std,
                          "success_rate": result.success_rate if has_success else "",
                          "episodes": len(result.returns),
                          "wall_s": round(time.monotonic() - self.start, 2),
                          "shaped_return": round(shaped, 4) if math.isfinite(shaped) else ""})
        self._write_csv()
        if self.alarm is not None and math.isfinite(shaped):
            self.alarm.update(self.num_timesteps, shaped,
                              result.success_rate if has_success else result.mean)
        self.last_eval = self.num_timesteps
        score = (result.success_rate if has_success else 0.0, result.mean)
        if self.best is None or score > self.best:
            self.best = score
            with self.phases("model_saves"):
                checkpoint.save_model(self.model, self.run, layout.BEST_MODEL)
        self.logger.record("eval/mean_return", result.mean)
        if has_success:
            self.logger.record("eval/success_rate", result.success_rate)
        self.progress.write(f"eval @ {self.num_timesteps:>9,d} steps: {result.line()}")
        self.history.append((self.num_timesteps, result))
        if self.on_eval is not None:
            self.on_eval(result, self.num_timesteps)
        return result

    def _write_csv(self) -> None:
        layout.write_csv(self.run / layout.EVALUATIONS, self.rows, EVAL_COLUMNS)


class Checkpoint(BaseCallback):
    """Every ``every`` steps or ``minutes`` of wall-clock time, whichever comes first, write a
    checkpoint (``zoo.runs.checkpoint``) and refresh ``model.zip``; a checkpoint is also when the run
    reads its core speed (``zoo.core.timing.MachineShare.probe``)."""

    def __init__(self, run: Path, every: int, minutes: float, evaluation: Evaluation,
                 start_step: int = 0) -> None:
        super().__init__()
        self.run, self.every, self.seconds, self.evaluation = run, every, 60 * minutes, evaluation
        self.last = start_step
        self.last_time = time.monotonic()

    def _on_step(self) -> bool:
        due_time = self.seconds > 0 and time.monotonic() - self.last_time >= self.seconds
        if self.num_timesteps - self.last >= self.every or due_time:
            self.save()
        return True

    def save(self) -> Path:
        self.last, self.last_time = self.num_timesteps, time.monotonic()
        phases = self.evaluation.phases
        with phases("checkpoints"):
            phases.share.probe()
            path = checkpoint.save(self.run, self.model, self.evaluation.state())
        with phases("model_saves"):
            checkpoint.save_model(self.model, self.run)
        return path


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


class StopOnSignal(BaseCallback):
    """While open (a ``with`` block), Ctrl-C or SIGTERM asks training to stop at the next env step
    instead of raising ``KeyboardInterrupt`` wherever the main thread happens to be: an exception
    thrown into torch's, JAX's or MuJoCo's C++ (or into SB3 before it hands the callbacks the
    model) can abort the process or leave a callback unable to save. A second signal raises
    ``KeyboardInterrupt`` at once, for a step that never ends."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM)

    def __init__(self) -> None:
        super().__init__()
        self.requested = False
        self.previous: dict[int, Any] = {}  # signal handlers, as signal.signal returned them

    def __enter__(self) -> StopOnSignal:
        self.previous = {sig: signal.signal(sig, self._ask) for sig in self.SIGNALS}
        return self

    def __exit__(self, *exc: object) -> None:
        for sig, handler in self.previous.items():
            signal.signal(sig, handler)

    def _ask(self, signum: int, frame: object) -> None:
        if self.requested:
            raise KeyboardInterrupt
        self.requested = True

    @contextlib.contextmanager
    def shielded(self) -> Iterator[None]:
        """While the run saves its model, checkpoint and status after training: a signal is said
        to be waited for, not raised into the half-written save (SIGKILL still ends it)."""
        def wait(signum: int, frame: object) -> None:
            print("saving the run; it stops once saved", file=sys.stderr, flush=True)

        previous = {sig: signal.signal(sig, wait) for sig in self.SIGNALS}
        try:
            yield
        finally:
            for sig, handler in previous.items():
                signal.signal(sig, handler)

    def _on_step(self) -> bool:
        return not self.requested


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
