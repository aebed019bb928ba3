"""``zoo robustness RUN --vary friction=0.5:1.5``: how a trained policy degrades when the physics
changes. Each varied parameter is swept on its own (the others nominal) over ``points`` factors; at
each point the saved policy (or its ONNX export) plays the same fresh episodes, so the points differ
only in the physics. Writes ``robustness.csv`` and ``robustness.png`` (true return and success
against each factor, the range the run trained on shaded) into the run folder, with a first row for
the nominal physics. Several runs (say one trained with ``randomize:`` and one without) are swept on
the same grid and drawn together (``compare``); ``kept`` is the span of factors around the nominal
value over which a policy keeps most of its own nominal score."""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

import tasks
from tasks.randomize import PHYSICAL
from zoo.config.algos import get_algo
from zoo.config.sections import FactorConfig, RandomizeConfig
from zoo.core import figures
from zoo.core.atomic import atomic_path
from zoo.core.errors import ZooError, nearest
from zoo.core.results import EvalResult
from zoo.learners.sb3.envs import make_vec_env
from zoo.learners.sb3.evaluate import evaluate, load_model
from zoo.runs import layout

CSV, PNG, COMPARE_PNG = "robustness.csv", "robustness.png", "robustness-compare.png"
MAX_ENVS = 10
KEEP = 0.8  # "keeps most of its score": at least this fraction of its own nominal score


@dataclass(frozen=True)
class Vary:
    name: str
    low: float
    high: float
    match: str | None = None  # None: the run's own randomize match, else every element


def parse_vary(text: str) -> Vary:
    """``friction=0.5:1.5`` or ``mass@object0=0.5:2`` (only the elements named like ``object0``) ->
    Vary; a bad one is a one-line error naming the valid parameters."""
    head, sep, span = text.partition("=")
    name, _, match = head.partition("@")
    if name not in PHYSICAL:
        raise ZooError(f"--vary {text!r}: unknown parameter {name!r}{nearest(name, PHYSICAL)}; "
                       f"choose from {', '.join(PHYSICAL)}")
    try:
        low, high = (float(x) for x in span.split(":"))
    except ValueError:
        raise ZooError(f"--vary {text!r}: expected {name}=LOW:HIGH, factors of the nominal value "
                       f"(e.g. {name}=0.5:1.5)") from None
    if not 0 < low < high:
        raise ZooError(f"--vary {text!r}: give 0 < LOW < HIGH")
    return Vary(name, low, high, match or None)


def check_comparable(folders: list[Path], onnx: Path | None, out: Path | None = None) -> list[layout.RunSpec]:
    """The runs to sweep, loaded once and checked before any sweep runs: each has physics (not a grid
    world) and safe-format statistics, each is named once, several are of one task, and their
    comparison has a folder to go to."""
    if out is not None and len(folders) > 1 and not out.parent.is_dir():
        raise ZooError(f"--out {out}: the folder {out.parent} does not exist; create it or name another")
    if onnx is not None and len(folders) > 1:
        raise ZooError("--onnx names one exported policy: give one run with it, or drop --onnx to compare runs")
    if len(set(map(Path.resolve, folders))) < len(folders):
        raise ZooError("a run is named twice: give each run folder once")
    specs = [layout.load_run(folder) for folder in folders]
    for spec in specs:
        if get_algo(spec.algo).tabular:
            raise ZooError(f"{spec.path} is a tabular run on a grid world: it has no physics to vary")
        if onnx is None:  # an old-format folder is refused before any sweep has run
            layout.stats_for(spec)
    names = {spec.task for spec in specs}
    if len(names) > 1:
        raise ZooError(f"the runs are of different tasks ({', '.join(sorted(names))}): a comparison sweeps one "
                       f"task's physics; give runs of one task")
    return specs


@dataclass(frozen=True)
class Sweep:
    run: Path
    task: str
    rows: list[dict]  # robustness.csv's rows, the nominal one first
    trained: RandomizeConfig | None  # the run's own randomize block
    table: Path
    plot: Path

    def score(self, row: dict) -> float:
        """Success rate where the task has one, else the mean true return."""
        return float(row["success_rate"]) if row["success_rate"] != "" else float(row["mean_return"])

    @property
    def measure(self) -> str:
        return "success" if self.rows[0]["success_rate"] != "" else "return"

    def series(self, parameter: str) -> list[dict]:
        """The sweep of one parameter by factor, with the nominal row at 1.0 where the sweep spans it."""
        mine = [r for r in self.rows if r["parameter"] == parameter]
        factors = [r["factor"] for r in mine]
        if min(factors) < 1.0 < max(factors) and 1.0 not in factors:
            mine.append({**self.rows[0], "parameter": parameter, "match": mine[0]["match"]})
        return sorted(mine, key=lambda r: r["factor"])

    def kept(self, parameter: str) -> tuple[float, float] | None:
        """The span of swept factors, around the one nearest the nominal 1.0, over which the score
        stays at least KEEP of the policy's own nominal score (None: not even there)."""
        mine = self.series(parameter)
        nominal = self.score(self.rows[0])
        ok = [self.score(r) >= KEEP * nominal if nominal >= 0 else self.score(r) >= nominal / KEEP
              for r in mine]
        centre = min(range(len(mine)), key=lambda i: abs(np.log(mine[i]["factor"])))
        if not ok[centre]:
            return None
        lo = hi = centre
        while lo > 0 and ok[lo - 1]:
            lo -= 1
        while hi < len(mine) - 1 and ok[hi + 1]:
            hi += 1
        return mine[lo]["factor"], mine[hi]["factor"]

    def summary(self, varies: list[Vary]) -> list[str]:
        nominal = self.score(self.rows[0])
        lines = [f"{self.run}: nominal {self.measure} {nominal:.2f}"
                 + (f", trained on {_trained_text(self.trained)}" if self.trained is not None else
                    ", trained on the nominal physics")]
        for vary in varies:
            span = self.kept(vary.name)
            where = ("nowhere swept" if span is None else f"only at x{span[0]:.3g}" if span[0] == span[1] else
                     f"over x{span[0]:.3g}-{span[1]:.3g}")
            lines.append(f"  {vary.name}: keeps >= {KEEP:.0%} of it {where}")
        return lines


def _trained_text(trained: RandomizeConfig) -> str:
    factors = [f"{name} x{f.range[0]:g}-{f.range[1]:g}" + (f" ({f.match})" if f.match != "*" else "")
               for name in PHYSICAL if (f := getattr(trained, name)) is not None]
    extras = [f"{name} {value:g}" for name in ("obs_noise", "action_noise", "action_delay", "obs_delay")
              if (value := getattr(trained, name))]
    return ", ".join(factors + extras) or "nothing"


def robustness(spec: layout.RunSpec, varies: list[Vary], points: int, episodes: int,
               onnx: Path | None = None) -> Sweep:
    """Sweep one run, as ``check_comparable`` gave it back."""
    run, hp = spec.path, spec.deep
    task = tasks.get(spec.task)
    trained = hp.randomize
    policy: Any = None  # an OnnxPolicy, or the run's model once loaded
    stats = None
    if onnx is not None:
        from zoo.deploy.runtime import OnnxPolicy

        if not onnx.is_file():
            raise ZooError(f"--onnx {onnx} does not exist; make it with: zoo export {run}")
        policy, hp_env = OnnxPolicy(onnx), hp.model_copy(update={"normalize": False})
    else:
        stats, hp_env = layout.stats_for(spec), hp

    def play(block: RandomizeConfig | None) -> EvalResult:
        nonlocal policy
        env = make_vec_env(task, hp_env.model_copy(update={"randomize": block}), spec.seed + layout.FRESH_SEED,
                           n_envs=min(episodes, MAX_ENVS), training=False, randomize=block is not None,
                           stats=stats)
        try:
            if policy is None:
                policy = load_model(spec, env)
            return evaluate(policy, env, episodes)  # an OnnxPolicy has predict() as SB3 models do
        finally:
            env.close()

    def row(parameter: str, factor: float, match: str, result: EvalResult) -> dict:
        return {"parameter": parameter, "factor": float(factor), "match": match,
                "mean_return": round(result.mean, 3), "std_return": round(result.std, 3),
                "success_rate": round(result.success_rate, 3) if result.successes else "",
                "episodes": episodes, "policy": str(onnx) if onnx else layout.MODEL}

    result = play(None)
    print(f"nominal: {result.line()}", flush=True)
    rows = [row("nominal", 1.0, "", result)]
    for vary in varies:
        own = getattr(trained, vary.name) if trained is not None else None
        match = vary.match or (own.match if own is not None else "*")
        for factor in np.linspace(vary.low, vary.high, points).round(4):  # 1.0000000000000002 is not 1
            result = play(RandomizeConfig.model_validate({vary.name: FactorConfig(range=(float(factor),) * 2,
                                                                                  match=match)}))
            rows.append(row(vary.name, factor, match, result))
            print(f"{vary.name} x{factor:.3g}: {result.line()}", flush=True)
    out = run / CSV
    with atomic_path(out) as tmp, tmp.open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    sweep = Sweep(run, spec.task, rows, trained, out, run / PNG)
    _plot(sweep, varies)
    return sweep


def _plot(sweep: Sweep, varies: list[Vary]) -> None:
    plt = figures.pyplot()
    fig, axes = plt.subplots(1, len(varies), figsize=(4.5 * len(varies), 3.4), squeeze=False)
    for ax, vary in zip(axes[0], varies):
        mine = sweep.series(vary.name)
        x = [r["factor"] for r in mine]
        ax.plot(x, [r["mean_return"] for r in mine], "o-", color="tab:blue", label="true return")
        ax.set_xlabel(f"{vary.name} (x nominal)")
        ax.set_ylabel("mean true return", color="tab:blue")
        ax.axvline(1.0, color="grey", lw=0.8, ls=":")
        band = getattr(sweep.trained, vary.name) if sweep.trained is not None else None
        if band is not None:
            ax.axvspan(*band.range, color="tab:green", alpha=0.12, label="trained on")
        if sweep.measure == "success":
            twin = ax.twinx()
            twin.plot(x, [r["success_rate"] for r in mine], "s--", color="tab:orange", label="success")
            twin.set_ylim(-0.05, 1.05)
            twin.set_ylabel("success rate", color="tab:orange")
        ax.set_title(f"{sweep.task}: {vary.name}")
        ax.legend(loc="lower left", fontsize=8)
    _save(fig, sweep.plot)


def compare(sweeps: list[Sweep], varies: list[Vary], out: Path) -> Path:
    """One panel per varied parameter with every run's score against the factor, each run's training
    range shaded in its colour."""
    plt = figures.pyplot()
    fig, axes = plt.subplots(1, len(varies), figsize=(4.8 * len(varies), 3.6), squeeze=False)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, vary in zip(axes[0], varies):
        for sweep, colour in zip(sweeps, colours):
            mine = sweep.series(vary.name)
            band = getattr(sweep.trained, vary.name) if sweep.trained is not None else None
            label = sweep.run.name + (f" (trained x{band.range[0]:g}-{band.range[1]:g})" if band else
                                      " (trained nominal)" if sweep.trained is None else "")
            ax.plot([r["factor"] for r in mine], [sweep.score(r) for r in mine], "o-", color=colour, label=label)
            if band is not None:
                ax.axvspan(*band.range, color=colour, alpha=0.1)
        ax.axvline(1.0, color="grey", lw=0.8, ls=":")
        ax.set_xlabel(f"{vary.name} (x nominal)")
        ax.set_ylabel(f"{sweeps[0].measure} ({sweeps[0].rows[0]['episodes']} fresh episodes)")
        if sweeps[0].measure == "success":
            ax.set_ylim(-0.05, 1.05)
        ax.set_title(f"{sweeps[0].task}: {vary.name}")
        ax.legend(loc="best", fontsize=7)
    _save(fig, out)
    return out


def _save(fig, out: Path) -> None:
    fig.tight_layout()
    figures.save_png(fig, out, dpi=110)
