"""Where a run's wall-clock goes: seconds per phase, written beside the status in ``status.yml``.

``zoo.cli`` imports this module first, so a command-line run's start-up counts from just after the
interpreter started (imports, env and model construction); a second run in the same process (a
tuning trial) counts its start-up from its own ``train`` call.
"""

from __future__ import annotations

import contextlib
import time
from collections import defaultdict
from collections.abc import Iterator

IMPORTED = time.monotonic()
_first_run = True

# the phases ``Phases`` knows, in the order status.yml lists them; training is what is left
PHASES = ("start_up", "training", "evaluation", "checkpoints", "model_saves", "tensorboard")


def run_started() -> float:
    """When the run that starts now began: this module's import for the process's first run."""
    global _first_run
    first, _first_run = _first_run, False
    return IMPORTED if first else time.monotonic()


class Phases:
    """Seconds spent in named phases of one run; ``seconds()`` adds training (the rest of the
    learning loop: env steps and gradient updates) and the total."""

    def __init__(self, started: float) -> None:
        self.started = started
        self.spent: defaultdict[str, float] = defaultdict(float)
        self.loop_start: float | None = None
        self.loop_seconds: float | None = None  # the learning loop less the phases timed inside it

    @contextlib.contextmanager
    def __call__(self, phase: str) -> Iterator[None]:
        start = time.monotonic()
        try:
            yield
        finally:
            self.spent[phase] += time.monotonic() - start

    def loop_started(self) -> None:
        self.loop_start = time.monotonic()
        self.spent["start_up"] = self.loop_start - self.started

    def loop_ended(self) -> None:
        if self.loop_start is not None:
            inside = sum(v for k, v in self.spent.items() if k != "start_up")
            self.loop_seconds = max(0.0, time.monotonic() - self.loop_start - inside)

    def seconds(self) -> dict[str, float]:
        """Every phase in seconds (rounded to ms) and the total so far."""
        out = {**self.spent, "total": time.monotonic() - self.started}
        if self.loop_seconds is not None:
            out["training"] = self.loop_seconds
        return {k: round(out[k], 3) for k in (*PHASES, "total") if k in out}
