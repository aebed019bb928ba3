"""This CPU's float32 matmul limit, and the floating-point work of one SAC update, for the roofline
columns of ``benchmarks/update_rate.py``.

- ``matmul_gflops(backend, shape)``: the best of several timed repeats of one float32 matmul in
  torch (at its current thread count) or JAX (with whatever ``XLA_FLAGS`` the process started with);
- ``update_flops(model)``: the floating-point operations of one gradient update of an SB3 or SBX
  SAC, counted by the framework rather than by hand: torch's ``FlopCounterMode`` around one SB3
  ``train`` call (matmuls only, forward and backward), XLA's cost analysis of SBX's compiled update
  (every operation XLA counts, element-wise ones included, though matmuls dominate).

``python -m benchmarks.update_rate --peak-only`` writes ``matmul_peak.csv`` alone.
"""

from __future__ import annotations

from typing import Any

from zoo.core.timing import fastest_call_s

# (m, k, n): a 256x256 layer on a batch of 256 (SAC's shape), the same layer on a batch of 2,048
# (the large-batch recipes), and a square product big enough to show the cores' limit.
SHAPES = ((256, 256, 256), (2048, 256, 256), (2048, 2048, 2048))


def matmul_gflops(backend: str, shape: tuple[int, int, int], seconds: float = 1.0) -> float:
    """GFLOP/s of ``(m x k) @ (k x n)`` in float32: the fastest of 5 rounds, ``seconds`` in all."""
    m, k, n = shape
    if backend == "torch":
        import torch

        a, b = torch.randn(m, k), torch.randn(k, n)

        def run() -> None:
            torch.mm(a, b)
    else:
        import jax
        import jax.numpy as jnp

        a = jax.random.normal(jax.random.key(0), (m, k), jnp.float32)
        b = jax.random.normal(jax.random.key(1), (k, n), jnp.float32)
        mm = jax.jit(jnp.matmul)
        mm(a, b).block_until_ready()  # compile outside the timing

        def run() -> None:
            mm(a, b).block_until_ready()
    return 2 * m * k * n / fastest_call_s(run, seconds) / 1e9


def update_flops(model: Any, batch_size: int) -> float:
    """Floating-point operations of one gradient update of ``model`` (SB3 or SBX SAC, buffer filled)."""
    if type(model).__module__.startswith("sbx"):
        return _xla_update_flops(model, batch_size)
    from torch.utils.flop_counter import FlopCounterMode

    with FlopCounterMode(display=False) as counter:
        model.train(gradient_steps=1, batch_size=batch_size)
    return float(counter.get_total_flops())


def _xla_update_flops(model: Any, batch_size: int) -> float:
    """SBX runs its update as one jitted ``_train``: catch the arguments of one call, ask XLA."""
    jitted = type(model).__dict__["_train"].__func__  # under @classmethod: the jax.jit-wrapped function
    seen: list[tuple] = []
    bound = model._train

    def spy(*args: Any) -> Any:
        seen.append(args)
        return bound(*args)

    model._train = spy
    try:
        model.train(gradient_steps=1, batch_size=batch_size)
    finally:
        del model._train
    analysis = jitted.lower(type(model), *seen[0]).compile().cost_analysis()
    if isinstance(analysis, list):  # older jax returns one dict per device
        analysis = analysis[0]
    return float(analysis["flops"])
