"""Evaluating a run from its folder: the best model is scored with the statistics it was best with."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from zoo.core.errors import ZooError
from zoo.runs import layout
from zoo.train import evaluate_run, train


def _count(stats: Path) -> float:
    with np.load(stats, allow_pickle=False) as data:
        return float(data["obs/observation/count"])


def test_best_model_keeps_the_normalisation_statistics_it_was_best_with(tmp_path: Path) -> None:
    """fetch-reach normalises observations and training keeps updating the statistics after the best
    evaluation; best_model.zip must be scored with the statistics of its own moment."""
    result = train("fetch-reach", "sac", steps=600, runs_dir=tmp_path, quiet=True,
                   overrides=["eval_freq=200", "learning_starts=10000"])
    run = result.run
    with (run / layout.EVALUATIONS).open() as fh:
        rows = list(csv.DictReader(fh))
    scores = [(float(r["success_rate"]), float(r["mean_return"])) for r in rows]
    best_step = int(rows[scores.index(max(scores))]["timesteps"])  # the first of the best, as kept
    best, final = layout.stats_file(run, layout.BEST_MODEL), layout.stats_file(run, layout.MODEL)
    assert best.name == layout.BEST_VECNORMALIZE and best.is_file()
    assert abs(_count(best) - best_step) <= 2, (best_step, _count(best))  # one update a step (and a reset)
    assert abs(_count(final) - 600) <= 2
    assert len(evaluate_run(run, 2, layout.BEST_MODEL).returns) == 2

    best.unlink()  # a run folder made before the statistics were kept with the best model
    with pytest.raises(ZooError, match="has no best_vecnormalize.npz .*evaluate model.zip instead"):
        evaluate_run(run, 2, layout.BEST_MODEL)
