"""The task table printed by ``zoo tasks`` (rich renders the columns). The spaces come from the
real envs, built once and cached (``$XDG_CACHE_HOME/robot-zoo``) under a key of the task sources
and the simulator versions, so a second ``zoo tasks`` imports no simulator at all."""

from __future__ import annotations

import hashlib
import io
import json
import warnings
from importlib import metadata
from pathlib import Path

from gymnasium import spaces
from rich.console import Console
from rich.table import Table

import tasks
from zoo.config import loading
from zoo.core.cache import cache_dir
from zoo.runs import layout

# the distributions whose versions can change a task's spaces
SIMULATORS = ("gymnasium", "gymnasium-robotics", "mujoco", "dm-control", "shimmy", "ale-py",
              "stable-baselines3")


def describe(space: spaces.Space) -> str:
    if isinstance(space, spaces.Dict):
        return "Dict(" + ", ".join(f"{k}: {describe(v)}" for k, v in space.spaces.items()) + ")"
    if isinstance(space, spaces.Discrete):
        return f"Discrete({space.n})"
    if isinstance(space, spaces.Box):
        return f"Box{tuple(space.shape)}"
    return str(space)


def stacked(space: spaces.Space, frames: int) -> spaces.Space:
    """The observation space after a channel-last frame stack of ``frames``."""
    if not frames or not isinstance(space, spaces.Box):
        return space
    shape = (*space.shape[:-1], space.shape[-1] * frames)
    return spaces.Box(low=0, high=255, shape=shape, dtype=space.dtype)


def _cache_file() -> Path:
    """Where the spaces are cached, named by a hash of everything they depend on."""
    digest = hashlib.sha256()
    for path in sorted(Path(tasks.__file__).parent.rglob("*.py")):
        digest.update(path.read_bytes())
    for dist in SIMULATORS:
        try:
            digest.update(f"{dist}={metadata.version(dist)}".encode())
        except metadata.PackageNotFoundError:
            digest.update(f"{dist}=none".encode())
    return cache_dir(f"task-spaces-{digest.hexdigest()[:16]}.json")


def _build_spaces() -> dict[str, list[str]]:
    found = {}
    for task in tasks.all_tasks():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            env = task.make()
        found[task.name] = [describe(stacked(env.observation_space, task.frame_stack)),
                            describe(env.action_space)]
        env.close()
    return found


def task_spaces(refresh: bool = False) -> dict[str, list[str]]:
    """(observation, action) descriptions per task: from the cache, else built and cached. A
    cache that is unreadable, stale or missing a task is rebuilt; one that cannot be written is
    skipped (the table still prints)."""
    path = _cache_file()
    if not refresh:
        try:
            cached = json.loads(path.read_text())
            if set(cached) == {t.name for t in tasks.all_tasks()}:
                return cached
        except (OSError, ValueError):
            pass
    found = _build_spaces()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        layout.write_text(path, json.dumps(found, indent=1))
    except OSError:
        pass
    return found


def task_table(refresh: bool = False) -> str:
    table = Table("task", "family", "source env", "observation", "action", "success", "default algo",
                  "validated configs", box=None, pad_edge=False)
    spaces_of = task_spaces(refresh)
    validated = loading.tasks_with_config(unvalidated=False)  # the configs with a record
    for task in tasks.all_tasks():
        obs, act = spaces_of[task.name]
        table.add_row(task.name, task.family, task.env_id, obs, act,
                      "yes" if task.success else "no", task.default_algo,
                      ", ".join(validated.get(task.name, [])) or "none yet")
    out = io.StringIO()
    Console(file=out, width=300, no_color=True).print(table)
    return "\n".join(line.rstrip() for line in out.getvalue().splitlines())
