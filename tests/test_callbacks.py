"""Training callbacks: what a run writes to TensorBoard besides SB3's own scalars; the stop on a signal."""

from __future__ import annotations

import os
import signal
from pathlib import Path

import pytest
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from zoo.learners.sb3.callbacks import StopOnSignal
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
