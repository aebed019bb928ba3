"""Where each cell of a campaign stands, read from its folder alone (the shared ``runs_dir``), so any
node, a restarted campaign and ``zoo campaign status`` agree without a database:

- ``done``: its run folder's ``status.yml`` says finished (its note names any follow-up, ``record``
  or ``ship``, still owed: a stop or a failure cut it short, and the campaign's next run does it);
- ``running``: a ``zoo train`` holds the run folder's lock (``zoo.runs.lock``) now;
- ``failed``: its last attempt exited with an error (``failed.txt`` in the cell's folder says which);
- ``interrupted``: a run folder that is none of these (killed, stopped, its node lost): it resumes
  from its newest complete checkpoint;
- ``pending``: no run folder yet.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from zoo.campaign.plan import Cell
from zoo.config.loading import read_yaml
from zoo.runs import layout, lock

LOG = "train.log"  # every attempt's command and output, and the follow-ups', appended
FAILED = "failed.txt"
STOP = "stop.requested"  # written by a campaign's driver on Ctrl-C: the cell's training stops with a checkpoint
ABANDONED = "abandoned"  # run folders that died before their first checkpoint, kept, not resumed
OWED = "follow-ups.yml"  # the follow-ups of a finished run not done yet, by name (never commands to run)


@dataclass(frozen=True)
class Standing:
    cell: Cell
    state: str
    run: Path | None
    steps: int
    planned: int | None
    latest: str  # the newest evaluation: "success 0.85" or "return 123.4"
    eta_s: float | None
    note: str = ""


def run_folder(cell: Cell, runs_dir: Path) -> Path | None:
    """The cell's run folder (the newest, should there be more), or None."""
    found = sorted(p for p in (cell.root(runs_dir) / cell.task / cell.algo).glob(f"*-s{cell.seed}")
                   if (p / layout.CONFIG).is_file())
    return found[-1] if found else None


def standing(cell: Cell, runs_dir: Path) -> Standing:
    run = run_folder(cell, runs_dir)
    failed = cell.root(runs_dir) / FAILED
    if run is None:
        if failed.is_file():
            return Standing(cell, "failed", None, 0, None, "", None, _first_line(failed))
        return Standing(cell, "pending", None, 0, None, "", None)
    status = read_yaml(run / layout.STATUS) if (run / layout.STATUS).is_file() else {}
    rows = layout.evaluations(run)
    steps = int(status.get("steps") or (rows[-1]["timesteps"] if rows else 0))
    planned = _planned(run)
    latest = ""
    if rows:
        row = rows[-1]
        latest = (f"success {float(row['success_rate']):.2f}" if row.get("success_rate")
                  else f"return {float(row['mean_return']):.1f}")
    if status.get("status") == "finished":
        owed = follow_ups_owed(cell, runs_dir)
        note = (f"{', '.join(owed)} owed{': ' + _first_line(failed) if failed.is_file() else ''} "
                "(run the campaign again)") if owed else ""
        return Standing(cell, "done", run, steps, planned, latest, 0.0, note)
    if lock.held(run):
        return Standing(cell, "running", run, steps, planned, latest, _eta(rows, planned))
    if failed.is_file():
        return Standing(cell, "failed", run, steps, planned, latest, None, _first_line(failed))
    return Standing(cell, "interrupted", run, steps, planned, latest, None, str(status.get("status") or "killed"))


def follow_ups_owed(cell: Cell, runs_dir: Path) -> list[str] | None:
    """The names (``benchmarks.learn``, ``benchmarks.ship``) of the cell's follow-ups not done yet,
    ``[]`` when all are, None when they never started. Only names the campaign file's own cell asks
    for count: the file picks among the cell's commands, it never says what to run."""
    path = cell.root(runs_dir) / OWED
    if not path.is_file():
        return None
    named = read_yaml(path)
    return [name for name in named if isinstance(name, str)] if isinstance(named, list) else []


def owe(cell: Cell, runs_dir: Path, names: list[str]) -> None:
    layout.write_yaml(cell.root(runs_dir) / OWED, names)


def _planned(run: Path) -> int | None:
    config = read_yaml(run / layout.CONFIG) if (run / layout.CONFIG).is_file() else {}
    hyperparams = config.get("hyperparams") if isinstance(config, dict) else None
    value = (hyperparams or {}).get("n_timesteps") if isinstance(hyperparams, dict) else None
    return int(value) if isinstance(value, int | float) else None


def _eta(rows: list[dict[str, str]], planned: int | None) -> float | None:
    """Seconds to the planned steps at the pace of the evaluations so far (their training clock)."""
    if not rows or planned is None or not rows[-1].get("wall_s"):
        return None
    steps, seconds = int(rows[-1]["timesteps"]), float(rows[-1]["wall_s"])
    return seconds / steps * max(planned - steps, 0) if steps > 0 and seconds > 0 else None


def _first_line(path: Path) -> str:
    text = path.read_text(errors="replace").strip()
    return text.splitlines()[0] if text else "failed"
