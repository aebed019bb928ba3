"""Channels-last convolutions for SB3's CNN policies on the CPU.

torch stores images as NCHW; oneDNN's CPU convolutions run faster on NHWC ("channels last"), and
a conv whose weight and input are both channels-last skips the layout reorders it otherwise makes
on every call. ``channels_last(model)`` moves every ``Conv2d`` weight of an SB3 model to that layout
in place (the same ``Parameter`` objects, so its optimiser is unchanged) and gives each conv a
forward pre-hook that lays its input out the same way. The values are the same network's: the
flatten after the last conv reads the features in NCHW order whatever the memory layout, saved
weights load into a stock SB3 model, and only the order of floating-point sums can differ.

``benchmarks/conv_layout.py`` measures what it saves (PPO's update of Atari's NatureCNN, and Pong's
PPO end to end); its numbers, with their CPUs, are on the benchmark pages.
"""

from __future__ import annotations

from typing import Any

import torch


def _to_channels_last(module: torch.nn.Module, args: tuple[Any, ...]) -> tuple[Any, ...]:
    x, *rest = args
    return (x.contiguous(memory_format=torch.channels_last), *rest)


def channels_last(model: Any) -> int:
    """Put every 2-D convolution of ``model.policy`` in the channels-last layout; the count moved."""
    if torch.device(model.device).type != "cpu":
        return 0  # measured on the CPU only; CUDA's choice depends on dtype and cuDNN
    convs = [m for m in model.policy.modules() if isinstance(m, torch.nn.Conv2d)]
    for conv in convs:
        conv.to(memory_format=torch.channels_last)  # type: ignore[call-overload]  # nn.Module.to takes it; its stubs omit it
        conv.register_forward_pre_hook(_to_channels_last)
    return len(convs)
