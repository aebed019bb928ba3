"""The ``zoo`` command line's arguments: every subcommand and flag (argparse, from the standard
library: no extra dependency and enough for flat subcommands), with argument types that refuse bad
values in one line. ``docs/reference/cli.md`` is generated from ``build_parser``."""

from __future__ import annotations

import argparse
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


def positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not value > 0 or value == float("inf"):  # nan fails the comparison
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}")
    return value


def size(text: str) -> tuple[int, int]:
    width, sep, height = text.lower().partition("x")
    if not sep or not width.isdecimal() or not height.isdecimal() or int(width) < 16 or int(height) < 16:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT of at least 16x16, e.g. 160x120, got {text!r}")
    return int(width), int(height)


def port(text: str) -> int:
    value = positive_int(text)
    if value > 65535:
        raise argparse.ArgumentTypeError(f"{value} is not a TCP port (1-65535)")
    return value


def non_negative_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 0, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 0, got {text!r}")
    return value


def _config_dir(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--config-dir", type=Path, metavar="DIR",
                        help="a folder of your own <algo>.yml files, laid out as hyperparams/: a task's block there "
                             "adds a config or replaces the shipped one (default: $ZOO_CONFIG_DIR, if set)")


def _pretrained(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--pretrained", metavar="TASK[/ALGO[/VARIANT]]",
                        help="use a trained policy shipped with the suite instead of a run folder (see zoo policies)")



def build_parser() -> argparse.ArgumentParser:
    from zoo import __version__

    parser = _Parser(prog="zoo", description="Train, evaluate, tune, see and deploy robot-control policies with SB3.")
    parser.add_argument("--version", action="version", version=f"robot-zoo {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("train", help="train a task with its tuned config; prints the run folder last")
    p.add_argument("task", nargs="?", help="task name (see `zoo tasks`)")
    p.add_argument("--resume", type=Path, metavar="RUN",
                   help="continue an interrupted run to its planned steps from its latest checkpoint; a run its "
                        "time limit ended continues with a longer one (--set stop_when.minutes=M), a run that "
                        "reached its budget with a larger one (--steps N)")
    p.add_argument("--algo", help="algorithm (default: the task's default, see `zoo tasks`)")
    p.add_argument("--steps", type=positive_int, help="total environment steps (default: n_timesteps)")
    p.add_argument("--seed", type=non_negative_int, default=0, help="random seed (default 0)")
    p.add_argument("--runs-dir", type=Path, default=Path("runs"), help="where run folders go (default runs/)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a hyperparameter, e.g. --set learning_rate=0.001 "
                        "--set policy_kwargs.net_arch=[64,64] --set env_kwargs.dense=true")
    p.add_argument("--config", type=Path, metavar="FILE",
                   help="read the task's block from this YAML file (e.g. one written by zoo tune --export) "
                        "instead of hyperparams/<algo>.yml")
    _config_dir(p)
    p.add_argument("--record-every", type=non_negative_int, metavar="N",
                   help="record one evaluation episode to <run>/rollouts/ every N steps (0: never; "
                        "default: the config's record_every, 0)")
    p.add_argument("--device", choices=("auto", "cpu", "cuda"),
                   help="where the networks train (default: the config's device, auto: CUDA when present)")
    p.add_argument("--backend", choices=("sb3", "sbx"),
                   help="sb3 (torch) or sbx (JAX) (default: the config's backend)")
    start = p.add_mutually_exclusive_group()
    start.add_argument("--init-from", type=Path, metavar="RUN",
                       help="start from this run's weights and normalisation (same task, algorithm and "
                            "networks): fine-tuning, with fresh step counters and an empty replay buffer")
    start.add_argument("--init-from-pretrained", action="store_true",
                       help="start from the shipped trained policy of TASK and --algo (zoo policies)")
    p.add_argument("--quiet", action="store_true", help="no progress bar and no evaluation lines")

    p = sub.add_parser("eval", help="evaluate a run's (or a shipped policy's) saved model on fresh episodes")
    p.add_argument("run", type=Path, nargs="?", help="run folder printed by `zoo train`")
    _pretrained(p)
    p.add_argument("--episodes", type=positive_int, default=10, help="episodes (default 10)")
    p.add_argument("--best", action="store_true", help="evaluate best_model.zip instead of model.zip")
    p.add_argument("--seed", type=non_negative_int, help="evaluation seed (default: run seed + 20000)")
    p.add_argument("--onnx", type=Path, help="evaluate this exported file (zoo export) in the run's env instead")
    p.add_argument("--stochastic", action="store_true",
                   help="sample each action from the policy instead of taking its most likely one (the "
                        "protocol of RL Zoo's Atari numbers and CleanRL's episodic returns)")

    p = sub.add_parser("tasks", help="list every registered task")
    p.add_argument("--refresh", action="store_true", help="rebuild every env for its spaces, not the cache")

    p = sub.add_parser("record", help="roll a run's policy out into a Rerun .rrd file (no display needed)")
    p.add_argument("run", type=Path, nargs="?", help="run folder printed by `zoo train`")
    _pretrained(p)
    p.add_argument("--episodes", type=positive_int, default=3, help="episodes (default 3)")
    p.add_argument("--out", type=Path, help="the .rrd file (default: <run>/rollouts/<stamp>-<N>ep.rrd)")
    p.add_argument("--size", type=size, default=(160, 120), metavar="WxH",
                   help="camera frame size (default 160x120)")

    p = sub.add_parser("replay", help="open recordings in the Rerun viewer (web on 127.0.0.1 when headless)")
    p.add_argument("run", type=Path, nargs="?", help="run folder: opens every recording in rollouts/")
    p.add_argument("--file", type=Path, help="one .rrd file instead of a run folder")
    p.add_argument("--pretrained", metavar="TASK[/ALGO[/VARIANT]]",
                   help="a shipped trained policy (see zoo policies): records 3 episodes first if it has none")
    view = p.add_mutually_exclusive_group()
    view.add_argument("--web", action="store_true", default=None,
                      help="serve the web viewer (the default when there is no display)")
    view.add_argument("--native", dest="web", action="store_false", help="open the native viewer")
    p.add_argument("--host", default="127.0.0.1", help="address to bind (default 127.0.0.1: this machine only)")
    p.add_argument("--port", type=port, default=9090, help="web viewer HTTP port (default 9090)")
    # --grpc-port: its name before the web viewer's files were served over HTTP
    p.add_argument("--data-port", "--grpc-port", dest="data_port", type=port, default=9876,
                   help="port the recordings are served on (the native viewer: its data server; default 9876)")

    p = sub.add_parser("show", help="save a PNG of a run: learning curve, and value + policy on grid worlds")
    p.add_argument("run", type=Path, nargs="?", help="run folder printed by `zoo train`")
    _pretrained(p)
    p.add_argument("--out", type=Path, help="the .png (default <run>/show.png)")

    p = sub.add_parser("export", help="the deterministic policy as ONNX (normalisation folded in), checked "
                                      "against the run's own on real rollouts")
    p.add_argument("run", type=Path, nargs="?", help="run folder")
    _pretrained(p)
    p.add_argument("--out", type=Path, help="the .onnx file (default <run>/policy.onnx); a .json goes beside it")
    p.add_argument("--best", action="store_true", help="export best_model.zip instead of model.zip")
    p.add_argument("--steps", type=positive_int, default=2000,
                   help="rollout steps whose observations the parity check compares (default 2000)")

    p = sub.add_parser("robustness", help="evaluate a run's policy over a sweep of physics values "
                                          "(robustness.csv and .png)")
    p.add_argument("run", type=Path, nargs="*", help="run folder; several (of one task) are swept on the same "
                                                     "grid and drawn together, e.g. with and without randomize")
    _pretrained(p)
    p.add_argument("--vary", action="append", required=True, metavar="PARAM[@NAMES]=LOW:HIGH",
                   help="a factor range of mass, friction, damping, actuator_gain or gravity, optionally only "
                        "for elements named like NAMES (fnmatch), e.g. mass@object0=0.5:2; repeat for more")
    p.add_argument("--points", type=positive_int, default=7, help="factors per parameter (default 7)")
    p.add_argument("--episodes", type=positive_int, default=20, help="fresh episodes per point (default 20)")
    p.add_argument("--onnx", type=Path, help="sweep this exported file (zoo export) instead of the saved model "
                                             "(one run only)")
    p.add_argument("--out", type=Path, help="with several runs, where their comparison goes "
                                            "(default ./robustness-compare.png)")

    p = sub.add_parser("video", help="film a run's (or a shipped policy's) fresh episodes to an MP4 "
                                     "(or a WebP or GIF clip)")
    p.add_argument("run", type=Path, nargs="?", help="run folder printed by `zoo train`")
    _pretrained(p)
    p.add_argument("--out", type=Path, help="the .mp4 file (default <run>/video.mp4), or a .webp (or .gif) for a "
                                              "short looping clip")
    p.add_argument("--episodes", type=positive_int, default=3, help="episodes (default 3)")
    p.add_argument("--size", type=size, default=(480, 360), metavar="WxH",
                   help="frame size of MuJoCo tasks (default 480x360; Atari films its 160x210 screen)")
    p.add_argument("--seed", type=non_negative_int, help="first episode's seed (default: zoo eval's, run seed + 20000)")
    p.add_argument("--seconds", type=positive_float, metavar="S",
                   help="end the film after S seconds of play, inside an episode if need be (a clip to share)")

    p = sub.add_parser("demos", help="write demonstrations as a local Minari dataset: a policy's fresh episodes, "
                                     "or DAPG's released files; --list shows the datasets")
    p.add_argument("run", type=Path, nargs="?", help="run folder whose policy plays the episodes")
    _pretrained(p)
    p.add_argument("--onnx", type=Path, metavar="FILE", help="play the run's exported ONNX file instead of its model")
    p.add_argument("--import-dapg", type=Path, metavar="FILE",
                   help="DAPG's demos or policy pickle (aravindr93/hand_dapg), read as data only; needs --task")
    p.add_argument("--task", help="the task of an --import-dapg file (adroit-door, adroit-hammer, ...)")
    p.add_argument("--episodes", type=positive_int, default=25, help="episodes (default 25; DAPG's demos: all, up to this)")
    p.add_argument("--seed", type=non_negative_int, help="first episode's seed (default: zoo eval's, run seed + 20000)")
    p.add_argument("--out", metavar="NAME", help="the dataset's name, e.g. adroit-door/expert-v0 (-v0 added "
                                                  "where no version is given)")
    p.add_argument("--if-missing", action="store_true", help="say so and write nothing when --out exists "
                                                             "(for scripts that make datasets once)")
    p.add_argument("--list", action="store_true", help="list the local datasets (where: $MINARI_DATASETS_PATH, "
                                                       "else ~/.minari/datasets)")

    p = sub.add_parser("policies", help="list the trained policies shipped with the suite, with their numbers")

    p = sub.add_parser("convert", help="make a run folder from before safe loading load as data (old statistics "
                                       "through an allow-list; old SBX models only with --trust)")
    p.add_argument("run", type=Path, help="run folder")
    p.add_argument("--trust", action="store_true",
                   help="also convert old SBX model files, which only SBX's own loader reads, by unpickling: "
                        "code in them runs. Only for folders you made yourself")

    p = sub.add_parser("tune", help="Optuna search: TPE + pruning, embedded journal or a database")
    p.add_argument("task", nargs="?", help="task name (see `zoo tasks`)")
    p.add_argument("--algo", help="algorithm (default: the task's default)")
    p.add_argument("--trials", type=positive_int, default=20,
                   help="the study's target of complete-or-pruned trials, shared by all workers (default 20)")
    p.add_argument("--steps", type=positive_int, help="training steps per trial (default: the config's)")
    p.add_argument("--storage", help="database URL (postgresql+psycopg://user:pw@host/db, sqlite:///f.db) "
                                     "or a .log journal file; default: runs/tune/<study>/journal.log")
    p.add_argument("--study", help="study name (default: <task>-<algo>)")
    p.add_argument("--seeds", type=positive_int, default=1, help="seeds per trial, averaged (default 1)")
    p.add_argument("--metric", choices=["return", "success"], default="return")
    p.add_argument("--pruner", choices=["median", "halving", "none"], default="median")
    p.add_argument("--evaluations", type=positive_int, default=5, help="evaluations per trial (default 5)")
    p.add_argument("--multi-objective", action="store_true", help="maximise the metric, minimise wall time")
    p.add_argument("--minutes", type=positive_float,
                   help="train each trial for at most this many minutes of wall-clock and score what it "
                        "reached by then: a search by time to success (--steps stays the upper bound)")
    p.add_argument("--fix", action="append", default=[], metavar="NAME=VALUE",
                   help="hold a search-space parameter at one value (repeatable; names as --describe "
                        "prints them): search around a recipe, e.g. --fix net_arch=medium")
    p.add_argument("--enqueue", action="append", default=[], metavar="NAME=VALUE[,NAME=VALUE]",
                   help="run a trial with these values before sampled ones (repeatable, one trial each; "
                        "names as --describe prints them, the rest sampled), e.g. --enqueue "
                        "learning_rate=0.002,batch_size_pow=8")
    p.add_argument("--baseline", action="store_true",
                   help="first train the shipped config once with the same budget: the score to beat")
    p.add_argument("--timeout", type=positive_int, help="stop starting trials after this many seconds")
    p.add_argument("--resume", action="store_true", help="fail unless the study already exists")
    p.add_argument("--heartbeat", type=positive_int, default=60,
                   help="database heartbeat seconds; a silent worker's trial is retried after 2x this")
    p.add_argument("--sampler-seed", type=non_negative_int, help="seed of the TPE sampler")
    _config_dir(p)
    p.add_argument("--runs-dir", type=Path, default=Path("runs"), help="root of runs/tune/<study>/")
    p.add_argument("--export", metavar="RUN_OR_STUDY",
                   help="write the best trial (or a run's) config as a hyperparams block, then exit")
    p.add_argument("--out", type=Path, help="with --export: the file to write")
    p.add_argument("--describe", metavar="ALGO", help="print ALGO's search space, then exit")

    p = sub.add_parser("dashboard", help="optuna-dashboard on a study, bound to 127.0.0.1")
    p.add_argument("study", nargs="?", help="study folder (runs/tune/<study>) when no --storage")
    p.add_argument("--storage", help="database URL instead of a study folder's journal")
    p.add_argument("--host", default="127.0.0.1", help="address to bind (default 127.0.0.1: this machine only)")
    p.add_argument("--port", type=port, default=8080, help="HTTP port (default 8080)")

    p = sub.add_parser("campaign", help="many runs (tasks x algorithms x seeds) from one YAML file, as Ray tasks "
                                        "on this machine or a cluster; resumable")
    action = p.add_subparsers(dest="action", required=True, parser_class=_Parser)
    c = action.add_parser("run", help="run every cell not done yet (a restart resumes interrupted ones)")
    c.add_argument("file", type=Path, help="the campaign file (runs_dir, runs: [{task, algo, seeds, steps, set}])")
    c.add_argument("--address", help="a running Ray cluster (ray start --head; `auto` finds the local one); "
                                     "default: start one on this machine for the campaign")
    c.add_argument("--quiet", action="store_true", help="no line per finished cell")
    c = action.add_parser("status", help="a table of the cells: done, running, interrupted, failed, pending")
    c.add_argument("file", type=Path, help="the campaign file")
    return parser
