"""Validation records of shipped configs: train one config on several seeds, evaluate every final
model afresh, and write what a user needs to trust it.

``make bench-learn TASK=cartpole ALGO=ppo [SEEDS=3] [STEPS=N]`` writes, under
``hyperparams/records/`` (``RECORDS_DIR`` redirects it):

- ``<task>.<algo>.yml``: the command, seeds, budget in steps (and whether it is the config's full
  budget) and wall-clock, the final true return and success rate per seed with their mean and
  spread over seeds, the machine and package versions, and the resolved config with its hash
  (a record whose hash no longer matches the shipped config is stale, and the tests say so);
- ``<task>.<algo>.csv``: the learning curves, one row per evaluation and seed;
- ``<task>.<algo>.png``: the curves, mean over seeds with the min–max band.
"""

from __future__ import annotations

import argparse
import csv
import datetime
import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np

import tasks
from zoo.config import loading, records
from zoo.core import figures, timing
from zoo.core.errors import KNOWN_ERRORS, ZooError
from zoo.runs import layout
from zoo.runs.layout import STATUS
from zoo.train import evaluate_run, train

ROOT = Path(__file__).resolve().parent.parent
RECORDS = Path(os.environ.get("RECORDS_DIR") or records.RECORDS_DIR)
EVAL_SEED = layout.RECORD_EVAL_SEED
# what a record keeps per seed from each run's status.yml machine block (zoo.core.timing.MachineShare.summary)
MACHINE_KEYS = ("others_busy_cpus", "core_gflops", "cpu")


def config_hash(task: str, algo: str) -> tuple[dict, str]:
    """The shipped config as data, and a hash of it that changes when any setting does."""
    data = layout.resolved(loading.load(task, algo))
    return data, records.digest(data)


def _demonstrations(name: str) -> dict:
    """What a record trained with ``demos:`` learnt from: the dataset's size, result and source."""
    from zoo.demos import datasets

    found = datasets.summary(datasets.load(name))
    return {"dataset": found.ident, "episodes": found.episodes, "steps": found.steps,
            "mean_return": round(found.mean_return, 2),
            **({"success_rate": round(found.success, 4)} if found.success is not None else {}),
            "source": found.source}


def check_run(run: Path, task: str, algo: str, data: dict, budget: int) -> int:
    """A finished run of exactly the shipped config at ``budget`` steps: its seed, or a ZooError."""
    spec = layout.load_run(run)
    trained = loading.read_yaml(run / layout.CONFIG)["hyperparams"]
    if (spec.task, spec.algo) != (task, algo):
        raise ZooError(f"{run} is a {spec.task}/{spec.algo} run, not {task}/{algo}")
    if records.comparable({**trained, "n_timesteps": budget}) != records.comparable({**data, "n_timesteps": budget}):
        raise ZooError(f"{run} was not trained with the shipped {algo} config for {task}; retrain it")
    status = layout.read_status(run)
    limit = (trained.get("stop_when") or {}).get("steps")
    cut = limit == budget and trained["n_timesteps"] == data["n_timesteps"] and status.get("steps") == budget
    if status.get("status") != "finished" or not (trained["n_timesteps"] == budget or cut):
        raise ZooError(f"{run} did not finish a {budget}-step run (status: {status or 'none'}); "
                       f"pass --steps with the budget it was trained for, or resume it")
    if budget < data["n_timesteps"] and not cut and (moving := records.scheduled(data)):
        raise ZooError(f"{run} trained n_timesteps={budget:,d}, so its {', '.join(moving)} ran over {budget:,d} "
                       f"steps, not the config's {data['n_timesteps']:,d}; for the config's first {budget:,d} "
                       f"steps train it with --set stop_when.steps={budget}")
    return spec.seed


def resumed(run: Path) -> bool:
    """Whether ``zoo train --resume`` continued this run (it adds a line to ``command.txt``)."""
    path = run / layout.COMMAND
    return path.is_file() and "# resumed at step" in path.read_text()


def run_wall_s(run: Path) -> float:
    """Start of the run (meta.yml) to its status file: the wall-clock of a run trained elsewhere. A
    resumed run (over several sessions, say) counts its training clock instead, which checkpoints
    carry across a resume: its last evaluation's ``wall_s``, the time a run without the break
    would have taken (the work redone after the last checkpoint is not counted twice, the time
    between the processes not at all)."""
    if resumed(run) and (rows := layout.evaluations(run)) and rows[-1].get("wall_s"):
        return float(rows[-1]["wall_s"])
    meta = loading.read_yaml(run / "meta.yml") if (run / "meta.yml").is_file() else {}
    if isinstance(meta, dict) and "started" in meta:
        started = datetime.datetime.strptime(str(meta["started"]), "%Y-%m-%dT%H:%M:%S%z").timestamp()
    else:  # tabular runs made before they wrote meta.yml: their config file is written at the start
        started = (run / layout.CONFIG).stat().st_mtime
    return (run / STATUS).stat().st_mtime - started


def sharing(seeds: list[int], others: list[float | None]) -> str:
    """Which seeds had the machine to themselves while they trained, from each run's ``status.yml``
    (other processes' average busy CPUs; None for a run made before runs measured it)."""
    groups: dict[bool | None, list[str]] = {}
    for seed, busy in zip(seeds, others, strict=True):
        groups.setdefault(timing.alone(busy), []).append(str(seed))
    said = {True: "with the machine to itself", False: "sharing it with other jobs",
            None: "with other jobs possibly sharing it"}
    return "; ".join(f"seed{'s' if len(g) > 1 else ''} {', '.join(g)} {said[k]}" for k, g in groups.items())


def spread(values: list[float]) -> dict:
    return {"mean": round(statistics.fmean(values), 4), "std": round(float(np.std(values)), 4),
            "min": round(min(values), 4), "max": round(max(values), 4),
            "per_seed": [round(v, 4) for v in values]}


def plot(curves: list[dict], path: Path, title: str, metric: str) -> None:
    """Two panels: the mean over seeds with the min-max band against environment steps, and each
    seed against wall-clock minutes (what a user waits for)."""
    plt = figures.pyplot()
    steps = sorted({int(r["timesteps"]) for r in curves})
    by_step = [[float(r[metric]) for r in curves if int(r["timesteps"]) == s and r[metric] != ""] for s in steps]
    keep = [(s, v) for s, v in zip(steps, by_step) if v]
    fig, (ax, wall) = plt.subplots(1, 2, figsize=(10, 3.5), sharey=True)
    xs = [s for s, _ in keep]
    ax.plot(xs, [np.mean(v) for _, v in keep], marker="o")
    ax.fill_between(xs, [min(v) for _, v in keep], [max(v) for _, v in keep], alpha=0.25)
    ax.set(xlabel="environment steps", ylabel=metric.replace("_", " "), title=title)
    for seed in sorted({r["seed"] for r in curves}, key=str):
        rows = [r for r in curves if r["seed"] == seed and r[metric] != "" and r.get("wall_s", "") != ""]
        wall.plot([float(r["wall_s"]) / 60 for r in rows], [float(r[metric]) for r in rows], marker=".",
                  label=f"seed {seed}")
    wall.set(xlabel="wall-clock minutes (this machine)", title="against wall-clock")
    wall.legend(fontsize=8)
    for a in (ax, wall):
        a.grid(alpha=0.3)
    fig.tight_layout()
    figures.save_png(fig, path, dpi=110)


def earlier_record(stem: str, digest: str, budget: int, episodes: int, seeds: list[int],
                   stochastic: bool) -> tuple[dict, list[dict]]:
    """The record (and its curves) that ``--add`` extends; it must be of the same config, budget and
    evaluation, and hold none of ``seeds``."""
    path = RECORDS / f"{stem}.yml"
    if not path.is_file():
        raise ZooError(f"--add: there is no record {path} to add to; leave out --add to make one")
    old = loading.read_yaml(path)
    if old.get("config_sha") != digest or old.get("budget_steps") != budget:
        raise ZooError(f"--add: {path} is of another config or budget ({old.get('config_sha')}, "
                       f"{old.get('budget_steps')} steps); leave out --add to replace it")
    if old["fresh_evaluation"]["episodes"] != episodes:
        raise ZooError(f"--add: {path} evaluated {old['fresh_evaluation']['episodes']} episodes per seed; "
                       f"pass --episodes {old['fresh_evaluation']['episodes']}")
    if ("stochastic_return" in old["fresh_evaluation"]) != stochastic:
        had, flag = ("has no", "leave out") if stochastic else ("has", "pass")
        raise ZooError(f"--add: {path} {had} a stochastic evaluation per seed; {flag} --stochastic, "
                       f"as its seeds were made")
    if set(old["seeds"]) & set(seeds):
        raise ZooError(f"--add: {path} already has seed(s) {sorted(set(old['seeds']) & set(seeds))}")
    with (RECORDS / f"{stem}.csv").open() as fh:
        return old, list(csv.DictReader(fh))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("task")
    parser.add_argument("algo", nargs="?", help="default: the task's default algorithm")
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--first-seed", type=int, default=0, help="train seeds from this one (default 0)")
    parser.add_argument("--steps", type=int, help="budget (default: the config's n_timesteps)")
    parser.add_argument("--episodes", type=int, default=20, help="fresh evaluation episodes per seed")
    parser.add_argument("--runs-dir", type=Path, default=ROOT / "runs" / "bench-learn")
    parser.add_argument("--from-runs", type=Path, nargs="+", metavar="RUN",
                        help="make the record from these finished runs of the shipped config (one per "
                             "seed, trained side by side, say) instead of training")
    parser.add_argument("--stochastic", action="store_true",
                        help="also evaluate each seed with actions sampled from its policy, the protocol of "
                             "RL Zoo's Atari numbers (fresh_evaluation.stochastic_return)")
    parser.add_argument("--add", action="store_true",
                        help="add these seeds to the existing record of the same config and budget "
                             "(seeds gathered over several sessions) instead of replacing it")
    args = parser.parse_args()
    task = tasks.get(args.task)
    args.algo = args.algo or task.default_algo
    data, digest = config_hash(task.name, args.algo)
    budget = args.steps or data["n_timesteps"]
    if args.from_runs:
        seeds = [check_run(run, task.name, args.algo, data, budget) for run in args.from_runs]
        if len(set(seeds)) != len(seeds):
            raise ZooError(f"--from-runs: two runs share a seed ({sorted(seeds)}); pass one run per seed")
        folders = list(args.from_runs)
    else:
        seeds, folders = list(range(args.first_seed, args.first_seed + args.seeds)), []
    stem = f"{task.name}.{args.algo}"
    if args.add:  # before any training: a record that cannot take these seeds is said at once
        old, old_curves = earlier_record(stem, digest, budget, args.episodes, seeds, args.stochastic)
    walls, returns, successes, curves, trained_steps, sampled = [], [], [], [], [], []
    # per seed, what each run's status.yml says of its machine (zoo.core.timing; None: not measured)
    machine: dict[str, list] = {key: [] for key in MACHINE_KEYS}
    solved = timed_out = None
    for k, seed in enumerate(seeds):
        if args.from_runs:
            run, wall = folders[k], run_wall_s(folders[k])
        else:
            start = time.perf_counter()
            # a budget below the config's: its first `budget` steps, schedules over its n_timesteps
            short = [f"stop_when.steps={budget}"] if budget < data["n_timesteps"] else []
            run = train(task.name, args.algo, steps=None if short else budget, seed=seed, runs_dir=args.runs_dir,
                        overrides=short, quiet=True).run
            wall = time.perf_counter() - start
        walls.append(wall)
        status = layout.read_status(run)
        trained_steps.append(int(status["steps"]))
        for key in MACHINE_KEYS:
            machine[key].append(status.get("machine", {}).get(key))
        solved = solved or status.get("solved")
        if int(status["steps"]) < budget:  # a limit below the budget (a step limit at it is the budget)
            timed_out = timed_out or status.get("timed_out")
        fresh = evaluate_run(run, args.episodes, seed=EVAL_SEED + seed)
        returns.append(fresh.mean)
        if fresh.successes:
            successes.append(fresh.success_rate)
        if args.stochastic:  # the same fresh episodes, actions sampled
            sampled.append(evaluate_run(run, args.episodes, seed=EVAL_SEED + seed, deterministic=False).mean)
        curves += [{"seed": seed, **row} for row in layout.evaluations(run)]
        print(f"seed {seed}: {fresh.line()} ({walls[-1]:.0f} s)"
              + (f"; actions sampled: return {sampled[-1]:.2f}" if args.stochastic else ""), flush=True)
    trained = (("from finished runs (" + ", ".join(f.name for f in folders) + "); wall-clock from each run's "
                "start to its end" + "".join(f"; {f.name} resumed: its training clock, carried by its checkpoints"
                                             for f in folders if resumed(f)))
               if folders else "by this command, one seed after another")
    if args.add:
        seeds = [*old["seeds"], *seeds]
        walls = [*old["wall_s"]["per_seed"], *walls]
        returns = [*old["fresh_evaluation"]["return"]["per_seed"], *returns]
        if successes:
            successes = [*old["fresh_evaluation"]["success_rate"]["per_seed"], *successes]
        if sampled:
            sampled = [*old["fresh_evaluation"]["stochastic_return"]["per_seed"], *sampled]
        curves = [*old_curves, *curves]
        trained_steps = [*old.get("steps_trained", {}).get("per_seed", [budget] * len(old["seeds"])), *trained_steps]
        machine = {key: [*old.get("machine_share", {}).get(key, [None] * len(old["seeds"])), *values]
                   for key, values in machine.items()}
        solved = solved or old.get("stopped_when")
        timed_out = timed_out or old.get("time_limit")
        added = seeds[len(old['seeds']):]
        trained = f"{old['trained']}; then seed{'s' if len(added) > 1 else ''} {', '.join(map(str, added))} {trained}"
        # in seed order, whatever order they finished in (a campaign adds each seed as it finishes)
        order = sorted(range(len(seeds)), key=seeds.__getitem__)
        seeds, walls, returns, successes, sampled, trained_steps = (
            [values[i] for i in order] if values else values
            for values in (seeds, walls, returns, successes, sampled, trained_steps))
        machine = {key: [values[i] for i in order] for key, values in machine.items()}
    args.seeds = len(seeds)
    command = f"make bench-learn TASK={task.name} ALGO={args.algo} SEEDS={args.seeds}"
    if own := os.environ.get(loading.CONFIG_DIR_ENV):  # a config of a folder of its own (hyperparams/demos/...)
        def shown(path: Path) -> Path:
            path = path.resolve()
            return path.relative_to(ROOT) if path.is_relative_to(ROOT) else path

        command = f"{loading.CONFIG_DIR_ENV}={shown(Path(own))} RECORDS_DIR={shown(RECORDS)} " + command
    record = {
        "task": task.name, "algo": args.algo, "command": command + (f" STEPS={args.steps}" if args.steps else ""),
        "seeds": seeds, "budget_steps": budget,
        "full_budget": budget >= data["n_timesteps"],
        # below the budget where stop_when ended a run: the steps each seed trained
        "steps_trained": spread(trained_steps),
        **({"stopped_when": solved} if solved else {}),
        # the time limit (stop_when.minutes) that ended a run before its budget
        **({"time_limit": timed_out} if timed_out else {}),
        "wall_s": spread([round(w, 1) for w in walls]),
        # per seed, the CPUs other processes kept busy on average while it trained, how fast one core
        # multiplied matrices meanwhile and which CPU it was (zoo.core.timing; None: not measured)
        "machine_share": {"others_busy_cpus": machine["others_busy_cpus"],
                          "seeds": sharing(seeds, machine["others_busy_cpus"]),
                          "core_gflops": machine["core_gflops"], "cpu": machine["cpu"]},
        "trained": trained,
        "fresh_evaluation": {"episodes": args.episodes, "seeds": f"{EVAL_SEED} + training seed",
                             "deterministic": True, "return": spread(returns),
                             **({"success_rate": spread(successes)} if successes else {}),
                             # the same evaluation seeds with actions sampled from the policy (--stochastic)
                             **({"stochastic_return": spread(sampled)} if sampled else {})},
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "python": platform.python_version(),
                    "gpu": "none used" if data.get("device", "auto") != "cuda" else "cuda",
                    "packages": layout.package_versions()},
        "date": time.strftime("%Y-%m-%d"),
        "config_sha": digest, "config": data,
        **({"demonstrations": _demonstrations(data["demos"]["dataset"])} if data.get("demos") else {}),
    }
    RECORDS.mkdir(parents=True, exist_ok=True)
    layout.write_csv(RECORDS / f"{stem}.csv", curves)
    metric = "success_rate" if successes else "mean_return"
    plot(curves, RECORDS / f"{stem}.png", f"{task.name} · {args.algo} · seeds {', '.join(map(str, seeds))}", metric)
    layout.write_yaml(RECORDS / f"{stem}.yml", record)
    print(RECORDS / f"{stem}.yml")


if __name__ == "__main__":
    try:
        main()
    except KNOWN_ERRORS as exc:  # an unknown task, algorithm or config: one line, as the CLI says it
        raise SystemExit(f"bench-learn: error: {exc}") from None
