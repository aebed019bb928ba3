"""The results tables, generated from the validation records and ``published.yml``: the full one in
the docs' results page, and README.md's excerpt of a few flagship rows.

``python -m benchmarks.records_table`` prints the full table; ``--write`` replaces both between their
``<!-- records-table -->`` markers (the tests fail when either copy is stale).
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

import yaml

from benchmarks.common import marked_block, write_marked_block
from benchmarks.learn import RECORDS, ROOT
from zoo.config.records import alone_walls

PUBLISHED = Path(__file__).resolve().parent / "published.yml"
README = ROOT / "README.md"
RESULTS_PAGE = ROOT / "docs" / "results.md"
EXCERPT = ("hand-manipulate.tqc", "fetch-pick-place.sac", "humanoid.sac", "adroit-door.sac", "pong.ppo")
START, END = "<!-- records-table -->", "<!-- /records-table -->"


def _number(x: float) -> str:
    return f"{x:,.2f}" if abs(x) < 10 else f"{x:,.0f}"


def _spread(s: dict) -> str:
    if len(s["per_seed"]) == 1:
        return _number(s["mean"])
    if s["min"] == s["max"]:
        return f"{_number(s['mean'])} on every seed"
    return f"{_number(s['mean'])} ({_number(s['min'])} – {_number(s['max'])})"


def _steps(n: int) -> str:
    return f"{n // 1_000_000}M" if n >= 1_000_000 and n % 1_000_000 == 0 else (
        f"{n // 1000}k" if n >= 1000 and n % 1000 == 0 else f"{n:,}")


def _wall(record: dict) -> str:
    """The median wall-clock of the seeds that had the machine to themselves where any did (the
    figure ``zoo train`` quotes), else of every seed."""
    alone = alone_walls(record)
    return (f"{statistics.median(alone):,.0f} s alone" if alone
            else f"{statistics.median(record['wall_s']['per_seed']):,.0f} s")


def rows(records: Path = RECORDS, only: tuple[str, ...] | None = None, short: bool = False) -> list[str]:
    refs = yaml.safe_load(PUBLISHED.read_text())["references"]
    out = []
    paths = sorted(records.glob("*.yml"), key=lambda p: p.stem)
    if only is not None:
        paths = [records / f"{stem}.yml" for stem in only]
    for path in paths:
        r = yaml.safe_load(path.read_text())
        budget = _steps(r["budget_steps"])
        if not r["full_budget"]:
            budget += f" of {_steps(r['config']['n_timesteps'])}"
        if r.get("stopped_when") or r.get("time_limit"):  # stop_when (solved, or its minutes) ended runs early
            trained = r["steps_trained"]
            span = _steps(trained["min"]) + (f"–{_steps(trained['max'])}" if trained["max"] != trained["min"] else "")
            budget += f", solved and stopped at {span}" if r.get("stopped_when") else f", time-limited: {span} trained"
        fresh = r["fresh_evaluation"]
        success = _spread(fresh["success_rate"]) if "success_rate" in fresh else "—"
        ref = refs.get(f"{r['task']}.{r['algo']}") or refs.get(r["task"]) or []
        published = "; ".join(f"{x['value']} ({x['source']})" for x in ref) or "—"
        returns = _spread(fresh["return"]) + (f"; actions sampled: {_spread(fresh['stochastic_return'])}"
                                              if "stochastic_return" in fresh else "")
        if short:  # a time-limited recipe's: what its seeds trained, not the budget they stop short of
            limit = (r["config"].get("stop_when") or {}).get("minutes")
            steps = f"{span} in {limit:g} min" if limit and r.get("time_limit") else _steps(r["budget_steps"])
            out.append(f"| {r['task']} | {r['algo']} | {steps} | {len(r['seeds'])} | "
                       f"{_spread(fresh['return'])} | {success} |")
            continue
        out.append(f"| {r['task']} | {r['algo']} | {budget} | {len(r['seeds'])} | {_wall(r)} | "
                   f"{returns} | {success} | {published} |")
    return out


def table(records: Path = RECORDS) -> str:
    head = ("| task | algorithm | steps | seeds | wall per seed (median; of the seeds timed alone where any were) | fresh return, mean (min – max) "
            "| success | published / reference |\n|---|---|---|---:|---:|---|---|---|")
    return "\n".join([head, *rows(records)])


def excerpt(records: Path = RECORDS) -> str:
    head = "| task | algorithm | steps | seeds | fresh return, mean (min – max) | success |\n|---|---|---|---:|---|---|"
    return "\n".join([head, *rows(records, EXCERPT, short=True)])


def readme_table(text: str) -> str | None:
    return marked_block(text, (START, END))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help="replace the tables in docs/results.md and README.md")
    args = parser.parse_args()
    if not args.write:
        print(table())
        return
    for path, new in ((RESULTS_PAGE, table()), (README, excerpt())):
        write_marked_block(path, new, (START, END), "records_table")


if __name__ == "__main__":
    main()
