"""The zoo's scoreboard: every robot task's validation records scored against a reference, and
aggregated per task family and over all of them with the interquartile mean (IQM) and a 95 %
stratified-bootstrap confidence interval over seeds, the statistics of rliable (Agarwal et al.
2021, "Deep RL at the edge of the statistical precipice").

A seed's score: on a task with a success signal, its fresh success rate; on the others its fresh
return normalised as ``(return - floor) / (reference - floor)``, so 1.0 is the reference of
``published.yml``'s ``scoreboard`` block (a published result at the record's budget, or the task's
maximum). The grid worlds of the course notes are left out: tabular, and solved exactly.

The resampling is written here rather than taken from rliable: rliable's interval estimates take a
runs x tasks matrix, the same number of runs for every task, and the records hold 1 to 4 seeds;
the trimmed mean is scipy's. Each bootstrap sample draws every config's seeds again from its own
(with replacement, as many as it has), pools them and takes the IQM; the interval is the 2.5th to
97.5th percentile of 2,000 such samples (a fixed generator seed, so the page is reproducible).

    python -m benchmarks.scoreboard            # print the table
    python -m benchmarks.scoreboard --write    # replace it in docs/results.md
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml
from scipy.stats import trim_mean

import tasks
from benchmarks.common import marked_block, write_marked_block
from benchmarks.learn import RECORDS, ROOT

PUBLISHED = Path(__file__).resolve().parent / "published.yml"
RESULTS_PAGE = ROOT / "docs" / "results.md"
START, END = "<!-- scoreboard -->", "<!-- /scoreboard -->"
SAMPLES, LEFT_OUT = 2000, ("grid",)


@dataclass(frozen=True)
class Scored:
    name: str  # <task>.<algo>
    family: str
    scores: tuple[float, ...]  # one per seed
    what: str  # what 1.0 is


def iqm(scores: np.ndarray) -> float:
    """The mean of the middle half (scipy's trimmed mean, a quarter cut from each end)."""
    return float(trim_mean(scores, 0.25))


def interval(groups: list[tuple[float, ...]], samples: int = SAMPLES, seed: int = 0) -> tuple[float, float]:
    """95 % stratified-bootstrap interval of the pooled IQM: each group's seeds drawn again from its own."""
    rng = np.random.default_rng(seed)
    arrays = [np.asarray(g, dtype=float) for g in groups]
    draws = [iqm(np.concatenate([a[rng.integers(0, len(a), len(a))] for a in arrays])) for _ in range(samples)]
    low, high = np.percentile(draws, [2.5, 97.5])
    return float(low), float(high)


def scored(records_dir: Path = RECORDS, published: Path = PUBLISHED) -> list[Scored]:
    references = yaml.safe_load(published.read_text()).get("scoreboard") or {}
    out = []
    for path in sorted(records_dir.glob("*.yml")):
        record = yaml.safe_load(path.read_text())
        task = tasks.get(record["task"])
        if task.family in LEFT_OUT:
            continue
        name = f"{record['task']}.{record['algo']}"
        fresh = record["fresh_evaluation"]
        if task.success:
            scores, what = fresh["success_rate"]["per_seed"], "success rate"
        else:
            ref = references.get(name)
            if ref is None:
                raise SystemExit(f"scoreboard: error: {name} has no scoreboard reference in {published.name}")
            floor = float(ref.get("floor", 0.0))
            scores = [(r - floor) / (float(ref["reference"]) - floor) for r in fresh["return"]["per_seed"]]
            what = ref["what"]
        out.append(Scored(name, task.family, tuple(float(s) for s in scores), what))
    return out


def table(entries: list[Scored] | None = None) -> str:
    entries = scored() if entries is None else entries
    families = sorted({e.family for e in entries})
    rows = ["| family | configs | seeds | IQM | 95 % CI | mean |", "|---|---:|---:|---:|---|---:|"]
    for family in [*families, "all"]:
        group = [e for e in entries if family in ("all", e.family)]
        pooled = np.concatenate([np.asarray(e.scores) for e in group])
        low, high = interval([e.scores for e in group])
        label = "**all**" if family == "all" else family
        spread = "none: one seed a config" if all(len(e.scores) == 1 for e in group) else f"{low:.2f} – {high:.2f}"
        rows.append(f"| {label} | {len(group)} | {len(pooled)} | {iqm(pooled):.2f} | {spread} | {pooled.mean():.2f} |")
    rows += ["", "| config | family | score per seed | 1.0 is |", "|---|---|---|---|"]
    rows += [f"| {e.name} | {e.family} | {', '.join(f'{s:.2f}' for s in e.scores)} | {e.what} |" for e in entries]
    return "\n".join(rows)


def current(text: str) -> str | None:
    return marked_block(text, (START, END))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help="replace the scoreboard in docs/results.md")
    args = parser.parse_args()
    new = table()
    if not args.write:
        print(new)
        return
    write_marked_block(RESULTS_PAGE, new, (START, END), "scoreboard")


if __name__ == "__main__":
    main()
