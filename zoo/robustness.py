"""``zoo robustness RUN --vary friction=0.5:1.5``: how a trained policy degrades when the physics
changes. Each varied parameter is swept on its own (the others nominal) over ``points`` factors; at
each point the saved policy (or its ONNX export) plays the same fresh episodes, so the points differ
only in the physics. Writes ``robustness.csv`` and ``robustness.png`` (true return and success
against each factor, the range the run trained on shaded) into the run folder."""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import tasks
from tasks.randomize import PHYSICAL
from zoo import runs
from zoo.envs import make_vec_env
from zoo.errors import ZooError, nearest
from zoo.evaluate import evaluate, load_model
from zoo.schema import FactorConfig, RandomizeConfig

CSV, PNG = "robustness.csv", "robustness.png"
MAX_ENVS = 10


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


def robustness(run: Path, varies: list[Vary], points: int, episodes: int,
               onnx: Path | None = None) -> tuple[Path, Path]:
    spec = runs.load_run(run)
    hp = spec.hyperparams
    if getattr(hp, "backend", None) is None:
        raise ZooError(f"{run} is a tabular run on a grid world: it has no physics to vary")
    task = tasks.get(spec.task)
    trained = hp.randomize
    policy, stats = None, None
    if onnx is not None:
        from zoo.export import OnnxPolicy

        if not onnx.is_file():
            raise ZooError(f"--onnx {onnx} does not exist; make it with: zoo export {run}")
        policy, hp_env = OnnxPolicy(onnx), hp.model_copy(update={"normalize": False})
    else:
        stats, hp_env = runs.stats_for(spec), hp
    rows = []
    for vary in varies:
        own = getattr(trained, vary.name) if trained is not None else None
        match = vary.match or (own.match if own is not None else "*")
        for factor in np.linspace(vary.low, vary.high, points):
            block = RandomizeConfig(**{vary.name: FactorConfig(range=(float(factor), float(factor)), match=match)})
            env = make_vec_env(task, hp_env.model_copy(update={"randomize": block}), spec.seed + runs.FRESH_SEED,
                               n_envs=min(episodes, MAX_ENVS), training=False, randomize=True, stats=stats)
            try:
                if policy is None:
                    policy = load_model(spec, env)
                result = evaluate(policy, env, episodes)  # type: ignore[arg-type]
            finally:
                env.close()
            rows.append({"parameter": vary.name, "factor": round(float(factor), 4), "match": match,
                         "mean_return": round(result.mean, 3), "std_return": round(result.std, 3),
                         "success_rate": round(result.success_rate, 3) if result.successes else "",
                         "episodes": episodes, "policy": str(onnx) if onnx else runs.MODEL})
            print(f"{vary.name} x{factor:.3g}: {result.line()}", flush=True)
    out = run / CSV
    with runs.atomic_path(out) as tmp, tmp.open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    return out, _plot(run, spec.task, rows, varies, trained)


def _plot(run: Path, task: str, rows: list[dict], varies: list[Vary], trained: RandomizeConfig | None) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(varies), figsize=(4.5 * len(varies), 3.4), squeeze=False)
    for ax, vary in zip(axes[0], varies):
        mine = [r for r in rows if r["parameter"] == vary.name]
        x = [r["factor"] for r in mine]
        ax.plot(x, [r["mean_return"] for r in mine], "o-", color="tab:blue", label="true return")
        ax.set_xlabel(f"{vary.name} (x nominal)")
        ax.set_ylabel("mean true return", color="tab:blue")
        ax.axvline(1.0, color="grey", lw=0.8, ls=":")
        band = getattr(trained, vary.name) if trained is not None else None
        if band is not None:
            ax.axvspan(*band.range, color="tab:green", alpha=0.12, label="trained on")
        if mine[0]["success_rate"] != "":
            twin = ax.twinx()
            twin.plot(x, [r["success_rate"] for r in mine], "s--", color="tab:orange", label="success")
            twin.set_ylim(-0.05, 1.05)
            twin.set_ylabel("success rate", color="tab:orange")
        ax.set_title(f"{task}: {vary.name}")
        ax.legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    out = run / PNG
    with runs.atomic_path(out) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)
    return out
