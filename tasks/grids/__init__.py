"""The course notes' grid worlds as registered tasks, each exposing its MDP tables."""

from __future__ import annotations

from collections.abc import Callable

import gymnasium as gym

from tasks.grids import worlds
from tasks.grids.mdp import MDP, TabularEnv
from tasks.registry import Task, register

WORLDS: dict[str, Callable[[], MDP]] = {
    "mine-field": worlds.mine_field, "grid-2x2": worlds.grid_2x2, "chain": worlds.chain,
    "maze": worlds.maze, "coin-loop": worlds.coin_loop,
}


def mdp_of(name: str) -> MDP:
    """The tables of a grid-world task."""
    return WORLDS[name]()


def _builder(name: str) -> Callable[..., gym.Env]:
    def build(render_mode: str | None = None, render_size: tuple[int, int] | None = None) -> gym.Env:
        return TabularEnv(WORLDS[name](), render_mode=render_mode)
    return build


for _name, _factory in WORLDS.items():
    register(Task(name=_name, family="grid", env_id=f"tabular:{_name}", default_algo="q-learning",
                  builder=_builder(_name), description=(_factory.__doc__ or "").splitlines()[0],
                  mdp=_factory))
