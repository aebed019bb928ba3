"""Locating and reading ``hyperparams/``: the only module that reads it.

Configs follow the RL Zoo layout (one file per algorithm, keyed by task name); each task's block is
read once into a ``Block``, and ``Block.resolve`` applies overrides and validates it against the
algorithm's schema (``zoo.config.schema``) into a ``Config``: hyperparameters, source file, validated flag.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel

from zoo.config import schema
from zoo.config.algos import Algo, get_algo
from zoo.config.schema import Hyperparams, TabularHyperparams
from zoo.core.errors import ZooError

# The source tree's top-level hyperparams/, installed as the package data ``zoo.hyperparams`` (pyproject.toml
# maps it), so a wheel carries the configs and records: found through importlib.resources either way.
HYPERPARAMS_DIR = Path(str(resources.files("zoo.hyperparams")))
# A folder of the user's own ``<algo>.yml`` files, laid out as hyperparams/: a block there for a task adds
# a config the suite lacks or replaces the shipped one, without editing the install (zoo train --config-dir).
CONFIG_DIR_ENV = "ZOO_CONFIG_DIR"
# Configs not yet run on this suite (RL Zoo's or CleanRL's settings, adapted): they train, with a note
# saying so; a config moves up to hyperparams/ with its validation record (hyperparams/records/).
UNVALIDATED = "unvalidated"


def config_path(algo: str, directory: Path = HYPERPARAMS_DIR) -> Path:
    return directory / f"{algo}.yml"


def user_dir() -> Path | None:
    """The user's config folder named by ``$ZOO_CONFIG_DIR`` (``zoo train --config-dir`` sets it), or None."""
    named = os.environ.get(CONFIG_DIR_ENV)
    if not named:
        return None
    folder = Path(named).expanduser()
    if not folder.is_dir():
        raise ZooError(f"{CONFIG_DIR_ENV}={named}: no such folder; create it with <algo>.yml files, or unset it")
    return folder


def find_blocks(task: str, algo: str, directory: Path = HYPERPARAMS_DIR) -> tuple[Path, Any]:
    """The file that holds ``task``'s block for ``algo`` and its blocks, each file read once: the
    user's ``$ZOO_CONFIG_DIR/<algo>.yml`` if it has one (shipped configs only), else ``<algo>.yml``
    (validated), else ``unvalidated/<algo>.yml`` if that has it, else ``<algo>.yml`` (for the error
    message) with its blocks, ``{}`` when it does not exist."""
    own = user_dir() if directory == HYPERPARAMS_DIR else None
    if own is not None and (mine := config_path(algo, own)).is_file():
        blocks = read_yaml(mine)
        if isinstance(blocks, dict) and task in blocks:
            return mine, blocks
    path = config_path(algo, directory)
    blocks = read_yaml(path) if path.is_file() else {}
    if isinstance(blocks, dict) and task in blocks:
        return path, blocks
    other = config_path(algo, directory / UNVALIDATED)
    more = read_yaml(other) if other.is_file() else {}
    return (other, more) if isinstance(more, dict) and task in more else (path, blocks)


def block_path(task: str, algo: str, directory: Path = HYPERPARAMS_DIR) -> Path:
    return find_blocks(task, algo, directory)[0]


def is_validated(task: str, algo: str, directory: Path = HYPERPARAMS_DIR) -> bool:
    return block_path(task, algo, directory).parent == directory


# what a YAML document may expand to, its aliases followed: every shipped file is under 5,000 nodes; a
# few lines of nested aliases ("billion laughs") reach 10^9, which validating would walk for minutes
MAX_NODES = 100_000


class _BoundedLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` that refuses a document whose aliases expand it past ``MAX_NODES`` nodes,
    or refer to themselves, before anything is built from it."""

    def construct_document(self, node: yaml.Node) -> Any:
        _expanded_size(node, {}, set())
        return super().construct_document(node)


def _expanded_size(node: yaml.Node, sizes: dict[int, int], open_nodes: set[int]) -> int:
    if id(node) in sizes:  # an alias of a node already counted: counted again, in linear time
        return sizes[id(node)]
    if id(node) in open_nodes:
        raise yaml.YAMLError("an alias refers to the node that contains it (a recursive document)")
    open_nodes.add(id(node))
    children = ([item for pair in node.value for item in pair] if isinstance(node, yaml.MappingNode) else
                node.value if isinstance(node, yaml.SequenceNode) else [])
    size = 1 + sum(_expanded_size(child, sizes, open_nodes) for child in children)
    open_nodes.discard(id(node))
    if size > MAX_NODES:
        raise yaml.YAMLError(f"its aliases expand it past {MAX_NODES:,d} values (an alias bomb?)")
    sizes[id(node)] = size
    return size


def load_yaml(text: str) -> Any:
    """``yaml.safe_load`` (tags that would build Python objects refused) with aliases bounded."""
    return yaml.load(text, Loader=_BoundedLoader)  # noqa: S506 (a SafeLoader subclass)


def read_yaml(path: Path) -> Any:
    """Read a YAML file with ``load_yaml``: safe tags only, aliases bounded (``MAX_NODES``)."""
    try:
        return load_yaml(path.read_text())
    except RecursionError:
        raise ZooError(f"{path}: not valid YAML: nested too deeply") from None
    except FileNotFoundError:
        raise ZooError(f"{path}: file not found") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ZooError(f"{path}: not valid YAML{where}: {problem}") from None


def tasks_with_config(directory: Path = HYPERPARAMS_DIR, unvalidated: bool = True) -> dict[str, list[str]]:
    """Task name -> algorithms that ship a config for it (validated first, then unvalidated ones)."""
    found: dict[str, list[str]] = {}
    folders = [directory, directory / UNVALIDATED] if unvalidated else [directory]
    for path in [p for folder in folders for p in sorted(folder.glob("*.yml"))]:
        for task in read_yaml(path) or {}:
            found.setdefault(task, []).append(path.stem)
    own = user_dir() if unvalidated and directory == HYPERPARAMS_DIR else None
    for path in sorted(own.glob("*.yml")) if own is not None else ():
        for task in read_yaml(path) or {}:
            if path.stem not in found.setdefault(task, []):  # the user's block for a shipped config replaces it
                found[task].append(path.stem)
    return found


# a number in exponent form without a dot (``1e-8``, ``3E5``): YAML 1.1, which PyYAML reads, calls it a
# string; YAML 1.2 and every user mean the number
_EXPONENT = re.compile(r"[-+]?[0-9]+[eE][-+]?[0-9]+")


def cli_value(raw: str, what: str) -> Any:
    """A value typed on the command line (``--set``, ``zoo tune --fix``), read as YAML (``[64, 64]``,
    ``true``, ``0.25``, ``1e-8``); ``what`` is the argument to name when it is not valid YAML."""
    if _EXPONENT.fullmatch(raw.strip()):
        return float(raw)
    try:
        return load_yaml(raw) if raw else ""
    except (yaml.YAMLError, RecursionError):
        raise ZooError(f"{what}: the value is not valid YAML (quote or bracket it as YAML does)") from None


def parse_override(item: str) -> tuple[list[str], Any]:
    """``key=value`` or ``outer.inner=value``; the value is read by ``cli_value``."""
    key, sep, raw = item.partition("=")
    if not sep or not key:
        raise ZooError(f"--set {item!r}: expected key=value, e.g. --set learning_rate=0.001")
    return key.split("."), cli_value(raw, f"--set {item!r}")


def merge(block: dict[str, Any], updates: dict[str, Any], source: str = "update",
          model: type[BaseModel] | None = None) -> dict[str, Any]:
    """``block`` with ``updates`` applied; a mapping value updates the mapping under its key
    (``{"policy_kwargs": {"net_arch": [64]}}`` keeps the block's other policy kwargs)."""
    schema.check_known(updates, model or schema.Hyperparams, source)
    merged = {k: (dict(v) if isinstance(v, dict) else v) for k, v in block.items()}
    for key, value in updates.items():
        for other in _OTHER_CADENCE.get(key, ()):  # a cadence set one way replaces the other way
            merged.pop(other, None)
        inner = merged.get(key)
        if isinstance(value, dict) and isinstance(inner, dict):
            merged[key] = {**inner, **value}
        else:
            merged[key] = value
    return merged


_OTHER_CADENCE = {"updates_per_step": ("train_freq", "gradient_steps"),
                  "train_freq": ("updates_per_step",), "gradient_steps": ("updates_per_step",)}


def apply_overrides(block: dict[str, Any], items: list[str],
                    model: type[BaseModel] | None = None) -> dict[str, Any]:
    """Return ``block`` with each ``--set`` override applied; unknown keys fail with a hint."""
    for item in items:
        path, value = parse_override(item)
        if len(path) > 2:
            raise ZooError(f"--set {item!r}: keys nest at most one level (outer.inner=value)")
        update = {path[0]: value} if len(path) == 1 else {path[0]: {path[1]: value}}
        block = merge(block, update, f"--set {item!r}", model)
    return block


@dataclass(frozen=True)
class Config:
    """A task's config as training uses it: read once, overrides applied, validated."""

    hyperparams: Hyperparams | TabularHyperparams
    source: Path  # the file the block came from
    validated: bool  # it is in hyperparams/ itself, beside its record, not in unvalidated/


@dataclass(frozen=True)
class Block:
    """A task's block as its file holds it, read once; ``resolve`` makes a ``Config`` of it."""

    task: str
    algo: Algo
    path: Path
    data: dict[str, Any]
    validated: bool

    def resolve(self, overrides: list[str] | tuple[str, ...] = (),
                updates: dict[str, Any] | None = None) -> Config:
        """:param updates: keys applied first (an Optuna trial's sample); ``overrides`` (``--set
        key=value``) last."""
        model = schema.model_for(self.algo)
        data = apply_overrides(merge(self.data, updates or {}, model=model), list(overrides), model)
        hp = schema.validate(data, self.algo, f"{self.path.name}: {self.task}")
        return Config(hp, self.path, self.validated)


def block(task: str, algo: Algo | str, directory: Path = HYPERPARAMS_DIR, file: Path | None = None) -> Block:
    """Read ``task``'s block for ``algo`` from ``hyperparams/`` (or ``file``, a YAML file of the same
    layout: an exported tuning result, say); a missing file, task or mapping is a ZooError."""
    algo = get_algo(algo) if isinstance(algo, str) else algo
    if file is not None and not file.is_file():
        raise ZooError(f"config file {str(file)!r} does not exist")
    path, blocks = (file, read_yaml(file)) if file is not None else find_blocks(task, algo.name, directory)
    if not isinstance(blocks, dict) or task not in blocks:
        if file is not None:
            raise ZooError(f"{file} has no block for task {task!r}; its tasks: "
                           f"{', '.join(map(str, blocks)) if isinstance(blocks, dict) else 'none'}")
        have = tasks_with_config(directory).get(task, [])
        choice = f"algorithms with a config for it: {', '.join(have)}" if have else "no algorithm has one"
        raise ZooError(f"no {algo.name} config for task {task!r} in {path} or "
                       f"{config_path(algo.name, directory / UNVALIDATED)}; {choice}")
    data = blocks[task] or {}
    if not isinstance(data, dict):
        raise ZooError(f"{path.name}: {task}: expected a mapping of hyperparameters")
    return Block(task, algo, path, data, validated=file is None and path.parent == directory)


def resolve(task: str, algo: Algo | str, overrides: list[str] | None = None,
            directory: Path = HYPERPARAMS_DIR, updates: dict[str, Any] | None = None,
            file: Path | None = None) -> Config:
    """The validated config of ``task`` for ``algo``, with where it came from."""
    return block(task, algo, directory, file).resolve(overrides or (), updates)


def load(task: str, algo: Algo | str, overrides: list[str] | None = None,
         directory: Path = HYPERPARAMS_DIR, updates: dict[str, Any] | None = None,
         file: Path | None = None) -> Hyperparams | TabularHyperparams:
    """The validated hyperparameters of ``task`` for ``algo`` (``resolve`` without the source)."""
    return resolve(task, algo, overrides, directory, updates, file).hyperparams
