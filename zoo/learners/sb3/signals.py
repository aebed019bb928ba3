"""Ctrl-C and SIGTERM during training: a stop at the next env step, and saves they cannot cut short."""

from __future__ import annotations

import contextlib
import signal
import sys
from collections.abc import Iterator
from typing import Any

from stable_baselines3.common.callbacks import BaseCallback


class StopOnSignal(BaseCallback):
    """While open (a ``with`` block), Ctrl-C or SIGTERM asks training to stop at the next env step
    instead of raising ``KeyboardInterrupt`` wherever the main thread happens to be: an exception
    thrown into torch's, JAX's or MuJoCo's C++ (or into SB3 before it hands the callbacks the
    model) can abort the process or leave a callback unable to save. A second signal raises
    ``KeyboardInterrupt`` at once, for a step that never ends."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM)

    def __init__(self) -> None:
        super().__init__()
        self.requested = False
        self.previous: dict[int, Any] = {}  # signal handlers, as signal.signal returned them

    def __enter__(self) -> StopOnSignal:
        self.previous = {sig: signal.signal(sig, self._ask) for sig in self.SIGNALS}
        return self

    def __exit__(self, *exc: object) -> None:
        for sig, handler in self.previous.items():
            signal.signal(sig, handler)

    def _ask(self, signum: int, frame: object) -> None:
        if self.requested:
            raise KeyboardInterrupt
        self.requested = True

    @contextlib.contextmanager
    def shielded(self) -> Iterator[None]:
        """While the run saves its model, checkpoint and status after training: a signal is said
        to be waited for, not raised into the half-written save (SIGKILL still ends it)."""
        def wait(signum: int, frame: object) -> None:
            print("saving the run; it stops once saved", file=sys.stderr, flush=True)

        previous = {sig: signal.signal(sig, wait) for sig in self.SIGNALS}
        try:
            yield
        finally:
            for sig, handler in previous.items():
                signal.signal(sig, handler)

    def _on_step(self) -> bool:
        return not self.requested
