"""SB3's torch optimisers without the ``torch._dynamo`` import their first use makes.

torch wraps every optimiser for ``torch.compile``: ``step`` in graph breaks, and ``add_param_group``
(which the constructor calls), ``zero_grad``, ``state_dict`` and ``load_state_dict`` in
``torch._disable_dynamo``. Both wrappers import ``torch._dynamo`` on first use, about a second of
every SB3 process (``benchmarks/startup.py``), for a compiler no run of the suite uses. ``eager(model)`` removes them
from an SB3 model's optimisers, keeping the arithmetic bit for bit and the state-dict format (saved
models load in plain SB3, and the config SB3 pickles still names the stock class):

- ``torch._disable_dynamo`` caches the disabled function on the original as ``__dynamo_disable``
  and skips the import once it is there: ``without_compiler_hooks()`` puts the original itself
  there, which is what the disabled version does outside ``torch.compile``.
- ``step``'s wrapper imports the compiler for its graph breaks: each optimiser moves to a subclass
  whose ``step`` is the undecorated original (``__wrapped__``) under ``torch.no_grad()``, the grad
  mode the wrapper set, inside torch's own wrapper for step hooks and the profiler's label.

torch is pinned (pyproject.toml); a torch whose methods lack ``__wrapped__`` keeps its own wrappers,
a slower start and nothing else. ``tests/test_optim.py`` fails if the compiler is imported again.
"""

from __future__ import annotations

import functools
import inspect
from typing import Any

import torch
from stable_baselines3.common.save_util import recursive_getattr

DISABLED = ("add_param_group", "zero_grad", "state_dict", "load_state_dict")


@functools.cache
def without_compiler_hooks() -> None:
    """Before the first optimiser is built: its ``torch._disable_dynamo`` methods call straight through."""
    for name in DISABLED:
        original = getattr(getattr(torch.optim.Optimizer, name), "__wrapped__", None)
        if original is not None and not hasattr(original, "__dynamo_disable"):
            setattr(original, "__dynamo_disable", original)


@functools.cache
def eager_class(cls: type[torch.optim.Optimizer]) -> type[torch.optim.Optimizer] | None:
    """``cls`` with ``step``'s compile wrapper removed, or None where this torch has none to remove."""
    step = inspect.unwrap(cls.step)
    if step is cls.step:
        return None

    @functools.wraps(step)
    def eager_step(self, *args, **kwargs):
        with torch.no_grad():  # what the wrapper set: grads off unless the optimiser is differentiable
            return step(self, *args, **kwargs)

    # step hooks and the profiler's label stay: torch's own wrapper for them, minus the compiler's
    hooked = torch.optim.Optimizer.profile_hook_step(eager_step)
    hooked.hooked = True  # type: ignore[attr-defined]  # torch's mark: patched already, leave it
    return type(f"Eager{cls.__name__}", (cls,), {"step": hooked, "__module__": __name__})


def eager(model: Any) -> None:
    """Swap every torch optimiser SB3 saves with ``model`` (``_get_torch_save_params``) in place."""
    for name in model._get_torch_save_params()[0]:
        if not name.endswith("optimizer"):
            continue
        opt = recursive_getattr(model, name)  # the dotted names SB3's own save resolves the same way
        kind: type = type(opt)
        cls = None if opt.defaults.get("differentiable") else eager_class(kind)
        if cls is not None:  # a differentiable optimiser's wrapper keeps grads on: left as torch made it
            opt.__class__ = cls
