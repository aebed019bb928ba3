"""Run-folder layout, atomic writes, and loading a run back from its folder alone.

``runs/<task>/<algo>/<timestamp>-s<seed>/`` holds ``config.yml`` (the resolved config),
``command.txt``, ``meta.yml`` (seed, package versions, device), ``model.zip``, ``best_model.zip``,
``vecnormalize.pkl`` and ``best_vecnormalize.pkl`` where used, ``checkpoints/``, ``evaluations.csv`` and ``tb/`` (TensorBoard).
Every file is written under a temporary name and renamed into place, so a kill never leaves a
half-written file.
"""

from __future__ import annotations

import contextlib
import os
import platform
import shlex
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import Any

import yaml

from zoo.algos import TABULAR_NAMES, get_algo
from zoo.config import SUITE_KEYS, Hyperparams, read_yaml, validate
from zoo.errors import ZooError

CONFIG = "config.yml"
MODEL = "model.zip"
BEST_MODEL = "best_model.zip"
VECNORMALIZE = "vecnormalize.pkl"
BEST_VECNORMALIZE = "best_vecnormalize.pkl"  # the statistics best_model.zip was evaluated with
EVALUATIONS = "evaluations.csv"
PACKAGES = ("robot-zoo", "stable-baselines3", "sb3-contrib", "torch", "gymnasium",
            "gymnasium-robotics", "mujoco", "dm-control", "shimmy", "ale-py", "numpy", "sbx-rl", "jax")


@contextlib.contextmanager
def atomic_path(path: Path) -> Iterator[Path]:
    """Yield a temporary sibling of ``path``; on success rename it over ``path``, else remove it."""
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def clean_temporaries(run: Path) -> None:
    """Remove what a killed process left mid-write (``atomic_path``'s hidden temporaries)."""
    for stale in run.rglob(".*.tmp*"):
        if stale.is_file():
            stale.unlink(missing_ok=True)


def write_text(path: Path, text: str) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(text)


def write_yaml(path: Path, data: Any) -> None:
    write_text(path, yaml.safe_dump(data, sort_keys=False))


@dataclass(frozen=True)
class RunSpec:
    """What a run folder says about how its run was made."""

    path: Path
    task: str
    algo: str
    seed: int
    hyperparams: Hyperparams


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


def package_versions() -> dict[str, str]:
    versions = {}
    for name in PACKAGES:
        with contextlib.suppress(metadata.PackageNotFoundError):
            versions[name] = metadata.version(name)
    return versions


def resolved(hp: Hyperparams) -> dict[str, Any]:
    """The config as data: every suite setting with its value, and the algorithm keys the config
    set (the rest are the SB3 defaults of the recorded package versions)."""
    data = hp.model_dump(mode="json", exclude_none=True)
    return {k: v for k, v in data.items() if k in SUITE_KEYS or k in hp.model_fields_set}


def write_run_files(spec: RunSpec, device: str, argv: list[str] | None = None) -> None:
    """Write the resolved config, the exact command line and the environment of a new run."""
    hp = resolved(spec.hyperparams)
    write_yaml(spec.path / CONFIG, {"task": spec.task, "algo": spec.algo, "seed": spec.seed,
                                    "hyperparams": hp})
    write_text(spec.path / "command.txt", shlex.join(argv if argv is not None else sys.argv) + "\n")
    write_yaml(spec.path / "meta.yml", {
        "seed": spec.seed, "backend": spec.hyperparams.backend, "device": device, "python": platform.python_version(),
        "platform": platform.platform(), "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "packages": package_versions(),
    })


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
    if data["algo"] in TABULAR_NAMES:
        from zoo.tabular_run import validate as validate_tabular

        hp = validate_tabular(data["hyperparams"], f"{config_file}: hyperparams")
        return RunSpec(path=path, task=str(data["task"]), algo=str(data["algo"]), seed=data["seed"],
                       hyperparams=hp)  # type: ignore[arg-type]
    algo = get_algo(str(data["algo"]))
    hp = validate(data["hyperparams"], algo, f"{config_file}: hyperparams")
    return RunSpec(path=path, task=str(data["task"]), algo=algo.name, seed=data["seed"], hyperparams=hp)
