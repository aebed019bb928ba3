"""A campaign file: which runs to make (tasks x algorithms x seeds), read as data and checked whole
before anything starts, each cell's config resolved as ``zoo train`` would resolve it.

    runs_dir: campaign/          # every node must see it (a shared folder; local on one machine)
    runs:
      - {task: cartpole, algo: ppo, seeds: [0, 1, 2]}
      - {task: fetch-push, seeds: 3, set: {n_timesteps: 300000}}

``seeds`` is a list or a count (``3``: seeds 0, 1, 2); ``set`` holds the ``--set`` overrides of
``zoo train`` as a mapping (dotted keys or nested mappings); ``steps`` is ``--steps``. A cell is one
run: its folder lives under ``<runs_dir>/<task>/<algo>/<cell name>/``, so a restarted campaign finds it.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError

import tasks
from zoo.config import loading, records
from zoo.config.algos import get_algo
from zoo.config.schema import check_known, first_error
from zoo.core.errors import ZooError


class Entry(BaseModel):
    model_config = ConfigDict(extra="forbid")

    task: str
    algo: str | None = None
    seeds: int | list[int] = Field(default=1)
    steps: int | None = Field(default=None, gt=0)
    set: dict[str, Any] = Field(default_factory=dict)  # zoo train's --set, as a mapping
    record: bool = False  # add each finished seed to its validation record (benchmarks.learn --add)
    ship: bool = False  # ship a finished run whose seed is its record's median (benchmarks.ship --if-median)


class CampaignFile(BaseModel):
    model_config = ConfigDict(extra="forbid")

    runs_dir: Path
    runs: list[Entry] = Field(min_length=1)
    cpus_per_run: int = Field(default=1, gt=0)
    gpus_per_run: float = Field(default=0, ge=0)
    retries: int = Field(default=3, ge=0, description="Ray's retries of a cell whose node or process died")


@dataclass(frozen=True)
class Cell:
    """One run of a campaign."""

    task: str
    algo: str
    seed: int
    steps: int | None
    overrides: tuple[str, ...]  # ``--set`` items, KEY=VALUE with VALUE as YAML
    record: bool = False
    ship: bool = False

    @property
    def name(self) -> str:
        """``s<seed>``, with a short hash of the steps and overrides where there are any, so two
        entries that differ only in their settings never share a folder."""
        if self.steps is None and not self.overrides:
            return f"s{self.seed}"
        tag = hashlib.sha256(json.dumps([self.steps, list(self.overrides)]).encode()).hexdigest()[:8]
        return f"s{self.seed}-{tag}"

    @property
    def label(self) -> str:
        return f"{self.task}/{self.algo}/{self.name}"

    def root(self, runs_dir: Path) -> Path:
        """The folder ``zoo train --runs-dir`` writes this cell's run folder into."""
        return runs_dir / self.task / self.algo / self.name

    def follow_ups(self, run: Path) -> list[list[str]]:
        """The maintainer's commands (``python -m ...`` in the source checkout) for the finished ``run``:
        its seed added to the record (the record made, for a task with none yet, in ``$RECORDS_DIR``
        where set, as ``benchmarks.learn`` reads it), then its policy shipped if its seed is the
        record's median."""
        steps = ["--steps", str(self.steps)] if self.steps is not None else []
        out = []
        if self.record:
            directory = Path(os.environ.get("RECORDS_DIR") or records.RECORDS_DIR)
            add = ["--add"] if (directory / f"{self.task}.{self.algo}.yml").is_file() else []
            out.append(["benchmarks.learn", self.task, self.algo, *steps, *add, "--from-runs", str(run)])
        if self.ship:
            out.append(["benchmarks.ship", str(run), "--if-median"])
        return out

    def train_args(self, runs_dir: Path) -> list[str]:
        args = ["train", self.task, "--algo", self.algo, "--seed", str(self.seed), "--runs-dir",
                str(self.root(runs_dir)), "--quiet"]
        if self.steps is not None:
            args += ["--steps", str(self.steps)]
        for item in self.overrides:
            args += ["--set", item]
        return args


@dataclass(frozen=True)
class Campaign:
    path: Path
    runs_dir: Path
    cells: tuple[Cell, ...]
    cpus_per_run: int
    gpus_per_run: float
    retries: int


def checkout() -> Path | None:
    """The source checkout this zoo runs from (its ``benchmarks/`` beside ``zoo/``), or None."""
    root = Path(__file__).resolve().parents[2]
    return root if (root / "benchmarks" / "learn.py").is_file() and (root / "benchmarks" / "ship.py").is_file() \
        else None


def _flat(mapping: dict[str, Any], prefix: str = "") -> list[str]:
    """``{policy_kwargs: {net_arch: [64, 64]}}`` as ``--set`` items (``policy_kwargs.net_arch=[64, 64]``)."""
    items = []
    for key, value in mapping.items():
        if isinstance(value, dict) and value:
            items += _flat(value, f"{prefix}{key}.")
        else:
            items.append(f"{prefix}{key}={json.dumps(value)}")
    return items


def read(path: Path) -> Campaign:
    """The campaign of ``path``, every cell's config resolved (ZooError in one line naming the entry)."""
    if not path.is_file():
        raise ZooError(f"{path}: no such campaign file")
    data = loading.read_yaml(path)
    if not isinstance(data, dict):
        raise ZooError(f"{path}: expected a mapping with runs_dir and runs")
    check_known(data, CampaignFile, path.name)
    for i, entry in enumerate(data.get("runs") or []):
        if isinstance(entry, dict):
            check_known(entry, Entry, f"{path.name}: runs[{i}]")
    try:
        spec = CampaignFile.model_validate(data)
    except ValidationError as exc:
        raise first_error(exc, path.name) from None
    runs_dir = spec.runs_dir if spec.runs_dir.is_absolute() else (path.parent / spec.runs_dir)
    cells: dict[str, Cell] = {}
    for i, entry in enumerate(spec.runs):
        where = f"{path.name}: runs[{i}] ({entry.task})"
        try:
            task = tasks.get(entry.task)
            algo = get_algo(entry.algo or task.default_algo)
            algo.check_task(task)
        except Exception as exc:
            raise ZooError(f"{where}: {exc}") from None
        seeds = list(range(entry.seeds)) if isinstance(entry.seeds, int) else entry.seeds
        if not seeds or any(s < 0 for s in seeds) or len(set(seeds)) != len(seeds):
            raise ZooError(f"{where}: seeds must be a count of at least 1 or a list of distinct seeds >= 0, "
                           f"got {entry.seeds!r}")
        overrides = tuple(_flat(entry.set))
        if (entry.record or entry.ship) and checkout() is None:
            raise ZooError(f"{where}: record and ship run the maintainer's tools (benchmarks/ of a source "
                           f"checkout of robot-zoo, installed with pip install -e), which this install lacks")
        try:  # what zoo train would refuse, refused now, before any run starts
            loading.resolve(task.name, algo, list(overrides))
        except ZooError as exc:
            raise ZooError(f"{where}: {exc}") from None
        for seed in seeds:
            cell = Cell(task.name, algo.name, seed, entry.steps, overrides, entry.record, entry.ship)
            if cell.label in cells:
                raise ZooError(f"{where}: {cell.label} is already in the campaign (an earlier entry)")
            cells[cell.label] = cell
    return Campaign(path, runs_dir.resolve(), tuple(cells.values()), spec.cpus_per_run, spec.gpus_per_run,
                    spec.retries)
