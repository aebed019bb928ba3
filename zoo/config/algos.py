"""The one algorithm registry, and lookup tables from the names a config may use to the classes
they mean.

Configs are data: every name resolves through one of these tables, never through ``eval`` or an
import of a dotted path taken from user input.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from gymnasium import spaces

import tasks
from tasks import Task
from tasks.extras import need
from zoo.core.cache import cache_dir
from zoo.core.errors import ZooError, nearest

_ON_POLICY_SPACES = (spaces.Box, spaces.Discrete, spaces.MultiDiscrete, spaces.MultiBinary)


def _sb3() -> object:
    import stable_baselines3

    return stable_baselines3


def _contrib() -> object:
    import sb3_contrib

    return sb3_contrib


DEEP, TABULAR = "deep", "tabular"


def _jax_cache() -> None:
    """Keep XLA's compiled programs across runs (``$XDG_CACHE_HOME/robot-zoo/jax``): compiling
    SAC's update takes seconds on a CPU, more than a short run gains from JAX. A user's own
    JAX_* settings win."""
    os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(cache_dir("jax")))
    os.environ.setdefault("JAX_PERSISTENT_CACHE_MIN_COMPILE_TIME_SECS", "0")
    os.environ.setdefault("JAX_PERSISTENT_CACHE_MIN_ENTRY_SIZE_BYTES", "-1")


def _sbx() -> object:
    _jax_cache()
    need("sbx", "configs with backend: sbx (or set --backend sb3)")
    import sbx

    return sbx


@dataclass(frozen=True)
class Algo:
    """An algorithm users can name, and everything the suite asks about it.

    :param kind: ``deep`` (an SB3 class, trained by ``zoo.learners.sb3.learner``) or ``tabular`` (a NumPy
        learner or solver of ``zoo.learners.tabular.methods``, trained by ``zoo.learners.tabular.learner``).
    :param package: where the SB3 class named ``cls`` lives (``deep``); None for ``tabular``, whose
        function named ``cls`` the tabular learner looks up among its own methods.
    :param backends: the ``backend:`` values it trains with (``sbx``: SBX re-implements it in JAX).
    :param space: the name of its Optuna search space, a function of ``zoo.search.spaces`` (``space_for``);
        None: ``zoo tune`` has none.
    :param solver: a tabular planner that reads the MDP's model instead of sampling episodes.
    """

    name: str
    kind: str
    package: Callable[[], object] | None
    cls: str
    action_spaces: tuple[type[spaces.Space], ...]
    off_policy: bool = False
    backends: tuple[str, ...] = ("sb3",)
    space: str | None = None
    solver: bool = False

    @property
    def tabular(self) -> bool:
        return self.kind == TABULAR

    def load_class(self, backend: str = "sb3") -> Any:
        """The SB3 class, imported lazily (torch and SB3 are slow to import) from the fixed package of
        this entry, or from SBX for ``backend="sbx"``."""
        if self.package is None:
            raise ZooError(f"{self.name} is tabular: it has no SB3 class")
        if backend == "sbx":
            if "sbx" not in self.backends:
                raise ZooError(f"SBX has no {self.name}; with backend: sbx use one of "
                               f"{', '.join(a.name for a in ALGOS.values() if 'sbx' in a.backends)}, "
                               f"or set backend: sb3")
            return getattr(_sbx(), self.cls)
        return getattr(self.package(), self.cls)

    def accepts(self, action_space: spaces.Space) -> bool:
        return isinstance(action_space, self.action_spaces)

    def check_task(self, task: Task) -> None:
        """Refuse a task this algorithm cannot train, in one line, before any config is read (and
        before torch is imported: a wrong request is answered in a fraction of a second)."""
        if self.tabular and task.mdp is None:
            grids = ", ".join(t.name for t in tasks.all_tasks() if t.mdp is not None)
            raise ZooError(f"{self.name} is tabular: it runs on the grid worlds ({grids}), not {task.name}")
        action_space = task.spaces()[1]
        if not self.accepts(action_space):
            kind = type(action_space).__name__
            raise ZooError(f"{self.name} cannot act in {task.name}'s {kind} action space; "
                           f"use an algorithm for {kind} actions (zoo tasks shows the default)")


_CONTINUOUS = (spaces.Box,)
_DISCRETE = (spaces.Discrete,)
_BOTH = ("sb3", "sbx")

ALGOS: dict[str, Algo] = {a.name: a for a in [
    Algo("ppo", DEEP, _sb3, "PPO", _ON_POLICY_SPACES, backends=_BOTH, space="ppo"),
    Algo("a2c", DEEP, _sb3, "A2C", _ON_POLICY_SPACES, space="a2c"),
    Algo("trpo", DEEP, _contrib, "TRPO", _ON_POLICY_SPACES, space="trpo"),
    Algo("dqn", DEEP, _sb3, "DQN", _DISCRETE, off_policy=True, backends=_BOTH, space="dqn"),
    Algo("qrdqn", DEEP, _contrib, "QRDQN", _DISCRETE, off_policy=True, space="qrdqn"),
    Algo("sac", DEEP, _sb3, "SAC", _CONTINUOUS, off_policy=True, backends=_BOTH, space="sac"),
    Algo("td3", DEEP, _sb3, "TD3", _CONTINUOUS, off_policy=True, backends=_BOTH, space="td3"),
    Algo("ddpg", DEEP, _sb3, "DDPG", _CONTINUOUS, off_policy=True, backends=_BOTH, space="ddpg"),
    Algo("tqc", DEEP, _contrib, "TQC", _CONTINUOUS, off_policy=True, backends=_BOTH, space="tqc"),
    Algo("crossq", DEEP, _contrib, "CrossQ", _CONTINUOUS, off_policy=True, backends=_BOTH,
         space="crossq"),
    # the seeds' tabular methods, on the grid worlds (an MDP with P and R arrays)
    Algo("value-iteration", TABULAR, None, "value_iteration", _DISCRETE, backends=(), solver=True),
    Algo("policy-iteration", TABULAR, None, "policy_iteration", _DISCRETE, backends=(), solver=True),
    Algo("q-learning", TABULAR, None, "q_learning", _DISCRETE, backends=()),
    Algo("sarsa", TABULAR, None, "sarsa", _DISCRETE, backends=()),
    Algo("sarsa-lambda", TABULAR, None, "sarsa_lambda", _DISCRETE, backends=()),
    Algo("n-step-sarsa", TABULAR, None, "n_step_sarsa", _DISCRETE, backends=()),
    Algo("mc-control", TABULAR, None, "mc_control", _DISCRETE, backends=()),
]}


def get_algo(name: str) -> Algo:
    """Look an algorithm up by its lower-case name."""
    try:
        return ALGOS[name.lower()]
    except KeyError:
        raise ZooError(f"unknown algorithm {name!r}{nearest(name, ALGOS)}; "
                       f"choose one of: {', '.join(ALGOS)}") from None


# ``policy_kwargs.activation_fn`` names (those of flax.linen's functions) -> torch.nn's module classes
TORCH_ACTIVATIONS = {"tanh": "Tanh", "relu": "ReLU", "elu": "ELU", "leaky_relu": "LeakyReLU", "gelu": "GELU",
                     "silu": "SiLU"}
ACTIVATIONS = tuple(TORCH_ACTIVATIONS)


def activation(name: str, backend: str = "sb3") -> object:
    """``policy_kwargs.activation_fn`` name -> torch module class, or flax function for SBX."""
    if backend == "sbx":
        from flax import linen

        return getattr(linen, name)  # name is one of ACTIVATIONS, each a flax.linen function
    from torch import nn

    return getattr(nn, TORCH_ACTIVATIONS[name])
REPLAY_BUFFERS = ("HerReplayBuffer",)
NOISE_TYPES = ("normal", "ornstein-uhlenbeck")


def replay_buffer(name: str) -> type:
    """``replay_buffer_class`` name -> SB3 buffer class."""
    from stable_baselines3 import HerReplayBuffer

    return {"HerReplayBuffer": HerReplayBuffer}[name]
