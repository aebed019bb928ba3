"""Optuna storage cost: per-trial overhead of each storage, and cartpole trials per hour.

Overhead: a trivial objective that asks the same 12 parameters as the PPO space, reports 5
intermediate values and sets two user attributes, timed per trial on each storage (journal file,
SQLite, PostgreSQL started here as in the tests). Trials per hour: ``zoo tune cartpole`` on the
journal and on PostgreSQL with the same tiny budget. Writes ``benchmarks/results/tune_storage.csv``.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import optuna

from benchmarks.common import write_csv
from tests.postgres import postgres_server
from zoo.search.storage import open_storage
from zoo.search.tune import TuneSpec, tune

N_TRIVIAL = 50
N_CARTPOLE = 6


def trivial(trial: optuna.Trial) -> float:
    total = sum(trial.suggest_float(f"x{i}", 0.0, 1.0) for i in range(12))
    for step in range(5):
        trial.report(total / (step + 1), step)
    trial.set_user_attr("config", {"n": 1})
    trial.set_user_attr("worker", "bench")
    return total


def overhead_ms(storage) -> float:
    study = optuna.create_study(storage=storage, sampler=optuna.samplers.RandomSampler(seed=0))
    start = time.perf_counter()
    study.optimize(trivial, n_trials=N_TRIVIAL)
    memory = optuna.create_study(sampler=optuna.samplers.RandomSampler(seed=0))
    base = time.perf_counter()
    memory.optimize(trivial, n_trials=N_TRIVIAL)
    in_memory = time.perf_counter() - base
    return ((base - start) - in_memory) / N_TRIVIAL * 1000


def trials_per_hour(url: str | None, tmp: Path, name: str) -> float:
    spec = TuneSpec(task="cartpole", algo="ppo", trials=N_CARTPOLE, steps=2048, evaluations=2)
    start = time.perf_counter()
    tune(spec, tmp, name, url, seed=0)
    return N_CARTPOLE / (time.perf_counter() - start) * 3600


def main() -> None:
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    rows = []
    with tempfile.TemporaryDirectory() as d, postgres_server() as pg:
        tmp = Path(d)
        storages = {"journal": None, "sqlite": f"sqlite:///{tmp / 'bench.db'}", "postgresql": pg}
        for name, url in storages.items():
            ms = overhead_ms(open_storage(url, tmp / name))
            tph = trials_per_hour(url, tmp, f"tph-{name}") if name != "sqlite" else ""
            rows.append({"storage": name, "overhead_ms_per_trial": round(ms, 1),
                         "cartpole_trials_per_hour": round(tph) if tph else ""})
            print(rows[-1], flush=True)
    write_csv("tune_storage.csv", rows)


if __name__ == "__main__":
    main()
