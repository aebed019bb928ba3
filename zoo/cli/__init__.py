"""``zoo``: the command line, one thin dispatcher. ``arguments`` parses (argparse), ``commands``
holds one handler per subcommand; ``main`` calls the one asked for and turns known errors into one
line on stderr with a non-zero exit."""

from __future__ import annotations

import signal
import sys
from collections.abc import Sequence
from typing import NoReturn

from zoo.cli.arguments import build_parser, non_negative_int, positive_float, positive_int
from zoo.cli.commands import COMMANDS

__all__ = ["build_parser", "console", "main", "non_negative_int", "positive_float", "positive_int"]


def main(argv: Sequence[str] | None = None) -> int:
    # Ctrl-C must stop training (with a checkpoint) and viewers even when a parent started us with
    # SIGINT ignored, as a non-interactive shell does for background jobs: Python then installs no
    # KeyboardInterrupt handler of its own. SIGTERM (kill, timeout, a scheduler) stops the same way,
    # so a study or a run signalled while it is still setting up also exits 130 instead of dying.
    # Training itself turns both into a stop at the next env step (zoo.learners.sb3.signals.StopOnSignal).
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    args = build_parser().parse_args(argv)
    args.argv = list(argv) if argv is not None else sys.argv[1:]  # command.txt: what reproduces the run
    if getattr(args, "config_dir", None) is not None:  # read by zoo.config.loading, here and in any worker it starts
        import os

        os.environ["ZOO_CONFIG_DIR"] = str(args.config_dir.resolve())
    from zoo.core.errors import KNOWN_ERRORS

    try:
        return COMMANDS[args.command](args)
    except KNOWN_ERRORS as exc:
        print(f"zoo {args.command}: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:  # before training started or after it ended: nothing to save
        print(f"zoo {args.command}: interrupted", file=sys.stderr)
        return 130


def console() -> NoReturn:
    """The ``zoo`` program: ``main``, then exit without the interpreter's final garbage collection
    passes over every object torch, SB3 and JAX created (seconds of every command; ``benchmarks/default_job.py``
    measures them); exit handlers, flushes and module teardown still run."""
    code = main()
    import gc

    if "ale_py" in sys.modules:  # nanobind warns of every ALE object a skipped collection leaves alive
        gc.collect()
    gc.freeze()
    sys.exit(code)
