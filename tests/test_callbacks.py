"""Training callbacks: what a run writes to TensorBoard besides SB3's own scalars; the stop on a
signal; the evaluation's log and best model."""

from __future__ import annotations

import csv
import math
import os
import signal
from pathlib import Path
from unittest import mock

import pytest
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from zoo.core.results import EvalResult
from zoo.core.timing import Phases
from zoo.learners.sb3.scorekeeping import BestModel, EvaluationLog
from zoo.learners.sb3.signals import StopOnSignal
from zoo.runs import checkpoint, layout
from zoo.train import train


def _scalars(run: Path) -> dict[str, list[float]]:
    found: dict[str, list[float]] = {}
    for events in (run / "tb").rglob("events.out.tfevents.*"):
        acc = EventAccumulator(str(events))
        acc.Reload()
        for tag in acc.Tags()["scalars"]:
            found.setdefault(tag, []).extend(e.value for e in acc.Scalars(tag))
    return found


def test_training_episodes_log_reward_terms_shaped_return_and_success(tmp_path: Path) -> None:
    """A shaped fetch-reach run: the true return per episode (-50..0 with one reward a step), the
    shaping term, the shaped return and the success rate of training episodes."""
    result = train("fetch-reach", "sac", steps=400, runs_dir=tmp_path, quiet=True,
                   overrides=["shaping.action_penalty=0.01", "learning_starts=100"])
    found = _scalars(result.run)
    assert {"reward/true", "reward/shaping_action", "episode/shaped_return", "episode/success"} <= set(found), found
    assert all(-50.0 <= r <= 0.0 for r in found["reward/true"])
    assert all(p <= 0.0 for p in found["reward/shaping_action"])  # a penalty
    assert all(0.0 <= s <= 1.0 for s in found["episode/success"])
    # the shaped return is the true one plus the shaping terms, here a penalty
    assert max(found["episode/shaped_return"]) <= max(found["reward/true"]) + 1e-6


def test_stop_on_signal_asks_training_to_stop_and_a_second_signal_raises() -> None:
    before = signal.getsignal(signal.SIGTERM)
    stop = StopOnSignal()
    with stop:
        assert stop._on_step()
        os.kill(os.getpid(), signal.SIGTERM)
        assert stop.requested and not stop._on_step()
        with pytest.raises(KeyboardInterrupt):
            os.kill(os.getpid(), signal.SIGINT)
    assert signal.getsignal(signal.SIGTERM) is before


def test_a_signal_while_the_run_saves_waits_for_the_save(capsys) -> None:
    """After training, the saves are shielded: a signal says it waits instead of raising into a
    half-written checkpoint, and the handlers before come back afterwards."""
    before = signal.getsignal(signal.SIGINT)
    with StopOnSignal().shielded():
        os.kill(os.getpid(), signal.SIGINT)
        os.kill(os.getpid(), signal.SIGTERM)
        saved = True  # reached: neither signal raised
    assert saved and "saving the run; it stops once saved" in capsys.readouterr().err
    assert signal.getsignal(signal.SIGINT) is before


def test_the_evaluation_log_cuts_to_a_resumed_checkpoint_and_the_best_model_ranks_success_first(
        tmp_path: Path) -> None:
    """``evaluations.csv`` keeps the rows up to the step resumed, blank success where a task has
    none; ``best_model.zip`` moves only on a better (success rate, return) pair."""
    log = EvaluationLog(tmp_path)
    for step, ret in ((100, -5.0), (200, -3.0), (300, -4.0)):
        log.add(step, EvalResult(returns=(ret, ret), lengths=(10, 10), successes=()), wall_s=step / 10,
                shaped=math.nan)
    again = EvaluationLog(tmp_path)
    assert again.cut_to(200) == 1
    assert [r["timesteps"] for r in again.rows] == ["100", "200"]
    with (tmp_path / layout.EVALUATIONS).open() as fh:
        assert [(r["timesteps"], r["success_rate"], r["shaped_return"]) for r in csv.DictReader(fh)] == \
            [("100", "", ""), ("200", "", "")]

    saved: list[tuple[float, float]] = []
    best = BestModel(tmp_path, Phases(0.0))
    for successes, ret in (((0.0,), 9.0), ((1.0,), 1.0), ((0.0,), 50.0), ((1.0,), 2.0)):
        before = best.score
        with mock.patch.object(checkpoint, "save_model") as save:
            best.offer(object(), EvalResult(returns=(ret,), lengths=(5,), successes=successes))  # type: ignore[arg-type]
        if save.called:
            saved.append(best.score)
        else:
            assert best.score == before
    assert saved == [(0.0, 9.0), (1.0, 1.0), (1.0, 2.0)]  # the return of 50 without success is not better
