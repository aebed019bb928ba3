"""Run-folder layout, atomic writes, and loading a run back from its folder alone.

``runs/<task>/<algo>/<timestamp>-s<seed>/`` holds ``config.yml`` (the resolved config),
``command.txt``, ``meta.yml`` (seed, package versions, device), ``model.zip``, ``best_model.zip``,
``vecnormalize.npz`` and ``best_vecnormalize.npz`` where used, ``checkpoints/``, ``evaluations.csv``,
``status.yml`` and ``tb/`` (TensorBoard); a tabular run holds ``q_table.npy`` instead of the models.
Every file is written under a temporary name, flushed to disk and renamed into place, so a kill or
a power cut never leaves a half-written file.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import platform
import shlex
import time
import zipfile
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from zoo.config import schema
from zoo.config.algos import get_algo
from zoo.config.loading import read_yaml
from zoo.config.schema import Hyperparams, TabularHyperparams
from zoo.core.atomic import atomic_path
from zoo.core.errors import ZooError
from zoo.core.timing import Phases

CONFIG = "config.yml"
MODEL = "model.zip"
BEST_MODEL = "best_model.zip"
VECNORMALIZE = "vecnormalize.npz"  # arrays + JSON (zoo.runs.weights): never a pickle
BEST_VECNORMALIZE = "best_vecnormalize.npz"  # the statistics best_model.zip was evaluated with
LEGACY_STATS = {VECNORMALIZE: "vecnormalize.pkl", BEST_VECNORMALIZE: "best_vecnormalize.pkl"}
EVALUATIONS = "evaluations.csv"
STATUS = "status.yml"  # finished | interrupted | diverged | disk full, with the step reached
COMMAND = "command.txt"
META = "meta.yml"
# Each env a run makes is seeded from the run's seed plus its own offset, so that no two of them
# play the same episodes: training envs use the seed itself.
EVAL_SEED = 10_000  # the periodic evaluations during training
FRESH_SEED = 20_000  # zoo eval, and the evaluations of a tabular run
RECORD_SEED = 30_000  # zoo record
RECORD_EVERY_SEED = 40_000  # --record-every's episodes during training (plus the step)
RECORD_EVAL_SEED = 100_000  # bench-learn's fresh evaluation for a validation record
PACKAGES = ("robot-zoo", "stable-baselines3", "sb3-contrib", "torch", "gymnasium",
            "gymnasium-robotics", "mujoco", "dm-control", "shimmy", "ale-py", "numpy", "sbx-rl", "jax")


def clean_temporaries(run: Path) -> None:
    """Remove what a killed process left mid-write: ``atomic_path``'s hidden temporaries, and the
    snapshots and logs of ``--record-every`` workers killed before they could remove their own."""
    for pattern in (".*.tmp*", "rollouts/.snapshot-*", "rollouts/.record-*.log"):
        for stale in run.glob(pattern) if "/" in pattern else run.rglob(pattern):
            if stale.is_file():
                stale.unlink(missing_ok=True)


def write_text(path: Path, text: str) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(text)


def write_yaml(path: Path, data: Any) -> None:
    write_text(path, yaml.safe_dump(data, sort_keys=False))


def evaluations(run: Path) -> list[dict[str, str]]:
    """The rows of ``run``'s ``evaluations.csv`` as written (strings; the columns of
    ``zoo.learners.sb3.scorekeeping.EVAL_COLUMNS``, the tabular learner's fewer), [] where it has none."""
    path = run / EVALUATIONS
    if not path.is_file():
        return []
    with path.open(newline="") as fh:
        return list(csv.DictReader(fh))


def write_csv(path: Path, rows: Sequence[dict[str, Any]], columns: Iterable[str] | None = None) -> None:
    """Rows as CSV with a header (``columns``, else the first row's keys), atomically."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=list(columns if columns is not None else rows[0]))
    writer.writeheader()
    writer.writerows(rows)
    write_text(path, buf.getvalue())


def write_status(run: Path, status: str, steps: int, solved: str | None = None,
                 phases: Phases | None = None, timed_out: str | None = None) -> None:
    """``solved``: the ``stop_when`` condition that ended a finished run before its budget;
    ``timed_out``: the time limit that did; ``phases``: where this process's wall-clock went and
    how busy other processes kept the machine meanwhile (``zoo.core.timing``)."""
    timed = {"seconds": phases.seconds(), "machine": phases.share.summary()} if phases else {}
    write_yaml(run / STATUS, {"status": status, "steps": int(steps), **({"solved": solved} if solved else {}),
                              **({"timed_out": timed_out} if timed_out else {}), **timed})


def read_status(run: Path) -> dict[str, Any]:
    """``status.yml`` as a mapping; empty when the run has none (it was killed, or is running)."""
    data = read_yaml(run / STATUS) if (run / STATUS).is_file() else {}
    return data if isinstance(data, dict) else {}


@dataclass(frozen=True)
class RunSpec:
    """What a run folder says about how its run was made."""

    path: Path
    task: str
    algo: str
    seed: int
    hyperparams: Hyperparams | TabularHyperparams

    @property
    def deep(self) -> Hyperparams:
        """The settings of a deep-RL run (commands check for a tabular one first, with their own message)."""
        if not isinstance(self.hyperparams, Hyperparams):
            raise ZooError(f"{self.path} is a tabular run ({self.algo}): it has no model, network or env settings")
        return self.hyperparams


def new_run_dir(runs_dir: Path, task: str, algo: str, seed: int) -> Path:
    """Create a fresh, uniquely named run folder."""
    base = runs_dir / task / algo
    base.mkdir(parents=True, exist_ok=True)
    stamp = time.strftime("%Y%m%d-%H%M%S")
    for n in range(1000):
        path = base / (f"{stamp}-s{seed}" + (f"-{n}" if n else ""))
        try:
            path.mkdir()
            return path
        except FileExistsError:
            continue
    raise ZooError(f"could not create a new run folder under {base}")


def stats_file(run: Path, model: str = MODEL) -> Path:
    """The VecNormalize statistics that belong to ``model`` (``best_model.zip`` has its own)."""
    return run / (BEST_VECNORMALIZE if model == BEST_MODEL else VECNORMALIZE)


def convert_hint(run: Path | str) -> str:
    return f"convert it on a machine where you trust its files: zoo convert {run}"


def stats_for(spec: RunSpec, which: str = MODEL, run: Path | None = None) -> Path | None:
    """The statistics ``which`` acts with, or None for a run that does not normalise; a missing
    file is a ZooError, and a pickle from before safe loading names the command that converts it
    (for ``run``, where ``spec.path`` is one of its checkpoints)."""
    if isinstance(spec.hyperparams, TabularHyperparams) or not spec.hyperparams.normalize:
        return None
    path = stats_file(spec.path, which)
    if path.is_file():
        if (spec.path / which).is_file():
            check_pair(spec.path / which, path)
        return path
    legacy = spec.path / LEGACY_STATS[path.name]
    if legacy.is_file():
        raise ZooError(f"{legacy} is a pickle (made before safe loading), which zoo never opens; "
                       f"{convert_hint(run or spec.path)}")
    todo = (" (runs made before it was saved with best_model.zip); evaluate model.zip instead (no --best), "
            "or retrain" if which == BEST_MODEL else "; retrain it")
    raise ZooError(f"{spec.path} normalises observations but has no {path.name}{todo}")


def check_pair(model: Path, stats: Path) -> None:
    """Refuse, in one line, statistics saved with another step's model (``model_step`` in their
    settings, ``num_timesteps`` in the plain JSON of the model's ``data``): a kill between the two
    renames of ``zoo.runs.checkpoint.save_model``. Files from before the step was kept pass."""
    try:
        with np.load(stats, allow_pickle=False) as data:
            step = json.loads(str(data["__settings__"])).get("model_step")
        with zipfile.ZipFile(model) as archive:
            trained = json.loads(archive.read("data")).get("num_timesteps")
    except (OSError, ValueError, KeyError, zipfile.BadZipFile):
        return  # unreadable: the loader that reads it says so
    if isinstance(step, int) and isinstance(trained, int) and step != trained:
        raise ZooError(f"{stats.name} was saved with the model of step {step:,d}, but {model} is of step "
                       f"{trained:,d} (the run was stopped between writing them): resume the run to write "
                       f"both again, or evaluate its newest checkpoint")


def package_versions() -> dict[str, str]:
    versions = {}
    for name in PACKAGES:
        with contextlib.suppress(metadata.PackageNotFoundError):
            versions[name] = metadata.version(name)
    return versions


def resolved(hp: Hyperparams | TabularHyperparams) -> dict[str, Any]:
    """The config as data, as ``config.yml`` and validation records hold it."""
    return hp.as_data()


def write_run(spec: RunSpec, command: Sequence[str], device: str, backend: str) -> None:
    """Write what every new run folder holds before training starts: the resolved config, the
    command that reproduces the run (given by the caller: the CLI's own, or the ``zoo train``
    command of a tuning trial) and the environment it ran in."""
    write_config(spec)
    write_text(spec.path / COMMAND, shlex.join(command) + "\n")
    write_yaml(spec.path / META, {
        "seed": spec.seed, "backend": backend, "device": device, "python": platform.python_version(),
        "platform": platform.platform(), "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "packages": package_versions(),
    })


def write_config(spec: RunSpec) -> None:
    """Write the run's ``config.yml`` (atomically): its task, algorithm, seed and resolved config."""
    write_yaml(spec.path / CONFIG, {"task": spec.task, "algo": spec.algo, "seed": spec.seed,
                                    "hyperparams": resolved(spec.hyperparams)})


def append_command(run: Path, line: str) -> None:
    """Add a line (``# resumed at step N: ...``) to the run's ``command.txt``."""
    path = run / COMMAND
    write_text(path, (path.read_text() if path.is_file() else "") + line.rstrip("\n") + "\n")


def load_run(path: Path) -> RunSpec:
    """Read a run folder's config back, validated; a folder that is not a run is a ZooError."""
    if not path.is_dir():
        raise ZooError(f"run folder {str(path)!r} does not exist; pass a folder printed by `zoo train`")
    config_file = path / CONFIG
    if not config_file.is_file():
        raise ZooError(f"{path} is not a run folder (no {CONFIG}); pass a folder printed by `zoo train`")
    data = read_yaml(config_file)
    if not isinstance(data, dict) or not {"task", "algo", "seed", "hyperparams"} <= set(data):
        raise ZooError(f"{config_file}: not a run config (needs task, algo, seed, hyperparams)")
    if not isinstance(data["seed"], int) or isinstance(data["seed"], bool):
        raise ZooError(f"{config_file}: seed must be an integer, got {data['seed']!r}")
    algo = get_algo(str(data["algo"]))
    hp = schema.validate(data["hyperparams"], algo, f"{config_file}: hyperparams")
    return RunSpec(path=path, task=str(data["task"]), algo=algo.name, seed=data["seed"], hyperparams=hp)
