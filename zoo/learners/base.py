"""The interface each kind of learner implements, so that ``zoo.train`` can write the run folder
once and hand the work to whichever kind the algorithm is."""

from __future__ import annotations

from collections.abc import Callable
from contextlib import AbstractContextManager
from typing import Any, Protocol

from tasks import Task
from zoo.config.algos import Algo
from zoo.core.results import EvalResult, TrainResult
from zoo.core.timing import Phases
from zoo.runs.layout import RunSpec

OnEval = Callable[[EvalResult, int], None]  # called with each periodic evaluation and its step


class Job(Protocol):
    """A learner built and checked for one run, before its run folder exists."""

    device: str  # what it computes on, for meta.yml
    backend: str
    start: int  # the step it starts from (above 0 when resuming)

    def learn(self, spec: RunSpec, quiet: bool, on_eval: OnEval | None, phases: Phases) -> TrainResult:
        """Train into the run folder ``spec.path`` (config, command and meta already written),
        timing its phases in ``phases`` and writing them with the status."""


class Learner(Protocol):
    """What ``zoo.learners.sb3.learner`` and ``zoo.learners.tabular.learner`` provide, as module functions."""

    def prepare(self, task: Task, algo: Algo, hp: Any, seed: int,
                init: RunSpec | None = None) -> AbstractContextManager[Job]:
        """Build everything a new run needs, checking it all, and release it afterwards; from the
        weights of the run ``init`` when given (fine-tuning)."""

    def resume(self, spec: RunSpec) -> AbstractContextManager[Job]:
        """Rebuild an interrupted run from its folder, at its latest checkpoint."""

    def evaluate(self, spec: RunSpec, episodes: int, which: str, seed: int, deterministic: bool = True) -> EvalResult:
        """Fresh episodes of the saved policy ``which`` of a run folder; ``deterministic`` off
        samples the policy's actions instead of taking the most likely one."""

    def load(self, spec: RunSpec, which: str) -> Any:
        """The saved policy ``which`` of a run folder (an SB3 model, or a Q table)."""
