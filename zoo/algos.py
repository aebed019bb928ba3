"""Lookup tables from the names a config may use to the SB3 classes they mean.

Configs are data: every name resolves through one of these tables, never through ``eval`` or an
import of a dotted path taken from user input.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass

from gymnasium import spaces

from zoo.cache import cache_dir
from zoo.errors import ZooError, nearest

_ON_POLICY_SPACES = (spaces.Box, spaces.Discrete, spaces.MultiDiscrete, spaces.MultiBinary)


def _sb3() -> object:
    import stable_baselines3

    return stable_baselines3


def _contrib() -> object:
    import sb3_contrib

    return sb3_contrib


BACKENDS = ("sb3", "sbx")
# SBX (JAX) re-implements these; its classes keep SB3's names and constructor arguments
SBX_ALGOS = ("ppo", "dqn", "sac", "td3", "ddpg", "tqc", "crossq")


def _jax_cache() -> None:
    """Keep XLA's compiled programs across runs (``$XDG_CACHE_HOME/robot-zoo/jax``): compiling
    SAC's update takes about 5 s on this CPU, more than a short run gains from JAX. A user's own
    JAX_* settings win."""
    os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(cache_dir("jax")))
    os.environ.setdefault("JAX_PERSISTENT_CACHE_MIN_COMPILE_TIME_SECS", "0")
    os.environ.setdefault("JAX_PERSISTENT_CACHE_MIN_ENTRY_SIZE_BYTES", "-1")


def _sbx() -> object:
    _jax_cache()
    try:
        import sbx
    except ImportError:
        raise ZooError("backend: sbx needs the JAX backend installed: make install SBX=1 "
                       "(pip install -e '.[sbx]'), or set backend: sb3") from None
    return sbx


@dataclass(frozen=True)
class Algo:
    """An algorithm users can name: where its class lives and which action spaces it handles."""

    name: str
    package: Callable[[], object]
    cls: str
    action_spaces: tuple[type[spaces.Space], ...]
    off_policy: bool

    def load_class(self, backend: str = "sb3") -> type:
        """The algorithm class, imported lazily (torch and SB3 are slow to import) from the fixed
        package of this table entry, or from SBX for ``backend="sbx"``."""
        if backend == "sbx":
            if self.name not in SBX_ALGOS:
                raise ZooError(f"SBX has no {self.name}; with backend: sbx use one of "
                               f"{', '.join(SBX_ALGOS)}, or set backend: sb3")
            return getattr(_sbx(), self.cls)
        return getattr(self.package(), self.cls)

    def accepts(self, action_space: spaces.Space) -> bool:
        return isinstance(action_space, self.action_spaces)


_CONTINUOUS = (spaces.Box,)
_DISCRETE = (spaces.Discrete,)

ALGOS: dict[str, Algo] = {a.name: a for a in [
    Algo("ppo", _sb3, "PPO", _ON_POLICY_SPACES, off_policy=False),
    Algo("a2c", _sb3, "A2C", _ON_POLICY_SPACES, off_policy=False),
    Algo("trpo", _contrib, "TRPO", _ON_POLICY_SPACES, off_policy=False),
    Algo("dqn", _sb3, "DQN", _DISCRETE, off_policy=True),
    Algo("qrdqn", _contrib, "QRDQN", _DISCRETE, off_policy=True),
    Algo("sac", _sb3, "SAC", _CONTINUOUS, off_policy=True),
    Algo("td3", _sb3, "TD3", _CONTINUOUS, off_policy=True),
    Algo("ddpg", _sb3, "DDPG", _CONTINUOUS, off_policy=True),
    Algo("tqc", _contrib, "TQC", _CONTINUOUS, off_policy=True),
    Algo("crossq", _contrib, "CrossQ", _CONTINUOUS, off_policy=True),
]}


TABULAR_NAMES = ("value-iteration", "policy-iteration", "q-learning", "sarsa", "sarsa-lambda",
                 "n-step-sarsa", "mc-control")


def get_algo(name: str) -> Algo:
    """Look an SB3 algorithm up by its lower-case name."""
    try:
        return ALGOS[name.lower()]
    except KeyError:
        every = [*ALGOS, *TABULAR_NAMES]
        raise ZooError(f"unknown algorithm {name!r}{nearest(name, every)}; "
                       f"choose one of: {', '.join(every)}") from None


def activation(name: str, backend: str = "sb3") -> object:
    """``policy_kwargs.activation_fn`` name -> torch module class, or flax function for SBX."""
    if backend == "sbx":
        from flax import linen

        return getattr(linen, name)  # name is one of ACTIVATIONS, each a flax.linen function
    from torch import nn

    return {"tanh": nn.Tanh, "relu": nn.ReLU, "elu": nn.ELU, "leaky_relu": nn.LeakyReLU,
            "gelu": nn.GELU, "silu": nn.SiLU}[name]


ACTIVATIONS = ("tanh", "relu", "elu", "leaky_relu", "gelu", "silu")
REPLAY_BUFFERS = ("HerReplayBuffer",)
NOISE_TYPES = ("normal", "ornstein-uhlenbeck")


def replay_buffer(name: str) -> type:
    """``replay_buffer_class`` name -> SB3 buffer class."""
    from stable_baselines3 import HerReplayBuffer

    return {"HerReplayBuffer": HerReplayBuffer}[name]
