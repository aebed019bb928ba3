"""``zoo``: the command line. Parses arguments (argparse, from the standard library: no extra
dependency and enough for flat subcommands), calls one function, and turns known errors into one
line on stderr with a non-zero exit."""

from __future__ import annotations

import argparse
import signal
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, NoReturn

from zoo.core.timing import process_started

if TYPE_CHECKING:  # the CLI imports what a command needs only when it runs
    from zoo.core.results import TrainResult

EXIT_USAGE = 2


def need(module: str, what: str) -> None:
    """An optional package a command needs, or one line naming its extra (``tasks.extras``)."""
    from tasks.extras import need as check

    check(module, what)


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


def _size(text: str) -> tuple[int, int]:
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
    parser.add_argument("--pretrained", metavar="TASK[/ALGO]",
                        help="use a trained policy shipped with the suite instead of a run folder (see zoo policies)")


def _run(args: argparse.Namespace) -> Path:
    """The run folder a command works on: the one given, or a shipped policy's working copy."""
    from zoo.deploy.pretrained import resolve_run

    return resolve_run(args.run, args.pretrained)


def build_parser() -> argparse.ArgumentParser:
    from zoo import __version__

    parser = _Parser(prog="zoo", description="Train, evaluate, tune, see and deploy robot-control policies with SB3.")
    parser.add_argument("--version", action="version", version=f"robot-zoo {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("train", help="train a task with its tuned config; prints the run folder last")
    p.add_argument("task", nargs="?", help="task name (see `zoo tasks`)")
    p.add_argument("--resume", type=Path, metavar="RUN",
                   help="continue an interrupted run to its planned steps from its latest checkpoint; a run its "
                        "time limit ended continues with a longer one: --set stop_when.minutes=M")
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
    p.add_argument("--size", type=_size, default=(160, 120), metavar="WxH",
                   help="camera frame size (default 160x120)")

    p = sub.add_parser("replay", help="open recordings in the Rerun viewer (web on 127.0.0.1 when headless)")
    p.add_argument("run", type=Path, nargs="?", help="run folder: opens every recording in rollouts/")
    p.add_argument("--file", type=Path, help="one .rrd file instead of a run folder")
    p.add_argument("--pretrained", metavar="TASK[/ALGO]",
                   help="a shipped trained policy (see zoo policies): records 3 episodes first if it has none")
    view = p.add_mutually_exclusive_group()
    view.add_argument("--web", action="store_true", default=None,
                      help="serve the web viewer (the default when there is no display)")
    view.add_argument("--native", dest="web", action="store_false", help="open the native viewer")
    p.add_argument("--host", default="127.0.0.1", help="address to bind (default 127.0.0.1: this machine only)")
    p.add_argument("--port", type=port, default=9090, help="web viewer HTTP port (default 9090)")
    p.add_argument("--grpc-port", type=port, default=9876, help="data port (default 9876)")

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
    p.add_argument("--size", type=_size, default=(480, 360), metavar="WxH",
                   help="frame size of MuJoCo tasks (default 480x360; Atari films its 160x210 screen)")
    p.add_argument("--seed", type=non_negative_int, help="first episode's seed (default: zoo eval's, run seed + 20000)")
    p.add_argument("--seconds", type=positive_float, metavar="S",
                   help="end the film after S seconds of play, inside an episode if need be (a clip to share)")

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
    return parser


def _train(args: argparse.Namespace) -> int:
    from zoo.core.errors import ZooError
    from zoo.train import resume, train

    if args.resume is not None:
        extra = [f for f in ("task", "algo", "steps", "config", "record_every", "device", "backend", "init_from",
                             "init_from_pretrained") if getattr(args, f)]
        others = [o for o in args.overrides if not o.startswith("stop_when.minutes=")]
        if extra or others or len(args.overrides) > 1:
            raise ZooError(f"--resume continues a run as it was configured (only --set stop_when.minutes=M, a "
                           f"longer time limit, may change); drop {', '.join(extra) or ' '.join(others) or '--set'}")
        minutes = _minutes(args.overrides[0].partition("=")[2]) if args.overrides else None
        return _report(resume(args.resume, quiet=args.quiet, command=["zoo", *args.argv], minutes=minutes,
                              started=process_started()))
    if not args.task:
        raise ZooError("give a TASK to train (see zoo tasks), or --resume RUN")
    overrides = args.overrides + ([f"record_every={args.record_every}"] if args.record_every is not None else [])
    overrides += [f"{key}={getattr(args, key)}" for key in ("device", "backend") if getattr(args, key)]
    init = args.init_from
    if args.init_from_pretrained:
        from zoo.deploy.pretrained import find, working_copy

        init = working_copy(find(f"{args.task}/{args.algo}" if args.algo else args.task))
    return _report(train(args.task, args.algo, args.steps, args.seed, args.runs_dir, overrides,
                         quiet=args.quiet, command=["zoo", *args.argv], config_file=args.config, init_from=init,
                         started=process_started()))


def _minutes(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not value > 0 or value == float("inf"):
        from zoo.core.errors import ZooError

        raise ZooError(f"stop_when.minutes must be a positive number of minutes, got {text!r}")
    return value


def _report(result: TrainResult) -> int:
    """The end of a `zoo train`: the final evaluation, the run folder, and for an interrupted run the
    command that resumes it (said here, not by the learner: a tune trial's run is resumed by rerunning
    the search, not by `zoo train --resume`)."""
    if result.interrupted:
        print(f"interrupted at {result.steps:,d} steps; checkpoint saved. Resume with: "
              f"zoo train --resume {result.run}", file=sys.stderr, flush=True)
    if result.final is not None:
        print(f"final: {result.final.line()} at {result.steps:,d} steps")
    print(result.run)
    return 130 if result.interrupted else 0


def _eval(args: argparse.Namespace) -> int:
    from zoo.core.errors import ZooError
    from zoo.runs import layout
    from zoo.train import evaluate_run

    if args.onnx is not None:
        if args.stochastic:
            raise ZooError("--onnx holds the deterministic policy, with no actions to sample; leave out --stochastic")
        need("onnxruntime", "zoo eval --onnx")
        from zoo.deploy.runtime import evaluate_onnx

        result = evaluate_onnx(_run(args), args.onnx, args.episodes, args.seed)
    else:
        result = evaluate_run(_run(args), args.episodes, layout.BEST_MODEL if args.best else layout.MODEL, args.seed,
                              deterministic=not args.stochastic)
    print(result.line() + (" (actions sampled from the policy)" if args.stochastic else ""))
    if kinds := result.goal_line():
        print(kinds)
    return 0


def _tasks(args: argparse.Namespace) -> int:
    from zoo.see.catalog import task_table

    print(task_table(args.refresh))
    return 0


def _record(args: argparse.Namespace) -> int:
    need("rerun", "zoo record")
    from zoo.see.record import record_run

    rollout = record_run(_run(args), args.episodes, args.out, args.size)
    line = ", ".join(f"{r:.2f}" for r in rollout.returns)
    print(f"recorded {len(rollout.returns)} episode(s), {rollout.steps} steps, true returns {line}")
    print(rollout.path)
    return 0


def _replay(args: argparse.Namespace) -> int:
    from zoo.core.errors import ZooError

    need("rerun", "zoo replay")
    need("rerun_cli", "zoo replay")
    from zoo.see.replay import recordings_of, replay

    if sum(x is not None for x in (args.run, args.file, args.pretrained)) != 1:
        raise ZooError("give one of a run folder, --file FILE.rrd or --pretrained TASK[/ALGO]")
    if args.pretrained is not None:
        run = _run(args)
        if not list((run / "rollouts").glob("*.rrd")):
            from zoo.see.record import record_run

            print(f"recording 3 episodes of {args.pretrained} into {run / 'rollouts'}", file=sys.stderr, flush=True)
            record_run(run, 3)
        args.run = run
    files = [args.file] if args.file else recordings_of(args.run)
    return replay(files, args.web, args.host, args.port, args.grpc_port)


def _show(args: argparse.Namespace) -> int:
    from zoo.see.show import show

    print(show(_run(args), args.out))
    return 0


def _export(args: argparse.Namespace) -> int:
    need("onnx", "zoo export")
    need("onnxruntime", "zoo export")
    from zoo.deploy.export import export

    done = export(_run(args), args.out, args.best, args.steps)
    print(f"parity: {done.observations} observations from rollouts, largest action difference "
          f"{done.max_diff:.1e} of the action range")
    print(done.meta)
    print(done.path)
    return 0


def _robustness(args: argparse.Namespace) -> int:
    if args.onnx is not None:
        need("onnxruntime", "zoo robustness --onnx")
    from zoo.deploy.robustness import COMPARE_PNG, check_comparable, compare, parse_vary, robustness

    varies = [parse_vary(v) for v in args.vary]
    if args.pretrained is not None:
        if args.run:
            from zoo.core.errors import ZooError

            raise ZooError("give run folders or --pretrained TASK[/ALGO], not both")
        args.run = [_run(args)]
    elif not args.run:
        from zoo.core.errors import ZooError

        raise ZooError("give at least one run folder, or --pretrained TASK[/ALGO] (see zoo policies)")
    out = args.out or Path(COMPARE_PNG)
    sweeps = []
    for spec in check_comparable(args.run, args.onnx, out):
        sweeps.append(sweep := robustness(spec, varies, args.points, args.episodes, args.onnx))
        print(sweep.table)
        print(sweep.plot)
    if len(sweeps) > 1:
        print(compare(sweeps, varies, out))
    for sweep in sweeps:
        print("\n".join(sweep.summary(varies)))
    return 0


def _video(args: argparse.Namespace) -> int:
    from zoo.see.video import video

    film = video(_run(args), args.out, args.episodes, args.size, args.seed, seconds=args.seconds)
    returns = ", ".join(f"{r:.1f}" for r in film.returns) or "none (the clip ended inside the first episode)"
    success = f", success {sum(film.successes) / len(film.successes):.2f}" if film.successes else ""
    print(f"filmed {len(film.returns)} whole episode(s), {film.frames} frames at {film.fps:g} fps, "
          f"true returns {returns}{success}")
    print(film.path)
    return 0


def _policies(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.table import Table

    from zoo.deploy.pretrained import available, describe_record, missing

    table = Table("policy", "seed", "steps", "fresh result (held-out episodes)", "its record", "size",
                  box=None, pad_edge=False)
    for policy in available():
        m = policy.manifest
        table.add_row(policy.name, str(m["seed"]), f"{m['steps']:,d}", policy.result(),
                      describe_record(m["task"], m["algo"]), f"{policy.size() / 1e6:.1f} MB")
    Console(width=200, no_color=True).print(table)
    if todo := missing():
        print(f"not shipped yet ({len(todo)}; train one with zoo train TASK): {', '.join(todo)}")
    print("use one with: zoo eval --pretrained TASK[/ALGO] (also record, replay, video, export, show, robustness)")
    return 0


def _convert(args: argparse.Namespace) -> int:
    from zoo.convert import convert

    written = convert(args.run, trust=args.trust)
    for path in written:
        print(f"wrote {path}")
    print(f"{args.run}: {len(written)} file(s) converted; zoo now reads the folder as data" if written else
          f"{args.run}: already in the safe format, nothing to convert")
    return 0


def _fixed(pairs: list[str], flag: str = "--fix") -> tuple[tuple[str, object], ...]:
    """``--fix NAME=VALUE`` pairs, each value read as YAML (``0.25``, ``medium``, ``true``, ``1e-8``)."""
    from zoo.config.loading import cli_value
    from zoo.core.errors import ZooError

    out = []
    for pair in pairs:
        name, sep, text = pair.partition("=")
        if not sep or not name or not text:
            raise ZooError(f"{flag} {pair!r}: expected NAME=VALUE, e.g. {flag} net_arch=medium")
        out.append((name, cli_value(text, f"{flag} {pair!r}")))
    return tuple(out)


def _tune(args: argparse.Namespace) -> int:
    if args.describe:
        from zoo.config.algos import get_algo
        from zoo.search import spaces

        print("\n".join(spaces.describe(spaces.space_for(get_algo(args.describe)), goal=True)))
        return 0
    if args.export:
        from zoo.search.report import export

        path = export(args.export, args.storage, args.runs_dir, args.out)
        print(path.read_text(), end="")
        print(path)
        return 0
    if not args.task:
        from zoo.core.errors import ZooError

        raise ZooError("give a TASK to tune, or --export RUN_OR_STUDY, or --describe ALGO")
    import tasks
    from zoo.search.report import report
    from zoo.search.tune import TuneSpec, study_dir, summary, tune

    algo = args.algo or tasks.get(args.task).default_algo
    spec = TuneSpec(task=args.task, algo=algo.lower(), trials=args.trials, steps=args.steps,
                    seeds=args.seeds, metric=args.metric, pruner=args.pruner,
                    evaluations=args.evaluations, multi_objective=args.multi_objective,
                    minutes=args.minutes, baseline=args.baseline, fixed=_fixed(args.fix),
                    enqueued=tuple(_fixed(trial.split(","), "--enqueue") for trial in args.enqueue))
    try:
        study = tune(spec, args.runs_dir, args.study, args.storage, args.resume, args.timeout,
                     args.heartbeat, args.sampler_seed)
    except KeyboardInterrupt:  # the stopped trial is marked failed; the finished ones are in the study
        print("zoo tune: interrupted; the study keeps its finished trials: run the same command again "
              "(or with --resume) to go on with it", file=sys.stderr)
        return 130
    folder = study_dir(args.runs_dir, study.study_name)
    for path in report(study, folder):
        print(f"wrote {path}")
    print(summary(study))
    print(folder)
    return 0


def _dashboard(args: argparse.Namespace) -> int:
    need("optuna_dashboard", "zoo dashboard")
    from zoo.search.dashboard import serve

    return serve(args.study, args.storage, args.host, args.port)


COMMANDS = {"train": _train, "eval": _eval, "tasks": _tasks, "record": _record, "replay": _replay, "show": _show,
            "export": _export, "robustness": _robustness, "video": _video, "policies": _policies, "convert": _convert,
            "tune": _tune, "dashboard": _dashboard}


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


if __name__ == "__main__":
    console()
