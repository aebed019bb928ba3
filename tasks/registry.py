"""The one task registry: a frozen record per task, looked up by kebab-case name."""

from __future__ import annotations

import difflib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import gymnasium as gym

from tasks.errors import TaskError

__all__ = ["Task", "TaskError", "all_tasks", "get", "nearest", "register", "reward_weight"]


def nearest(word: str, choices: list[str] | tuple[str, ...] | Any, n: int = 3) -> str:
    """Return a ' (did you mean: a, b?)' hint for a misspelled name, or '' when nothing is close."""
    close = difflib.get_close_matches(str(word), [str(c) for c in choices], n=n, cutoff=0.5)
    return f" (did you mean: {', '.join(close)}?)" if close else ""


@dataclass(frozen=True)
class Task:
    """One registered task.

    :param name: kebab-case name users type (``hand-manipulate``).
    :param family: task family shown in ``zoo tasks`` (``cart-pole``, ``locomotion``, ...).
    :param env_id: the source environment id of the default variant.
    :param builder: ``builder(render_mode, **options) -> gym.Env``; builds the real environment.
    :param options: default values of the task's variant options; ``make`` accepts only these keys.
    :param success: whether ``info["is_success"]`` is reported at the end of every step.
    :param goal_conditioned: dict observation with ``achieved_goal``/``desired_goal`` and
        ``compute_reward`` (usable with HER).
    :param default_algo: the algorithm ``zoo train`` uses when none is given.
    :param frame_stack: number of frames stacked by the vectorised env (pixel tasks), 0 for none.
    :param preprocess: wrapper applied *above* the true-return monitor: preprocessing that changes
        rewards or episode boundaries (Atari reward clipping, end of episode on a lost life), so
        that the monitor still sees the unclipped reward of whole games.
    :param description: one line shown in the task table.
    :param mdp: ``mdp() -> MDP`` with the P and R tables (the grid worlds), which the tabular
        learners and solvers need; None for every simulator task.
    :param goal_kind: ``goal_kind(unwrapped_env, desired_goal) -> str`` names the kind of goal an
        episode asks for (goal-conditioned tasks whose goals come in kinds), reported as
        ``info["goal_kind"]`` so evaluations can give success per kind; None for the others.
    :param training_only: options that change how training episodes start, not the task (a share
        of episodes begun with the block already grasped): evaluation envs are built with these at
        their defaults, so a policy is always judged on the task's own episodes.
    """

    name: str
    family: str
    env_id: str
    builder: Callable[..., gym.Env]
    default_algo: str
    options: Mapping[str, Any] = field(default_factory=dict)
    success: bool = False
    goal_conditioned: bool = False
    frame_stack: int = 0
    preprocess: Callable[[gym.Env], gym.Env] | None = None
    description: str = ""
    mdp: Callable[[], Any] | None = None
    goal_kind: Callable[[gym.Env, Any], str] | None = None
    training_only: frozenset[str] = frozenset()

    def __post_init__(self) -> None:
        object.__setattr__(self, "options", MappingProxyType(dict(self.options)))

    def tables(self) -> Any:
        """The grid world's MDP (P and R tables); a TaskError for a simulator task, which has none."""
        if self.mdp is None:
            raise TaskError(f"{self.name} is a simulator task: it has no MDP tables for tabular methods")
        return self.mdp()

    def resolve_options(self, options: Mapping[str, Any] | None = None) -> dict[str, Any]:
        """Merge ``options`` over the defaults; an unknown option or wrong type is a TaskError."""
        merged = dict(self.options)
        for key, value in (options or {}).items():
            if key not in self.options:
                valid = ", ".join(self.options) or "none"
                raise TaskError(
                    f"task {self.name!r} has no option {key!r}{nearest(key, list(self.options))}; "
                    f"its options are: {valid}"
                )
            default = self.options[key]
            if isinstance(default, bool) and not isinstance(value, bool):
                raise TaskError(f"task option {self.name}.{key} must be true or false, got {value!r}")
            if (isinstance(default, int) and not isinstance(default, bool)
                    and (isinstance(value, bool) or not isinstance(value, int))):
                raise TaskError(f"task option {self.name}.{key} must be a whole number, got {value!r}")
            if isinstance(default, float) and (isinstance(value, bool) or not isinstance(value, (int, float))):
                raise TaskError(f"task option {self.name}.{key} must be a number, got {value!r}")
            merged[key] = value
        return merged

    def evaluation_options(self, options: Mapping[str, Any]) -> dict[str, Any]:
        """``options`` with the ``training_only`` ones back at their defaults."""
        return {k: (self.options[k] if k in self.training_only else v) for k, v in options.items()}

    def make(
        self,
        render_mode: str | None = None,
        monitor: Callable[[gym.Env], gym.Env] | None = None,
        render_size: tuple[int, int] | None = None,
        **options: Any,
    ) -> gym.Env:
        """Build the environment for this task with the given variant options.

        :param render_mode: passed to the underlying env (``"rgb_array"`` for offscreen frames).
        :param render_size: (width, height) of offscreen frames where the env can choose.
        :param monitor: wrapper that records the true reward (e.g. SB3's ``Monitor``); it is placed
            on the real env, below any reward-changing preprocessing.
        """
        env = self.builder(render_mode=render_mode, render_size=render_size,
                           **self.resolve_options(options))
        if monitor is not None:
            env = monitor(env)
        if self.preprocess is not None:
            env = self.preprocess(env)
        if self.goal_kind is not None:
            from tasks._gym import GoalKind

            env = GoalKind(env, self.goal_kind)
        if self.goal_conditioned:
            from tasks._gym import GoalEnvInterface

            env = GoalEnvInterface(env)
        return env


    def spaces(self) -> tuple[gym.Space, gym.Space]:
        """(observation, action) spaces of the default variant, from the real env, built once."""
        if self.name not in _SPACES:
            env = self.make()
            _SPACES[self.name] = (env.observation_space, env.action_space)
            env.close()
        return _SPACES[self.name]


def reward_weight(option: str, value: float, per: str) -> float:
    """A reward term's weight (a task option such as ``distance_reward``), 0 or more, as a float;
    ``per`` says what it pays for in the error ("per metre between ...")."""
    if value < 0:
        raise TaskError(f"task option {option} must be 0 or more (reward {per}), got {value}")
    return float(value)

_REGISTRY: dict[str, Task] = {}
_SPACES: dict[str, tuple[gym.Space, gym.Space]] = {}


def register(task: Task) -> Task:
    """Add a task to the registry; names are unique and kebab-case."""
    if task.name in _REGISTRY:
        raise ValueError(f"task {task.name!r} is registered twice")
    if task.name != task.name.lower() or " " in task.name or "_" in task.name:
        raise ValueError(f"task name {task.name!r} must be kebab-case")
    _REGISTRY[task.name] = task
    return task


def get(name: str) -> Task:
    """Look a task up by name; an unknown name is a TaskError suggesting the nearest names."""
    try:
        return _REGISTRY[name]
    except KeyError:
        hint = nearest(name, list(_REGISTRY)) or "; run `zoo tasks` to list them"
        raise TaskError(f"unknown task {name!r}{hint}") from None


def all_tasks() -> list[Task]:
    """Every registered task, in registration order."""
    return list(_REGISTRY.values())
