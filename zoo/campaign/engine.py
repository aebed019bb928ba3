"""``zoo campaign run`` and ``status``: a campaign's cells as Ray tasks, and where they stand.

Ray (the distributed engine of Ray Tune and RLlib; it runs on one machine, Slurm, Kubernetes and
cloud clusters with one API) places each cell on a node with the CPUs (and GPUs) it asks for and,
when a node or a worker process dies, runs it again elsewhere (``retries``); the cell then resumes
from its newest checkpoint, read from the shared ``runs_dir`` (``zoo.campaign.worker``). With no
``--address`` the campaign starts a Ray cluster of its own on this machine, one cell per core, and
stops it at the end. A restarted campaign skips the cells that are done and resumes the others.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from zoo.campaign import cells
from zoo.campaign.plan import Campaign, Cell, checkout
from zoo.config.loading import read_yaml
from zoo.core.bounds import usable_cpus
from zoo.core.errors import ZooError
from zoo.runs import layout

STOP_WAIT_S = 300  # Ctrl-C: how long the cells get to save their checkpoints
LOCAL_OBJECT_STORE = 128 * 2**20  # cells pass a few paths and a dict: Ray's default would reserve 30 % of memory


class _Stop:
    """The driver's SIGTERM handler (Slurm's time limit, ``scancel``, a Kubernetes pod's end, ``kill``):
    the same stop as Ctrl-C, remembered so the exit status says which. Ray's own handler would exit
    at once, through ``ray.shutdown()``, killing the cells without their checkpoints and a follow-up
    halfway, without a word. One per ``run``, so nothing outlives the campaign that set it."""

    def __init__(self) -> None:
        self.terminated = False

    def __call__(self, signum: int, frame: object) -> None:
        self.terminated = True
        raise KeyboardInterrupt  # Ray's wait re-raises what a handler raises as this anyway

    @property
    def why(self) -> str:
        return "terminated (SIGTERM)" if self.terminated else "interrupted"

    @property
    def status(self) -> int:
        return 143 if self.terminated else 130


def _driver_file(campaign: Campaign) -> Path:
    return campaign.runs_dir / f".driver-{campaign.path.stem}.yml"


def run(campaign: Campaign, address: str | None = None, quiet: bool = False) -> int:
    """Run every cell not done yet, and the follow-ups a stop cut short; 0 when all are done, 1 when
    any failed or was stopped, 130 when interrupted (143: by SIGTERM)."""
    campaign.runs_dir.mkdir(parents=True, exist_ok=True)
    before = [cells.standing(cell, campaign.runs_dir) for cell in campaign.cells]
    todo = [s.cell for s in before if s.state != "done"]
    busy = [s.cell.label for s in before if s.state == "running"]
    if busy:
        raise ZooError(f"{', '.join(busy)} {'is' if len(busy) == 1 else 'are'} training now (another campaign "
                       f"or zoo train holds the run folder): stop it, or wait for it, then run the campaign again")
    say = (lambda line: None) if quiet else (lambda line: print(line, flush=True))
    owed = [s for s in before if s.state == "done" and cells.follow_ups_owed(s.cell, campaign.runs_dir)]
    say(f"{campaign.path.name}: {len(campaign.cells)} cells, {len(campaign.cells) - len(todo)} done, "
        f"{len(todo)} to run" + (f", {len(owed)} with follow-ups to finish" if owed else ""))
    stop = _Stop()
    previous = signal.signal(signal.SIGTERM, stop)
    try:
        failed = sum(not _follow_up(s.cell, s.run, campaign.runs_dir, say) for s in owed if s.run is not None)
        return _run_cells(campaign, todo, address, say, failed, stop) if todo else int(failed > 0)
    except KeyboardInterrupt:  # during a follow-up: it runs again with the campaign
        print(f"{stop.why}: the follow-up cut short runs again when the campaign runs again", file=sys.stderr,
              flush=True)
        return stop.status
    finally:
        signal.signal(signal.SIGTERM, previous)


def _run_cells(campaign: Campaign, todo: list[Cell], address: str | None, say: Callable[[str], None],
               failed: int, stop: _Stop) -> int:
    import ray

    for cell in todo:  # a stop asked of an earlier run of the campaign
        (cell.root(campaign.runs_dir) / cells.STOP).unlink(missing_ok=True)
    local = address is None
    cpus = usable_cpus()
    # "local": a new cluster of the campaign's own, never one found running (ray_current_cluster)
    # worker_niceness: Ray starts its workers at nice 15, where a cell gets a few percent of a core
    # beside any other busy process (measured: a tabular cell's start-up 11.6 s instead of 1.3 s)
    context = ray.init(address=address or "local", num_cpus=cpus if local else None, log_to_driver=False,
                       configure_logging=False, object_store_memory=LOCAL_OBJECT_STORE if local else None,
                       _system_config={"worker_niceness": 0} if local else None)
    signal.signal(signal.SIGTERM, stop)  # in place of the handler ray.init set
    dashboard = getattr(context, "dashboard_url", None) or None
    layout.write_yaml(_driver_file(campaign), {
        "host": socket.gethostname(), "pid": os.getpid(), "started": time.strftime("%Y-%m-%d %H:%M:%S"),
        "ray": address or "local (started by the campaign)",
        "dashboard": f"http://{dashboard}" if dashboard and "://" not in dashboard else dashboard})
    from zoo.campaign.worker import run_cell

    task = ray.remote(num_cpus=campaign.cpus_per_run, num_gpus=campaign.gpus_per_run,
                      max_retries=campaign.retries, retry_exceptions=False)(run_cell)
    pending = {task.options(name=cell.label).remote(cell, campaign.runs_dir, campaign.cpus_per_run): cell
               for cell in todo}
    stopped = 0
    try:
        while pending:
            finished, _ = ray.wait(list(pending), num_returns=1)
            for ref in finished:
                cell = pending.pop(ref)
                try:
                    outcome: dict[str, Any] = ray.get(ref)
                except ray.exceptions.RayError as exc:  # its retries spent: node after node lost
                    outcome = {"state": "failed", "note": str(exc).strip().splitlines()[0]}
                    (cell.root(campaign.runs_dir) / cells.FAILED).write_text(f"{outcome['note']}\n")
                failed += outcome["state"] == "failed"
                stopped += outcome["state"] not in ("done", "failed")
                say(f"{cell.label}: {outcome['state']}"
                    f"{' (' + str(outcome['note']) + ')' if outcome.get('note') else ''}"
                    f"{', ' + str(outcome['run']) if outcome.get('run') not in (None, 'None') else ''}")
                if outcome["state"] == "done" and outcome.get("note") != "already done":
                    failed += not _follow_up(cell, Path(str(outcome["run"])), campaign.runs_dir, say)
    except KeyboardInterrupt:
        print(f"{stop.why}: stopping the running cells at their next step, with a checkpoint "
              "(run the campaign again to resume them)", file=sys.stderr, flush=True)
        for cell in pending.values():  # each cell's worker passes it on to its training (worker._follow)
            root = cell.root(campaign.runs_dir)
            root.mkdir(parents=True, exist_ok=True)
            (root / cells.STOP).touch()
        for ref in pending:  # the cells not started yet end at once; a running one stops with a checkpoint
            ray.cancel(ref)
        ray.wait(list(pending), num_returns=len(pending), timeout=STOP_WAIT_S)
        return stop.status
    finally:
        ray.shutdown()
        _driver_file(campaign).unlink(missing_ok=True)
    say(f"{campaign.path.name}: {len(campaign.cells) - failed - stopped} of {len(campaign.cells)} cells done"
        + (f", {failed} failed (zoo campaign status {campaign.path})" if failed else "")
        + (f", {stopped} stopped (run the campaign again to resume)" if stopped else ""))
    return 1 if failed or stopped else 0


def _follow_up(cell: Cell, run: Path, runs_dir: Path, say: Callable[[str], None]) -> bool:
    """The cell's ``record`` and ``ship`` commands, in the source checkout, their output in its
    train.log; False (the cell counts as failed) when one fails. Those not yet done are named in
    the cell's folder first (``cells.OWED``), so a follow-up that a stop or a failure cut short
    runs again with the campaign, and one that finished does not (``--add`` twice would fail)."""
    root = checkout()
    commands = cell.follow_ups(run)
    if (owed := cells.follow_ups_owed(cell, runs_dir)) is not None:
        commands = [command for command in commands if command[0] in owed]
    if not commands:
        return True
    names = [command[0] for command in commands]
    cells.owe(cell, runs_dir, names)
    for ran, command in enumerate(commands, start=1):
        with (cell.root(runs_dir) / cells.LOG).open("a") as log:
            log.write(f"# python -m {' '.join(command)}\n")
            log.flush()
            done = subprocess.run([sys.executable, "-m", *command], cwd=root, stdout=log, stderr=subprocess.PIPE,
                                  text=True)
            log.write(done.stderr)
        last = (done.stderr.strip().splitlines() or [f"exit status {done.returncode}"])[-1]
        if done.returncode != 0:
            (cell.root(runs_dir) / cells.FAILED).write_text(f"{command[0]}: {last}\n")
            say(f"{cell.label}: {command[0]} failed ({last})")
            return False
        cells.owe(cell, runs_dir, names[ran:])  # those after this one
        say(f"{cell.label}: {command[0]} done")
    (cell.root(runs_dir) / cells.FAILED).unlink(missing_ok=True)
    return True


def driver(campaign: Campaign) -> dict[str, Any] | None:
    """The campaign's running driver (its host, pid, Ray address, dashboard), or None."""
    path = _driver_file(campaign)
    if not path.is_file():
        return None
    info = read_yaml(path)
    if not isinstance(info, dict):
        return None
    if info.get("host") == socket.gethostname():
        try:
            os.kill(int(info.get("pid", 0)), 0)
        except (OSError, ValueError):
            return None
    return info


def status(campaign: Campaign) -> int:
    """A table of the cells (rich): state, steps, the latest evaluation, ETA; the driver where one runs."""
    from rich.console import Console
    from rich.table import Table

    table = Table(title=f"{campaign.path.name}: {campaign.runs_dir}", title_justify="left")
    for column in ("cell", "state", "steps", "latest", "ETA", "run (in the cell's folder) or note"):
        table.add_column(column, justify="right" if column in ("steps", "ETA") else "left")
    counts: dict[str, int] = {}
    for cell in campaign.cells:
        s = cells.standing(cell, campaign.runs_dir)
        counts[s.state] = counts.get(s.state, 0) + 1
        steps = f"{s.steps:,d}" + (f" / {s.planned:,d}" if s.planned else "") if s.run else ""
        eta = "" if s.eta_s is None or s.state == "done" else f"{s.eta_s / 60:.0f} min"
        where = s.note if s.state == "failed" else "; ".join(filter(None, [s.run.name if s.run else "", s.note]))
        table.add_row(cell.label, s.state, steps, s.latest, eta, where)
    console = Console(width=max(Console().width, 120))
    console.print(table)
    print(", ".join(f"{n} {state}" for state, n in sorted(counts.items())))
    info = driver(campaign)
    if info:
        print(f"running: driver pid {info.get('pid')} on {info.get('host')}, Ray {info.get('ray')}"
              + (f", dashboard {info['dashboard']}" if info.get("dashboard") else ""))
    return 0
