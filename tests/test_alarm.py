"""The reward-hacking alarm on hand-made evaluation series."""

from __future__ import annotations

import csv
from pathlib import Path

from zoo.learners.alarm import ALERTS, HackingAlarm


def _feed(alarm: HackingAlarm, shaped: list[float], true: list[float]) -> list[bool]:
    return [alarm.update(1000 * (k + 1), s, t) for k, (s, t) in enumerate(zip(shaped, true))]


def test_fires_when_the_shaped_return_rises_and_the_true_one_does_not(tmp_path: Path, capsys) -> None:
    alarm = HackingAlarm(tmp_path, window=3)
    fired = _feed(alarm, [1, 2, 3, 4], [5, 5, 4, 3])
    assert fired == [False, False, True, True]  # not before a whole window
    rows = list(csv.DictReader((tmp_path / ALERTS).open()))
    assert [int(r["timesteps"]) for r in rows] == [3000, 4000]
    assert capsys.readouterr().err.count("reward hacking?") == 1  # one line; the rest in alerts.csv


def test_quiet_while_both_rise_or_the_shaped_return_falls(tmp_path: Path) -> None:
    assert not any(_feed(HackingAlarm(tmp_path, window=3), [1, 2, 3, 4], [0, 1, 2, 3]))
    assert not any(_feed(HackingAlarm(tmp_path, window=3), [4, 3, 2, 1], [1, 1, 1, 1]))
    assert not (tmp_path / ALERTS).exists()
