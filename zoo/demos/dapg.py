"""DAPG's released files (aravindr93/hand_dapg: ``demonstrations/<task>-v0_demos.pickle``, the 25
human demonstrations of a task, and ``policies/<task>-v0.pickle``, the authors' trained policy) read
as data, never run.

Both are pickles. They are read by an unpickler whose ``find_class`` answers only from an
allow-list: numpy's array and dtype rebuilders, ``OrderedDict``, torch's tensor rebuilders (each
tensor's storage is itself a pickle, read with ``torch.load(weights_only=True)``, torch's own
restricted unpickler), and, for the four classes a policy is made of (mjrl's ``MLP`` and
``FCNetwork``, torch's ``Linear`` and ``ModuleList``), an inert record that keeps the object's state
dictionary and has no methods that run. Anything else (``os.system``, ``builtins.eval``, any other
class) ends the read in one line before it is called. The policy is then rebuilt from those arrays as
a numpy MLP: mjrl's ``FCNetwork`` (inputs shifted and scaled, tanh or ReLU hidden layers, outputs
scaled and shifted back), whose deterministic action is the network's mean.
"""

from __future__ import annotations

import collections
import io
import pickle
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy._core import multiarray  # numpy 2's home of the rebuilders numpy 1 pickled as numpy.core

from zoo.core.errors import ZooError


class Refused(ZooError):
    """A pickle that names something outside the allow-list, or that is not one of DAPG's files."""


class _Record:
    """An allow-listed class's object as data: ``state`` is the dictionary pickle restored."""

    state: dict[str, Any]

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.state = state if isinstance(state, dict) else {}


_CLASSES = {  # module -> the class names that become records
    "mjrl.policies.gaussian_mlp": {"MLP"},
    "mjrl.utils.fc_network": {"FCNetwork"},
    "torch.nn.modules.container": {"ModuleList"},
    "torch.nn.modules.linear": {"Linear"},
}
_RECORDS = {name: type(name, (_Record,), {}) for names in _CLASSES.values() for name in names}
_TORCH_FUNCTIONS = object()  # stands in for torch._C._VariableFunctions: only its names are read
_ACTIVATIONS: dict[str, Callable[[np.ndarray], np.ndarray]] = {"tanh": np.tanh, "relu": lambda x: np.maximum(x, 0.0)}


def _storage(data: bytes) -> Any:
    import torch

    return torch.load(io.BytesIO(data), weights_only=True)


def _rebuild_tensor(storage: Any, offset: int, size: tuple[int, ...], stride: tuple[int, ...], *_: Any) -> np.ndarray:
    import torch

    return torch._utils._rebuild_tensor_v2(storage, offset, size, stride, False, collections.OrderedDict()).numpy().copy()


def _rebuild_parameter(data: Any, *_: Any) -> Any:
    return data


def _getattr(owner: Any, name: str) -> str:
    if owner is _TORCH_FUNCTIONS and name in _ACTIVATIONS:
        return name
    raise pickle.UnpicklingError(f"getattr of {name!r} (only torch's tanh and relu are read)")


def _no_backend() -> None:
    return None


def _allowed() -> dict[tuple[str, str], Any]:
    found: dict[tuple[str, str], Any] = {
        ("numpy", "ndarray"): np.ndarray, ("numpy", "dtype"): np.dtype,
        ("collections", "OrderedDict"): collections.OrderedDict,
        ("torch._utils", "_rebuild_tensor_v2"): _rebuild_tensor,
        ("torch._utils", "_rebuild_parameter"): _rebuild_parameter,
        ("torch.storage", "_load_from_bytes"): _storage,
        ("torch._C", "_VariableFunctions"): _TORCH_FUNCTIONS,
        ("builtins", "getattr"): _getattr,
        ("torch.nn.backends.thnn", "_get_thnn_function_backend"): _no_backend,
    }
    for home in ("numpy.core.multiarray", "numpy._core.multiarray"):
        found[(home, "_reconstruct")] = multiarray._reconstruct
        found[(home, "scalar")] = multiarray.scalar
    for module, names in _CLASSES.items():
        found.update({(module, name): _RECORDS[name] for name in names})
    return found


class _Unpickler(pickle.Unpickler):
    ALLOWED = _allowed()

    def find_class(self, module: str, name: str) -> Any:
        try:
            return self.ALLOWED[(module, name)]
        except KeyError:
            raise pickle.UnpicklingError(f"it names {module}.{name}") from None

    def persistent_load(self, pid: Any) -> Any:
        raise pickle.UnpicklingError("it refers to data outside the file")


def read(path: Path) -> Any:
    """The data in one of DAPG's pickles; any name outside the allow-list is refused in one line."""
    if not path.is_file():
        raise ZooError(f"--import-dapg {path}: no such file; give DAPG's demos or policy pickle "
                       f"(hand_dapg's dapg/demonstrations/ or dapg/policies/)")
    try:
        with path.open("rb") as file:
            return _Unpickler(file).load()
    except (pickle.UnpicklingError, EOFError, ValueError, TypeError, AttributeError, IndexError,
            RuntimeError) as exc:
        raise Refused(f"--import-dapg {path}: refused, not read as DAPG's data ({str(exc).splitlines()[0][:160]}); "
                      f"only DAPG's demos and policy pickles are read, and nothing in them is run") from None


@dataclass(frozen=True)
class Policy:
    """DAPG's trained policy as arrays: mjrl's Gaussian MLP, whose deterministic action is its mean."""

    layers: tuple[tuple[np.ndarray, np.ndarray], ...]  # (weight (out, in), bias (out,)) per layer
    in_shift: np.ndarray
    in_scale: np.ndarray
    out_shift: np.ndarray
    out_scale: np.ndarray
    log_std: np.ndarray
    activation: str

    @property
    def obs_dim(self) -> int:
        return int(self.layers[0][0].shape[1])

    @property
    def act_dim(self) -> int:
        return int(self.layers[-1][0].shape[0])

    def mean(self, obs: np.ndarray) -> np.ndarray:
        out = (np.asarray(obs, dtype=np.float32) - self.in_shift) / (self.in_scale + 1e-8)
        for weight, bias in self.layers[:-1]:
            out = _ACTIVATIONS[self.activation](out @ weight.T + bias)
        weight, bias = self.layers[-1]
        return (out @ weight.T + bias) * self.out_scale + self.out_shift

    def predict(self, observation: Any, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, None]:
        """SB3's ``predict`` for a batch of observations (the mean: DAPG's evaluation action)."""
        return self.mean(observation), None


def _array(value: Any, what: str) -> np.ndarray:
    if not isinstance(value, np.ndarray) or value.dtype.kind != "f":
        raise ZooError(f"{what} is not an array of floats")
    return value.astype(np.float32)


def policy(data: Any, path: Path) -> Policy:
    """The policy in DAPG's policy pickle (already read as data by ``read``)."""
    try:
        if not isinstance(data, _Record) or type(data).__name__ != "MLP":
            raise ZooError("not mjrl's MLP")
        model = data.state["model"].state
        modules = model["_modules"]["fc_layers"].state["_modules"]
        layers = tuple((_array(layer.state["_parameters"]["weight"], "a weight"),
                        _array(layer.state["_parameters"]["bias"], "a bias")) for layer in modules.values())
        activation = model["nonlinearity"]
        if activation not in _ACTIVATIONS:
            raise ZooError(f"activation {activation!r}")
        found = Policy(layers, in_shift=_array(model["in_shift"], "in_shift"), in_scale=_array(model["in_scale"], "in_scale"),
                       out_shift=_array(model["out_shift"], "out_shift"), out_scale=_array(model["out_scale"], "out_scale"),
                       log_std=_array(data.state["log_std_val"], "log_std_val"), activation=activation)
        for (weight, _), (following, _) in zip(layers, layers[1:]):
            if weight.shape[0] != following.shape[1]:
                raise ZooError("layer sizes that do not chain")
        if found.in_shift.shape != (found.obs_dim,) or found.out_shift.shape != (found.act_dim,):
            raise ZooError("shifts of the wrong size")
    except (ZooError, KeyError, TypeError, AttributeError) as exc:
        reason = str(exc) if isinstance(exc, ZooError) else f"{type(exc).__name__}: {exc}"
        raise Refused(f"--import-dapg {path}: not a DAPG policy ({reason}); give hand_dapg's "
                      f"dapg/policies/<task>-v0.pickle") from None
    return found


@dataclass(frozen=True)
class Demonstration:
    """One of DAPG's human demonstrations: the episode's start state and the actions taken from it
    (with the observations and rewards of the simulator it was recorded in)."""

    init_state: dict[str, np.ndarray]
    actions: np.ndarray
    observations: np.ndarray
    rewards: np.ndarray


def demonstrations(data: Any, path: Path) -> list[Demonstration]:
    """The episodes of DAPG's demos pickle (already read as data by ``read``)."""
    try:
        if not isinstance(data, list) or not data:
            raise ZooError("not a list of episodes")
        found = []
        for episode in data:
            state = {key: _array(value, key) for key, value in episode["init_state_dict"].items()}
            demo = Demonstration(state, _array(episode["actions"], "actions"),
                                 _array(episode["observations"], "observations"), _array(episode["rewards"], "rewards"))
            if not len(demo.actions) == len(demo.observations) == len(demo.rewards) > 0:
                raise ZooError("an episode whose actions, observations and rewards differ in length")
            found.append(demo)
    except (ZooError, KeyError, TypeError, AttributeError) as exc:
        reason = str(exc) if isinstance(exc, ZooError) else f"{type(exc).__name__}: {exc}"
        raise Refused(f"--import-dapg {path}: not DAPG's demonstrations ({reason}); give hand_dapg's "
                      f"dapg/demonstrations/<task>-v0_demos.pickle") from None
    return found
