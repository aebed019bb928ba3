"""What each ``zoo`` subcommand does, one small handler each: it imports what the command needs
only when it runs (a ``zoo --help`` loads no torch), calls one function of the packages below and
prints its result."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from zoo.core.timing import process_started

if TYPE_CHECKING:
    from zoo.core.results import TrainResult


def need(module: str, what: str) -> None:
    """An optional package a command needs, or one line naming its extra (``tasks.extras``)."""
    from tasks.extras import need as check

    check(module, what)



def _run(args: argparse.Namespace) -> Path:
    """The run folder a command works on: the one given, or a shipped policy's working copy."""
    from zoo.deploy.pretrained import resolve_run

    return resolve_run(args.run, args.pretrained)



def _train(args: argparse.Namespace) -> int:
    from zoo.core.errors import ZooError
    from zoo.train import resume, train

    if args.resume is not None:
        extra = [f for f in ("task", "algo", "config", "record_every", "device", "backend", "init_from",
                             "init_from_pretrained") if getattr(args, f)]
        others = [o for o in args.overrides if not o.startswith("stop_when.minutes=")]
        if extra or others or len(args.overrides) > 1:
            raise ZooError(f"--resume continues a run as it was configured (only a larger budget, --steps N, and "
                           f"a longer time limit, --set stop_when.minutes=M, may change); drop "
                           f"{', '.join(extra) or ' '.join(others) or '--set'}")
        minutes = _minutes(args.overrides[0].partition("=")[2]) if args.overrides else None
        return _report(resume(args.resume, quiet=args.quiet, command=["zoo", *args.argv], minutes=minutes,
                              started=process_started(), steps=args.steps))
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
        raise ZooError("give one of a run folder, --file FILE.rrd or --pretrained TASK[/ALGO[/VARIANT]]")
    if args.pretrained is not None:
        run = _run(args)
        if not list((run / "rollouts").glob("*.rrd")):
            from zoo.see.record import record_run

            print(f"recording 3 episodes of {args.pretrained} into {run / 'rollouts'}", file=sys.stderr, flush=True)
            record_run(run, 3)
        args.run = run
    files = [args.file] if args.file else recordings_of(args.run)
    return replay(files, args.web, args.host, args.port, args.data_port)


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

            raise ZooError("give run folders or --pretrained TASK[/ALGO[/VARIANT]], not both")
        args.run = [_run(args)]
    elif not args.run:
        from zoo.core.errors import ZooError

        raise ZooError("give at least one run folder, or --pretrained TASK[/ALGO[/VARIANT]] (see zoo policies)")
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


def _demos(args: argparse.Namespace) -> int:
    from zoo.core.errors import ZooError

    need("minari", "zoo demos")
    from zoo.demos import datasets

    if args.list:
        if args.run or args.pretrained or args.import_dapg or args.out:
            raise ZooError("--list shows the datasets; give it alone")
        found = datasets.listing()
        for item in found:
            success = f", success {item.success:.2f}" if item.success is not None else ""
            print(f"{item.ident}: {item.env_id}, {item.episodes} episodes, {item.steps:,d} steps, "
                  f"mean return {item.mean_return:.1f}{success}; {item.source}")
        print(f"{len(found)} dataset(s) in {datasets.root()}")
        return 0
    if args.out is None:
        raise ZooError("--out NAME: name the dataset to write (e.g. --out adroit-door/expert-v0)")
    if args.if_missing and datasets.exists(args.out):
        print(f"{datasets.dataset_id(args.out)} exists: nothing written")
        return 0
    if args.onnx is not None:
        need("onnxruntime", "zoo demos --onnx")
    from zoo.deploy.demos import write_demos

    run = _run(args) if args.run is not None or args.pretrained is not None else None
    made = write_demos(args.out, args.episodes, run, args.onnx, args.import_dapg, args.task, args.seed)
    success = f", success {made.success:.2f}" if made.success is not None else ""
    print(f"wrote {made.episodes} episodes, {made.steps:,d} steps, mean return {made.mean_return:.1f}{success}")
    print(f"{made.ident} (minari.load_dataset({made.ident!r}); train with --set demos.dataset={made.ident})")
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
                      describe_record(m["task"], m["algo"], policy.variant), f"{policy.size() / 1e6:.1f} MB")
    Console(width=200, no_color=True).print(table)
    if todo := missing():
        print(f"not shipped yet ({len(todo)}; train one with zoo train TASK): {', '.join(todo)}")
    print("use one with: zoo eval --pretrained TASK[/ALGO[/VARIANT]] (also record, replay, video, export, show, "
          "robustness)")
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


def _campaign(args: argparse.Namespace) -> int:
    from zoo.campaign import engine, plan

    campaign = plan.read(args.file)
    if args.action == "status":
        return engine.status(campaign)
    need("ray", "zoo campaign run")
    return engine.run(campaign, args.address, args.quiet)


COMMANDS = {"train": _train, "eval": _eval, "tasks": _tasks, "record": _record, "replay": _replay, "show": _show,
            "export": _export, "robustness": _robustness, "video": _video, "demos": _demos, "policies": _policies, "convert": _convert,
            "tune": _tune, "dashboard": _dashboard, "campaign": _campaign}

