"""The Adroit tasks with and without demonstrations, side by side: fresh success against environment
steps and against wall-clock minutes, one row per task, from the records' curves (the from-scratch
records in ``hyperparams/records/``, those with demonstrations in ``hyperparams/records/demos/<protocol>/``).

    python -m benchmarks.demos_curves        # writes hyperparams/records/adroit-demos.png
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np

from zoo.config.records import RECORDS_DIR
from zoo.core import figures

TASKS = ("adroit-door", "adroit-hammer", "adroit-pen", "adroit-relocate")
KINDS = {"from scratch": RECORDS_DIR, "expert demonstrations": RECORDS_DIR / "demos" / "expert",
         "human demonstrations": RECORDS_DIR / "demos" / "human"}
OUT = RECORDS_DIR / "adroit-demos.png"


def curves(path: Path) -> dict[str, list[tuple[int, float, float]]]:
    """Per seed: (steps, minutes, success) of each evaluation."""
    found: dict[str, list[tuple[int, float, float]]] = {}
    if not path.is_file():
        return found
    with path.open() as fh:
        for row in csv.DictReader(fh):
            if row.get("success_rate", "") != "":
                found.setdefault(row["seed"], []).append(
                    (int(row["timesteps"]), float(row["wall_s"] or "nan") / 60, float(row["success_rate"])))
    return found


def main() -> int:
    plt = figures.pyplot()
    fig, axes = plt.subplots(len(TASKS), 2, figsize=(10, 2.6 * len(TASKS)), sharey=True)
    drawn = 0
    for row, task in zip(axes, TASKS):
        for (kind, folder), colour in zip(KINDS.items(), ("grey", "tab:blue", "tab:orange")):
            seeds = curves(folder / f"{task}.sac.csv")
            for i, points in enumerate(seeds.values()):
                steps, minutes, success = map(np.array, zip(*sorted(points)))
                label = f"{kind} ({len(seeds)} seed{'s' if len(seeds) > 1 else ''})" if i == 0 else None
                row[0].plot(steps, success, color=colour, marker=".", label=label)
                row[1].plot(minutes, success, color=colour, marker=".")
                drawn += 1
        row[0].set(ylabel=f"{task}\nfresh success", xlabel="environment steps")
        row[1].set(xlabel="wall-clock minutes (this machine; from-scratch seeds shared it)")
        row[0].legend(fontsize=7, loc="upper left")
        for ax in row:
            ax.axhline(0.8, color="black", lw=0.6, ls=":")
            ax.grid(alpha=0.3)
    if not drawn:
        print("no Adroit record has a curve", file=sys.stderr)
        return 1
    fig.tight_layout()
    figures.save_png(fig, OUT, dpi=100)
    print(OUT)
    return 0


if __name__ == "__main__":
    sys.exit(main())
