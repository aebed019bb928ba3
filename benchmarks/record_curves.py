"""Records side by side: the fresh success of each periodic evaluation against environment steps
and against wall-clock minutes, one row per task, one colour per record, from the records' curves
(``<task>.<algo>.csv`` in a record folder, or a record kept beside the benchmarks).

    python -m benchmarks.record_curves adroit  # from scratch against expert and human demonstrations
    python -m benchmarks.record_curves hand    # hand-manipulate's overlapped loop against the one it replaced
    python -m benchmarks.record_curves in-hand # the egg, pen and block rotate-xyz: dense recipe and sparse

Each figure is written into ``hyperparams/records/`` (``--out`` elsewhere), where the docs find it.
"""

from __future__ import annotations

import argparse
import csv
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from zoo.config.records import RECORDS_DIR
from zoo.core import figures


@dataclass(frozen=True)
class Figure:
    tasks: tuple[str, ...]
    algo: str
    sources: dict[str, str]  # a label per record, in drawing order: its curve's path, {task} and {algo} filled in
    out: Path
    minutes: str  # the wall-clock axis' label: which machine, and whether the seeds had it alone
    target: float

    def curve(self, label: str, task: str) -> Path:
        return Path(self.sources[label].format(task=task, algo=self.algo))


CURVE = "{task}.{algo}.csv"
RESULTS = Path(__file__).resolve().parent / "results"
FIGURES = {
    "adroit": Figure(("adroit-door", "adroit-hammer", "adroit-pen", "adroit-relocate"), "sac",
                     {"from scratch": f"{RECORDS_DIR}/{CURVE}",
                      "expert demonstrations": f"{RECORDS_DIR}/demos/expert/{CURVE}",
                      "human demonstrations": f"{RECORDS_DIR}/demos/human/{CURVE}"},
                     RECORDS_DIR / "adroit-demos.png",
                     "wall-clock minutes (this machine; from-scratch seeds shared it)", 0.8),
    "hand": Figure(("hand-manipulate",), "tqc",
                   {"before: envs in the learner's process, 1M steps": f"{RESULTS}/{{task}}-inprocess.{{algo}}.csv",
                    "shipped: envs in subprocesses, overlap_updates, 85 min": f"{RECORDS_DIR}/{CURVE}"},
                   RECORDS_DIR / "hand-manipulate.tqc.overlap-compare.png",
                   "wall-clock minutes (2-core AMD EPYC)", 0.8),
    "in-hand": Figure(("hand-egg", "hand-pen", "hand-block"), "tqc",
                      {"sparse reward (distance_reward: 0; hyperparams/sparse/)": f"{RECORDS_DIR}/sparse/{CURVE}",
                       "shipped: sparse + dense term (distance_reward: 1)": f"{RECORDS_DIR}/{CURVE}"},
                      RECORDS_DIR / "in-hand.tqc.png",
                      "wall-clock minutes (AMD EPYC, one core a seed)", 0.5),
}
COLOURS = ("grey", "tab:blue", "tab:orange")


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


def draw(figure: Figure, out: Path) -> int:
    """The figure's curves into ``out``, a row per task that has one (a task not trained yet is left
    out); how many seeds' curves it drew."""
    plt = figures.pyplot()
    found = {task: {label: curves(figure.curve(label, task)) for label in figure.sources} for task in figure.tasks}
    shown = [task for task in figure.tasks if any(found[task].values())]
    if not shown:
        return 0
    fig, axes = plt.subplots(len(shown), 2, figsize=(10, 2.6 * len(shown) + 0.4), sharey=True, squeeze=False)
    drawn = 0
    for row, task in zip(axes, shown):
        for label, colour in zip(figure.sources, COLOURS):
            seeds = found[task][label]
            for i, points in enumerate(seeds.values()):
                steps, minutes, success = map(np.array, zip(*sorted(points)))
                name = f"{label} ({len(seeds)} seed{'s' if len(seeds) > 1 else ''})" if i == 0 else None
                row[0].plot(steps, success, color=colour, marker=".", label=name)
                row[1].plot(minutes, success, color=colour, marker=".")
                drawn += 1
        row[0].set(ylabel=f"{task}\nfresh success", xlabel="environment steps")
        row[1].set(xlabel=figure.minutes)
        row[0].legend(fontsize=7, loc="upper left")
        for ax in row:
            ax.axhline(figure.target, color="black", lw=0.6, ls=":")
            ax.grid(alpha=0.3)
    if drawn:
        fig.tight_layout()
        figures.save_png(fig, out, dpi=100)
    plt.close(fig)
    return drawn


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("figure", choices=sorted(FIGURES))
    parser.add_argument("--out", type=Path, help="where to write the PNG (default: beside its records)")
    args = parser.parse_args(argv)
    figure = FIGURES[args.figure]
    out = args.out or figure.out
    if not draw(figure, out):
        print(f"no record of {', '.join(figure.tasks)} has a curve", file=sys.stderr)
        return 1
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
