"""The reward-hacking alarm: the shaped return keeps rising while the true return (or success)
falls or stays flat over a window of evaluations. Prints a warning and appends to alerts.csv."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from zoo.runs import layout

ALERTS = "alerts.csv"


class HackingAlarm:
    def __init__(self, run: Path, window: int = 5) -> None:
        self.run, self.window = run, window
        self.points: list[tuple[int, float, float]] = []
        self.alerts: list[dict] = []

    def update(self, step: int, shaped: float, true: float) -> bool:
        """Add one evaluation; True when the alarm fires at it."""
        self.points.append((step, shaped, true))
        if len(self.points) < self.window:
            return False
        steps, shaped_v, true_v = map(np.asarray, zip(*self.points[-self.window:]))
        shaped_slope = float(np.polyfit(steps, shaped_v, 1)[0])
        true_slope = float(np.polyfit(steps, true_v, 1)[0])
        if shaped_slope > 0 and true_slope <= 1e-12 and shaped_v[-1] > shaped_v[0]:
            message = (f"reward hacking? over the last {self.window} evaluations the shaped return rose "
                       f"{shaped_v[0]:.2f} -> {shaped_v[-1]:.2f} while the true return went "
                       f"{true_v[0]:.2f} -> {true_v[-1]:.2f}")
            self.alerts.append({"timesteps": step, "shaped_return": round(shaped, 4),
                                "true_return": round(true, 4), "message": message})
            layout.write_csv(self.run / ALERTS, self.alerts)
            if len(self.alerts) == 1:  # one line on the terminal; every firing goes to alerts.csv
                print(f"warning: {message} (step {step:,d}; further alerts in {self.run / ALERTS})",
                      file=sys.stderr, flush=True)
            return True
        return False
