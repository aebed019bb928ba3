"""``zoo show RUN``: a PNG of a run (matplotlib): the learning curve from evaluations.csv (true
return, and the shaped return where the run was shaped) and, for a grid world, the value function
as a heat map with the greedy policy as arrows."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from zoo.config.algos import get_algo
from zoo.core import figures
from zoo.core.errors import ZooError
from zoo.runs import layout

ARROW = {"up": (0, -0.3), "right": (0.3, 0), "down": (0, 0.3), "left": (-0.3, 0)}


def _curve(ax, run: Path) -> None:
    path = run / layout.EVALUATIONS
    if not path.is_file():
        raise ZooError(f"{run} has no {layout.EVALUATIONS} yet; nothing to show")
    rows = layout.evaluations(run)
    if not rows:
        raise ZooError(f"{path} has no evaluations yet; nothing to show")
    steps = np.array([float(r["timesteps"]) for r in rows])
    mean = np.array([float(r["mean_return"]) for r in rows])
    std = np.array([float(r["std_return"]) for r in rows])
    ax.plot(steps, mean, marker="o", label="true return (evaluation)")
    ax.fill_between(steps, mean - std, mean + std, alpha=0.2)
    shaped = [(float(r["timesteps"]), float(r["shaped_return"])) for r in rows if r.get("shaped_return")]
    if shaped:  # rows before the first training episode ended have none
        ax.plot(*zip(*shaped), marker=".", linestyle="--", label="shaped return (training)")
    if rows[0].get("success_rate"):
        twin = ax.twinx()
        twin.plot(steps, [float(r["success_rate"]) for r in rows], color="tab:green", label="success")
        twin.set_ylim(-0.05, 1.05)
        twin.set_ylabel("success rate")
    ax.set_xlabel("environment steps")
    ax.set_ylabel("return")
    ax.legend(loc="best")
    ax.grid(alpha=0.3)


def _grid(ax, task: str, Q: np.ndarray) -> None:
    import tasks
    from zoo.learners.tabular.methods import greedy

    mdp = tasks.get(task).tables()
    rows, cols = mdp.shape
    values = np.full((rows, cols), np.nan)
    pi = greedy(Q)
    first: dict[tuple[int, int], int] = {}
    for s, cell in enumerate(mdp.cells):  # the start's view: no bonus cell visited yet
        first.setdefault(cell, s)
    for (r, c), s in first.items():
        values[r, c] = Q[s].max()
    image = ax.imshow(values, cmap="viridis")
    ax.figure.colorbar(image, ax=ax, label="max_a Q(s, a)")
    for (r, c), s in first.items():
        label = mdp.labels.get((r, c), "")
        if mdp.terminal[s]:
            ax.text(c, r, label, ha="center", va="center", color="white", fontsize=12, weight="bold")
            continue
        dx, dy = ARROW[mdp.actions[pi[s]]]
        ax.arrow(c - dx / 2, r - dy / 2, dx, dy, head_width=0.15, color="white")
        if label:
            ax.text(c - 0.35, r - 0.3, label, color="white", fontsize=9)
    ax.set_xticks(range(cols))
    ax.set_yticks(range(rows))
    ax.set_title(f"{task}: value and greedy policy")


def show(run: Path, out: Path | None = None) -> Path:
    plt = figures.pyplot()
    spec = layout.load_run(run)
    grid = get_algo(spec.algo).tabular
    fig, axes = plt.subplots(1, 2 if grid else 1, figsize=(12 if grid else 7, 4.5))
    axes = np.atleast_1d(axes)
    _curve(axes[0], run)
    axes[0].set_title(f"{spec.task} / {spec.algo}: learning curve")
    if grid:
        from zoo.learners.tabular import learner as tabular

        _grid(axes[1], spec.task, tabular.load(spec))
    fig.tight_layout()
    out = out or run / "show.png"
    if out.suffix != ".png":
        raise ZooError(f"--out {out}: the picture is a .png file")
    return figures.save_png(fig, out)
