"""What a study leaves in its folder: ``trials.csv``, PNG plots (matplotlib), and the best trial
exported as a config block that ``zoo train --config`` (or ``hyperparams/<algo>.yml``) accepts."""

from __future__ import annotations

import contextlib
import warnings
from pathlib import Path
from typing import Any

import optuna
from optuna.trial import TrialState

from zoo.core import figures
from zoo.core.errors import ZooError
from zoo.runs import layout


def write_trials_csv(study: optuna.Study, path: Path) -> None:
    trials = study.get_trials(deepcopy=False)
    params = sorted({k for t in trials for k in t.params})
    n_values = len(study.directions)
    fields = ["number", "state", *[f"value_{i}" if n_values > 1 else "value" for i in range(n_values)],
              "duration_s", *params, "reason"]
    rows = []
    for t in trials:
        values = t.values or [None] * n_values
        row = {"number": t.number, "state": t.state.name,
               "duration_s": round(t.duration.total_seconds(), 2) if t.duration else "",
               "reason": t.user_attrs.get("reason", "")}
        row.update({fields[2 + i]: v for i, v in enumerate(values)})
        row.update({k: t.params.get(k, "") for k in params})
        rows.append(row)
    if shipped := study.user_attrs.get("baseline"):  # zoo tune --baseline: the shipped config, first
        values = [shipped["value"], shipped["wall_s"]][:n_values]
        rows.insert(0, {"number": "shipped", "state": "BASELINE", "duration_s": shipped["wall_s"],
                        **{fields[2 + i]: v for i, v in enumerate(values)},
                        "reason": "the shipped config, trained with the trials' budget"})
    layout.write_csv(path, rows, fields)


def write_plots(study: optuna.Study, folder: Path) -> list[Path]:
    """Optimisation history, parameter importances and parallel coordinates, where there is enough
    data for each (importances need two complete trials that differ)."""
    from optuna.visualization import matplotlib as ovm

    figures.pyplot()  # the Agg backend, before Optuna's plots import pyplot

    complete = [t for t in study.get_trials(deepcopy=False) if t.state == TrialState.COMPLETE]
    if not complete:
        return []
    target = (lambda t: t.values[0]) if len(study.directions) > 1 else None
    metric = study.user_attrs.get("metric", "return")
    name = "success rate" if metric == "success" else "mean true return"
    plots = {"history": lambda: ovm.plot_optimization_history(study, target=target, target_name=name),
             "parallel_coordinates": lambda: ovm.plot_parallel_coordinate(study, target=target,
                                                                          target_name=name)}
    if len(complete) >= 2:
        plots["importances"] = lambda: ovm.plot_param_importances(study, target=target, target_name=name)
    written = []
    for key, plot in plots.items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            try:
                ax = plot()
            except (ValueError, RuntimeError, ZeroDivisionError):
                continue  # e.g. importances when every complete trial has the same value
        fig: Any = (ax.flat[0] if hasattr(ax, "flat") else ax).figure  # a matplotlib Figure
        fig.set_size_inches(10, 6)
        written.append(figures.save_png(fig, folder / f"{key}.png", bbox_inches="tight"))
    return written


def best_trial(study: optuna.Study) -> optuna.trial.FrozenTrial:
    complete = [t for t in study.get_trials(deepcopy=False) if t.state == TrialState.COMPLETE]
    if not complete:
        raise ZooError(f"study {study.study_name!r} has no complete trial to export yet")
    if len(study.directions) > 1:  # best first objective on the Pareto front
        return max(study.best_trials, key=lambda t: t.values[0])
    return study.best_trial


def export_block(study: optuna.Study) -> tuple[str, str, dict]:
    """(task, algo, config block) of the best trial."""
    trial = best_trial(study)
    task, algo = study.user_attrs.get("task"), study.user_attrs.get("algo")
    if not task or not algo or "config" not in trial.user_attrs:
        raise ZooError(f"study {study.study_name!r} was not made by zoo tune (no task/config recorded)")
    return task, algo, dict(trial.user_attrs["config"])


def write_export(study: optuna.Study, path: Path) -> Path:
    task, algo, block = export_block(study)
    trial = best_trial(study)
    header = (f"# {algo} config for {task} from study {study.study_name!r}, trial {trial.number} "
              f"(value {trial.values[0]:.4g}).\n# Paste the block into hyperparams/{algo}.yml or pass "
              f"this file to: zoo train {task} --algo {algo} --config {path.name}\n")
    import yaml

    layout.write_text(path, header + yaml.safe_dump({task: block}, sort_keys=False))
    return path


def report(study: optuna.Study, folder: Path) -> list[Path]:
    """Write every result file of a study into its folder; returns the paths written."""
    folder.mkdir(parents=True, exist_ok=True)
    write_trials_csv(study, folder / "trials.csv")
    written = [folder / "trials.csv", *write_plots(study, folder)]
    with contextlib.suppress(ZooError):  # no complete trial yet
        written.append(write_export(study, folder / f"best-{study.user_attrs.get('algo', 'algo')}.yml"))
    return written


def export(target: str, storage_url: str | None, runs_dir: Path, out: Path | None) -> Path:
    """``zoo tune --export``: a study folder, a study name, or a run folder -> a config file."""
    import yaml

    from zoo.config.loading import read_yaml
    from zoo.search.storage import open_storage
    from zoo.search.tune import study_dir

    path = Path(target)
    if (path / layout.CONFIG).is_file():  # a run folder: its resolved config, as a block
        spec = layout.load_run(path)
        out = out or path / f"exported-{spec.algo}.yml"
        layout.write_text(out, f"# {spec.algo} config of run {path}\n"
                        + yaml.safe_dump({spec.task: layout.resolved(spec.hyperparams)}, sort_keys=False))
        return out
    if (path / "study.yml").is_file():
        folder, name = path, str((read_yaml(path / "study.yml") or {}).get("study", path.name))
    else:
        folder, name = study_dir(runs_dir, target), target
        if storage_url is None and not (folder / "journal.log").is_file():
            raise ZooError(f"{target!r} is neither a run folder, a study folder nor a study in "
                           f"{folder}; pass a folder printed by zoo tune or --storage URL")
    storage = open_storage(storage_url, folder)
    try:
        study = optuna.load_study(study_name=name, storage=storage)
    except KeyError:
        raise ZooError(f"no study {name!r} in that storage") from None
    return write_export(study, out or folder / f"best-{study.user_attrs.get('algo', 'algo')}.yml")
