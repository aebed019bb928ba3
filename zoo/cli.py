"""``zoo``: the command line. Parses arguments (argparse, from the standard library: no extra
dependency and enough for flat subcommands), calls one function, and turns known errors into one
line on stderr with a non-zero exit."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import NoReturn

EXIT_USAGE = 2


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors: `zoo train: error: ... (see zoo train --help)`."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def positive_int(text: str) -> int:
    """A count such as ``50000`` or ``5e4``; zero, negatives, fractions and words are refused."""
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not value.is_integer() or value <= 0:
        raise argparse.ArgumentTypeError(f"expected a positive whole number, got {text!r}")
    return int(value)


def non_negative_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 0, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 0, got {text!r}")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="zoo", description="Train, evaluate and list robot-control tasks with SB3.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("train", help="train a task with its tuned config; prints the run folder last")
    p.add_argument("task", help="task name (see `zoo tasks`)")
    p.add_argument("--algo", help="algorithm (default: the task's default, see `zoo tasks`)")
    p.add_argument("--steps", type=positive_int, help="total environment steps (default: n_timesteps)")
    p.add_argument("--seed", type=non_negative_int, default=0, help="random seed (default 0)")
    p.add_argument("--runs-dir", type=Path, default=Path("runs"), help="where run folders go (default runs/)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a hyperparameter, e.g. --set learning_rate=0.001 "
                        "--set policy_kwargs.net_arch=[64,64] --set env_kwargs.dense=true")
    p.add_argument("--quiet", action="store_true", help="no progress bar")

    p = sub.add_parser("eval", help="evaluate a run's saved model on fresh episodes")
    p.add_argument("run", type=Path, help="run folder printed by `zoo train`")
    p.add_argument("--episodes", type=positive_int, default=10, help="episodes (default 10)")
    p.add_argument("--best", action="store_true", help="evaluate best_model.zip instead of model.zip")
    p.add_argument("--seed", type=non_negative_int, help="evaluation seed (default: run seed + 20000)")

    sub.add_parser("tasks", help="list every registered task")
    return parser


def _train(args: argparse.Namespace) -> int:
    from zoo.train import train

    result = train(args.task, args.algo, args.steps, args.seed, args.runs_dir, args.overrides,
                   quiet=args.quiet, argv=["zoo", *sys.argv[1:]])
    if result.final is not None:
        print(f"final: {result.final.line()} at {result.steps:,d} steps")
    print(result.run)
    return 130 if result.interrupted else 0


def _eval(args: argparse.Namespace) -> int:
    from zoo import runs
    from zoo.evaluate import evaluate_run

    result = evaluate_run(args.run, args.episodes, runs.BEST_MODEL if args.best else runs.MODEL, args.seed)
    print(result.line())
    return 0


def _tasks(args: argparse.Namespace) -> int:
    from zoo.table import task_table

    print(task_table())
    return 0


COMMANDS = {"train": _train, "eval": _eval, "tasks": _tasks}


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    from zoo.errors import KNOWN_ERRORS

    try:
        return COMMANDS[args.command](args)
    except KNOWN_ERRORS as exc:
        print(f"zoo {args.command}: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:  # before training started or after it ended: nothing to save
        print(f"zoo {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
