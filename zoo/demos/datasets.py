"""Demonstrations as local Minari datasets (Farama's format for offline RL data): written whole or
not at all, listed, and checked against the task a run trains on before any training starts.

Datasets live where Minari keeps them (``$MINARI_DATASETS_PATH``, else ``~/.minari/datasets``), so
``minari.load_dataset(NAME)`` and Minari's own command line read what ``zoo demos`` writes. A dataset
is written under a hidden folder beside its final place and renamed into it when complete (a
failed or interrupted write leaves nothing under the name). Each episode keeps the per-step
``success`` of the task in its infos; its seed is the episode's reset seed where it had one.
Reading a dataset reads HDF5 arrays and JSON metadata only: its environment is never rebuilt from
the stored spec (that would import the module the spec names).
"""

from __future__ import annotations

import os
import re
import shutil
import tempfile
import warnings
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from tasks.extras import need
from zoo.core.errors import ZooError, nearest

VERSION = re.compile(r"-v\d+$")
NAME = re.compile(r"[\w.-]+(/[\w.-]+)*")
AUTHOR = "robot-zoo (zoo demos)"


@dataclass
class Episode:
    """One episode: ``observations`` has one more row than ``actions`` (the last one's result)."""

    observations: np.ndarray
    actions: np.ndarray
    rewards: np.ndarray
    terminations: np.ndarray
    truncations: np.ndarray
    success: np.ndarray  # per observation: the task's success at that step
    seed: int | None = None
    options: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        steps = len(self.actions)
        if steps == 0 or len(self.observations) != steps + 1 or not (
                len(self.rewards) == len(self.terminations) == len(self.truncations) == steps) \
                or len(self.success) != steps + 1:
            raise ZooError(f"an episode of {steps} actions with {len(self.observations)} observations, "
                           f"{len(self.rewards)} rewards and {len(self.success)} success flags (want "
                           f"one more observation than actions)")


def dataset_id(name: str) -> str:
    """``NAME`` as a Minari id: a version ``-v0`` added where it has none."""
    if not NAME.fullmatch(name) or name.startswith(".") or "/." in name:
        raise ZooError(f"dataset name {name!r}: use letters, digits, '-', '_', '.' and '/' between "
                       f"parts, e.g. adroit-door/expert-v0")
    return name if VERSION.search(name) else f"{name}-v0"


def root() -> Path:
    need("minari", "zoo demos")
    from minari.storage import get_dataset_path

    return Path(get_dataset_path())


@contextmanager
def _datasets_path(path: Path) -> Iterator[None]:
    before = os.environ.get("MINARI_DATASETS_PATH")
    os.environ["MINARI_DATASETS_PATH"] = str(path)
    try:
        yield
    finally:
        if before is None:
            os.environ.pop("MINARI_DATASETS_PATH", None)
        else:
            os.environ["MINARI_DATASETS_PATH"] = before


def write(name: str, env: gym.Env, episodes: list[Episode], source: str, description: str) -> str:
    """Write ``episodes`` of ``env`` (the task's env, whose spec and spaces the dataset keeps) as
    the local dataset ``name``; the dataset id written. An existing dataset is never replaced."""
    if not episodes:
        raise ZooError(f"--out {name}: no complete episode to write")
    ident = dataset_id(name)
    base = root()
    final = base / ident
    if final.exists():
        raise ZooError(f"--out {ident}: that dataset exists ({final}); pick another name or version, "
                       f"or delete it first (minari delete {ident})")
    import minari
    from minari.data_collector import EpisodeBuffer

    buffers = [EpisodeBuffer(id=i, seed=e.seed, options=e.options or None, observations=e.observations,
                             actions=e.actions, rewards=e.rewards, terminations=e.terminations,
                             truncations=e.truncations, infos={"success": e.success})
               for i, e in enumerate(episodes)]
    base.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=".zoo-writing-", dir=base))
    try:
        with _datasets_path(staging), warnings.catch_warnings():
            warnings.filterwarnings("ignore", message=".*(code_permalink|author_email|eval_env).*", category=UserWarning)
            minari.create_dataset_from_buffers(
                dataset_id=ident, buffer=buffers, env=env.spec, algorithm_name=source, author=AUTHOR,
                observation_space=env.observation_space, action_space=env.action_space,
                description=description, data_format="hdf5")
        final.parent.mkdir(parents=True, exist_ok=True)
        os.replace(staging / ident, final)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return ident


def exists(name: str) -> bool:
    return (root() / dataset_id(name)).exists()


@dataclass(frozen=True)
class Summary:
    ident: str
    env_id: str | None
    episodes: int
    steps: int
    success: float | None  # share of episodes that end in success
    mean_return: float
    source: str
    description: str


def load(name: str) -> Any:
    """The local dataset ``name`` (a ``minari.MinariDataset``), or one line naming what exists."""
    ident = dataset_id(name)
    if not (root() / ident / "data").is_dir():
        have = sorted(_local())
        how = ("make demos (in a source checkout) writes it from DAPG's release" if "/dapg-" in ident
               else f"make it with zoo demos SOURCE --out {name}")
        raise ZooError(f"dataset {ident}: not in {root()}{nearest(ident, have)}; list them with "
                       f"zoo demos --list, or {how}")
    import minari

    try:
        return minari.load_dataset(ident)
    except Exception as exc:  # minari and h5py raise their own types for damaged folders
        raise ZooError(f"dataset {ident}: could not be read ({type(exc).__name__}: {str(exc).splitlines()[0][:120]}); "
                       f"write it again with zoo demos") from None


def _local() -> list[str]:
    import minari

    return list(minari.list_local_datasets())


def summary(dataset: Any) -> Summary:
    episodes = list(dataset.iterate_episodes())
    ends = [bool(np.asarray(e.infos["success"])[-1]) for e in episodes if "success" in (e.infos or {})]
    spec = dataset.spec.env_spec
    metadata = dataset.storage.metadata
    return Summary(dataset.spec.dataset_id, spec.id if spec is not None else None, len(episodes),
                   int(sum(len(e.actions) for e in episodes)),
                   float(np.mean(ends)) if len(ends) == len(episodes) and ends else None,
                   float(np.mean([np.sum(e.rewards) for e in episodes])) if episodes else 0.0,
                   str(metadata.get("algorithm_name") or ""), str(metadata.get("description") or ""))


def listing() -> list[Summary]:
    return [summary(load(ident)) for ident in sorted(_local())]


@dataclass(frozen=True)
class Transitions:
    """A dataset's transitions as arrays, for a replay buffer: ``dones`` are terminations only (an
    episode cut by its time limit or by the end of the recording still bootstraps)."""

    observations: np.ndarray
    next_observations: np.ndarray
    actions: np.ndarray
    rewards: np.ndarray
    dones: np.ndarray
    episodes: int

    def __len__(self) -> int:
        return len(self.actions)


def transitions(name: str, env_id: str, observation_space: gym.Space, action_space: gym.Space,
                what: str = "demos.dataset") -> Transitions:
    """The transitions of dataset ``name``, refused in one line unless it was recorded in ``env_id``
    with the same observation and action shapes and holds at least one step."""
    dataset = load(name)
    spec = dataset.spec
    recorded = spec.env_spec.id if spec.env_spec is not None else None
    if recorded != env_id:
        raise ZooError(f"{what} {spec.dataset_id}: recorded in {recorded}, not in this task's {env_id}; "
                       f"record demonstrations of this task (zoo demos ... --out NAME)")
    for kind, ours, theirs in (("observation", observation_space, spec.observation_space),
                               ("action", action_space, spec.action_space)):
        if not isinstance(ours, gym.spaces.Box) or not isinstance(theirs, gym.spaces.Box):
            raise ZooError(f"{what} {spec.dataset_id}: {kind}s of {type(theirs).__name__} for this task's "
                           f"{type(ours).__name__}; demonstrations take flat Box observations and actions")
        if ours.shape != theirs.shape:
            raise ZooError(f"{what} {spec.dataset_id}: {kind} shape {theirs.shape}, this task's is {ours.shape}")
    parts: dict[str, list[np.ndarray]] = {k: [] for k in ("obs", "next", "act", "rew", "done")}
    count = 0
    for episode in dataset.iterate_episodes():
        obs = np.asarray(episode.observations, dtype=np.float32)
        parts["obs"].append(obs[:-1])
        parts["next"].append(obs[1:])
        parts["act"].append(np.asarray(episode.actions, dtype=np.float32))
        parts["rew"].append(np.asarray(episode.rewards, dtype=np.float32))
        parts["done"].append(np.asarray(episode.terminations, dtype=np.float32))
        count += 1
    if not count or not sum(len(a) for a in parts["act"]):
        raise ZooError(f"{what} {spec.dataset_id}: the dataset holds no steps; write it again with zoo demos")
    joined = {k: np.concatenate(v) for k, v in parts.items()}
    if not all(np.isfinite(a).all() for a in joined.values()):
        raise ZooError(f"{what} {spec.dataset_id}: NaN or inf in its data; write it again with zoo demos")
    return Transitions(joined["obs"], joined["next"], joined["act"], joined["rew"], joined["done"], count)
