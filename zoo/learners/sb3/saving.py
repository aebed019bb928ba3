"""Periodic checkpoints of a training run, with ``model.zip`` refreshed beside each."""

from __future__ import annotations

import time
from pathlib import Path

from stable_baselines3.common.callbacks import BaseCallback

from zoo.learners.sb3.scorekeeping import Evaluation
from zoo.runs import checkpoint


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
