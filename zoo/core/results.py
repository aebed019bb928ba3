"""What training and evaluation give back, for every kind of learner: plain data, below them all."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np


@dataclass(frozen=True)
class EvalResult:
    """Returns of whole episodes on the true (unshaped, unclipped, unnormalised) reward."""

    returns: tuple[float, ...]
    lengths: tuple[int, ...]
    successes: tuple[float, ...]
    goal_kinds: tuple[str, ...] = ()  # the kind of goal of each episode with a success, where the task names them

    @property
    def mean(self) -> float:
        return float(np.mean(self.returns))

    @property
    def std(self) -> float:
        return float(np.std(self.returns))

    @property
    def success_rate(self) -> float:
        return float(np.mean(self.successes)) if self.successes else math.nan

    def line(self) -> str:
        text = f"return {self.mean:.2f} ± {self.std:.2f} over {len(self.returns)} episodes"
        return text + (f", success {self.success_rate:.2f}" if self.successes else "")

    def by_goal(self) -> dict[str, tuple[int, float]]:
        """Episodes and success rate per kind of goal, by name; empty where the task names none."""
        kinds: dict[str, list[float]] = {}
        for kind, success in zip(self.goal_kinds, self.successes):
            kinds.setdefault(kind, []).append(success)
        return {kind: (len(kinds[kind]), float(np.mean(kinds[kind]))) for kind in sorted(kinds)}

    def goal_line(self) -> str:
        """``success by goal: thumb+index 0.00 (28), ...``; empty where the task names no kinds."""
        parts = [f"{kind} {rate:.2f} ({n})" for kind, (n, rate) in self.by_goal().items()]
        return "success by goal: " + ", ".join(parts) if parts else ""


@dataclass(frozen=True)
class TrainResult:
    """What a finished (or interrupted) training run left behind."""

    run: Path
    steps: int
    final: EvalResult | None
    interrupted: bool
    evaluations: tuple[tuple[int, EvalResult], ...] = ()
    record_seconds: float = 0.0  # wall time spent recording Rerun episodes during training
    updates: int = 0  # SB3's ``_n_updates``: gradient steps off-policy, epochs for PPO/A2C-style
    solved: str | None = None  # why it ended before its budget (``stop_when``), None when it did not
    timed_out: str | None = None  # the limit that ended it (``stop_when.minutes`` or ``.steps``), None when none did
