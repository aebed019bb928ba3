"""The task table printed by ``zoo tasks`` (rich renders the columns; each env is built once to
report its real spaces)."""

from __future__ import annotations

import io
import warnings

from gymnasium import spaces
from rich.console import Console
from rich.table import Table

import tasks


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


def task_table() -> str:
    table = Table("task", "family", "source env", "observation", "action", "success", "default algo",
                  box=None, pad_edge=False)
    for task in tasks.all_tasks():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            env = task.make()
        obs = describe(stacked(env.observation_space, task.frame_stack))
        table.add_row(task.name, task.family, task.env_id, obs, describe(env.action_space),
                      "yes" if task.success else "no", task.default_algo)
        env.close()
    out = io.StringIO()
    Console(file=out, width=220, no_color=True).print(table)
    return "\n".join(line.rstrip() for line in out.getvalue().splitlines())
