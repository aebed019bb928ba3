"""torch's process-wide settings for the length of one run (or export), put back afterwards: a
process that trains several runs (``zoo.api``, a study's trials) gets each run's own, and code that
calls the suite keeps its own outside it."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

import torch
from torch.distributions import Distribution


@contextlib.contextmanager
def torch_settings(threads: int | None = None) -> Iterator[None]:
    """``threads``: torch's intra-op threads (None: left as they are). Distribution argument checks
    off: torch validates every distribution's parameters on every construction, a debugging aid that
    costs a sixth or more of PPO's cartpole training; a NaN policy is still caught (DivergenceGuard,
    NON_FINITE)."""
    before_threads = torch.get_num_threads()
    before_checks = Distribution._validate_args  # the default set_default_validate_args sets; torch has no getter
    if threads is not None:
        torch.set_num_threads(threads)
    Distribution.set_default_validate_args(False)
    try:
        yield
    finally:
        Distribution.set_default_validate_args(before_checks)
        if threads is not None:
            torch.set_num_threads(before_threads)
