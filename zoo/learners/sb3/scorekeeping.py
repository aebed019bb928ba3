"""The periodic true-return evaluation of a training run: ``evaluations.csv`` (``EvaluationLog``),
the best model so far (``BestModel``), and the callback that evaluates, feeds both, the hacking
alarm and ``stop_when``, and says each result (``Evaluation``)."""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecEnv, sync_envs_normalization

from zoo.config.sections import StopWhen
from zoo.core.results import EvalResult
from zoo.core.timing import Phases
from zoo.learners.alarm import HackingAlarm
from zoo.learners.sb3.callbacks import Progress, ShapedReturns
from zoo.learners.sb3.evaluate import evaluate
from zoo.runs import checkpoint, layout

EVAL_COLUMNS = ("timesteps", "mean_return", "std_return", "success_rate", "episodes", "wall_s",
                "shaped_return")


class EvaluationLog:
    """A run's ``evaluations.csv``: one row per evaluation, rewritten whole (atomically) on each."""

    def __init__(self, run: Path) -> None:
        self.path = run / layout.EVALUATIONS
        self.rows: list[dict[str, Any]] = []  # numbers, "" where a column has none

    def add(self, step: int, result: EvalResult, wall_s: float, shaped: float) -> None:
        self.rows.append({"timesteps": step, "mean_return": result.mean, "std_return": result.std,
                          "success_rate": result.success_rate if result.successes else "",
                          "episodes": len(result.returns), "wall_s": round(wall_s, 2),
                          "shaped_return": round(shaped, 4) if math.isfinite(shaped) else ""})
        self.write()

    def cut_to(self, step: int) -> int:
        """Keep the rows up to ``step`` (a checkpoint resumed), rewrite the file; how many went."""
        rows = layout.evaluations(self.path.parent)
        self.rows = [r for r in rows if int(r["timesteps"]) <= step]
        self.write()
        return len(rows) - len(self.rows)

    def write(self) -> None:
        layout.write_csv(self.path, self.rows, EVAL_COLUMNS)


class BestModel:
    """``best_model.zip``: the model at its best evaluation so far, by success rate, then return."""

    def __init__(self, run: Path, phases: Phases) -> None:
        self.run, self.phases = run, phases
        self.score: tuple[float, float] | None = None

    def offer(self, model: BaseAlgorithm, result: EvalResult) -> None:
        score = (result.success_rate if result.successes else 0.0, result.mean)
        if self.score is None or score > self.score:
            self.score = score
            with self.phases("model_saves"):
                checkpoint.save_model(model, self.run, layout.BEST_MODEL)


class Evaluation(BaseCallback):
    """Every ``every`` steps, evaluate deterministically on a separate env and record the result.

    Adds a row to ``evaluations.csv`` (``EvaluationLog``), offers the model to ``BestModel``, logs
    ``eval/*`` to TensorBoard and prints one line. With ``shaped`` (a shaped run) each row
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
        self.every = every
        self.episodes = episodes
        self.progress = progress
        self.log = EvaluationLog(run)
        self.best = BestModel(run, self.phases)
        self.latest: EvalResult | None = None
        self.last_eval = 0
        self.start = time.monotonic()

    def _on_step(self) -> bool:
        if self.num_timesteps - self.last_eval >= self.every:
            self.run_evaluation()
            if self.stop_when is not None and self.stop_when.reached(self.log.rows):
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
        return {"last_eval": self.last_eval, "best": self.best.score,
                "wall_s": round(time.monotonic() - self.start, 3)}

    def restore(self, state: dict, step: int) -> None:
        """Continue from a checkpoint at ``step``: keep the rows up to it, drop any after."""
        if dropped := self.log.cut_to(step):
            print(f"resuming from the checkpoint at step {step:,d}: its {dropped} later evaluation "
                  f"row{'s' if dropped > 1 else ''} will be measured again", file=sys.stderr, flush=True)
        self.last_eval = state.get("last_eval", 0)
        self.best.score = tuple(state["best"]) if state.get("best") else None
        self.start = time.monotonic() - state.get("wall_s", 0.0)

    def run_evaluation(self) -> EvalResult:
        """Evaluate now (also called once more at the end of training). ``last_eval`` moves only
        once the row is written, so an evaluation cut short is redone after a resume."""
        if self.model.get_vec_normalize_env() is not None:
            sync_envs_normalization(self.training_env, self.eval_env)
        with self.phases("evaluation"):
            result = self.latest = evaluate(self.model, self.eval_env, self.episodes)
        has_success = bool(result.successes)
        shaped = self.shaped.mean() if self.shaped is not None else math.nan
        self.log.add(self.num_timesteps, result, time.monotonic() - self.start, shaped)
        if self.alarm is not None and math.isfinite(shaped):
            self.alarm.update(self.num_timesteps, shaped,
                              result.success_rate if has_success else result.mean)
        self.last_eval = self.num_timesteps
        self.best.offer(self.model, result)
        self.logger.record("eval/mean_return", result.mean)
        if has_success:
            self.logger.record("eval/success_rate", result.success_rate)
        self.progress.write(f"eval @ {self.num_timesteps:>9,d} steps: {result.line()}")
        self.history.append((self.num_timesteps, result))
        if self.on_eval is not None:
            self.on_eval(result, self.num_timesteps)
        return result
