"""One cell of a campaign, run where Ray placed it: the cell's ``zoo train`` as a child process,
pinned to cores of its own, resumed from its newest checkpoint when an earlier attempt got that far.

The child dies with the worker (``zoo.core.lifetime.die_with``: a worker Ray kills, or one whose
node goes, takes its training with it, which stops at its next step with a checkpoint where it still
can), and the campaign's Ctrl-C (a stop file the driver writes in the cell's folder) reaches it as
SIGINT, the same stop. Nothing here trusts the worker's memory: what the cell has done is read from
its folder each attempt.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import TextIO

from filelock import FileLock, Timeout

from zoo.campaign import cells
from zoo.campaign.plan import Cell
from zoo.core.lifetime import die_with
from zoo.runs import lock

# per machine: one lock file per core (ZOO_CAMPAIGN_CORES_DIR moves them: the test suite's cells use a
# folder of their own, so a campaign training on the machine does not hold them up)
CORES_DIR = Path(os.environ.get("ZOO_CAMPAIGN_CORES_DIR") or Path(tempfile.gettempdir()) / "zoo-campaign-cores")
XLA_ONE_THREAD = "--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1"  # JAX on one core
WAIT_FOR_LOCK_S = 300  # a killed attempt's training may still be saving its checkpoint
POLL_S = 1.0  # how often a worker looks for the campaign's stop


@contextlib.contextmanager
def cores(count: int, log: TextIO | None = None) -> Iterator[set[int]]:
    """``count`` cores of this machine that no other cell on it holds (file locks, released by the
    OS if this process dies), waiting for them if need be (said once in ``log``): cells of two
    campaigns on one machine take turns; all of the cores (each locked) where there are fewer."""
    allowed = sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else []
    if not allowed:
        yield set()
        return
    count = min(count, len(allowed))
    CORES_DIR.mkdir(exist_ok=True)
    while True:
        held: list[tuple[int, FileLock]] = []
        for core in allowed:
            core_lock = FileLock(CORES_DIR / f"core-{core}.lock")
            try:
                core_lock.acquire(timeout=0)
            except Timeout:
                continue
            held.append((core, core_lock))
            if len(held) == count:
                break
        if len(held) == count:
            try:
                yield {core for core, _ in held}
            finally:
                for _, core_lock in held:
                    core_lock.release()
            return
        for _, core_lock in held:
            core_lock.release()
        if log is not None:
            log.write(f"# waiting for {count} free core(s): other cells on this machine hold them\n")
            log.flush()
            log = None
        time.sleep(1.0)


def _arguments(cell: Cell, runs_dir: Path) -> list[str]:
    """``zoo train`` for a new cell, ``--resume`` for one with a checkpoint; a run folder that died
    before its first checkpoint is moved to ``abandoned/`` (kept, not resumed) and the cell starts anew."""
    run = cells.run_folder(cell, runs_dir)
    if run is None:
        return cell.train_args(runs_dir)
    deadline = time.monotonic() + WAIT_FOR_LOCK_S
    while lock.held(run) and time.monotonic() < deadline:
        time.sleep(2.0)
    from zoo.runs import checkpoint  # imports torch: only here, in the worker

    if checkpoint.latest(run) is not None:
        return ["train", "--resume", str(run), "--quiet"]
    aside = cell.root(runs_dir) / cells.ABANDONED
    aside.mkdir(exist_ok=True)
    shutil.move(str(run), str(aside / run.name))
    return cell.train_args(runs_dir)


def spawn(command: list[str], log: TextIO, env: dict[str, str], pinned: set[int], parent: int) -> subprocess.Popen:
    """``command`` as the cell's child: on the ``pinned`` cores, dying with ``parent``, with SIGINT
    and SIGTERM unblocked (a child inherits the signal mask of the thread that forks it, and Ray's
    worker threads block SIGINT, which would leave a cancel's SIGINT pending for ever)."""
    def start() -> None:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT, signal.SIGTERM})
        die_with(parent)
        if pinned and hasattr(os, "sched_setaffinity"):
            os.sched_setaffinity(0, pinned)

    return subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, text=True, env=env, preexec_fn=start)


def _follow(proc: subprocess.Popen, stop: Path) -> None:
    """Wait for the cell's child; when the campaign asks its cells to stop (``stop``, a file the
    driver writes in the shared folder: a Ray cancel does not reach a worker waiting on a child),
    pass it on as SIGINT, the stop at the next step with a checkpoint."""
    asked = False
    while proc.poll() is None:
        if not asked and stop.exists():
            proc.send_signal(signal.SIGINT)
            asked = True
        with contextlib.suppress(subprocess.TimeoutExpired):
            proc.wait(timeout=POLL_S)


def run_cell(cell: Cell, runs_dir: Path, cpus: int) -> dict[str, object]:
    """Run ``cell`` to its end (or its next stop); what became of it, as ``cells.standing`` reads it."""
    root = cell.root(runs_dir)
    root.mkdir(parents=True, exist_ok=True)
    (root / cells.FAILED).unlink(missing_ok=True)
    before = cells.standing(cell, runs_dir)
    if before.state == "done":
        return {"state": "done", "run": str(before.run), "note": "already done"}
    if (root / cells.STOP).exists():  # the campaign was stopped before this cell began
        return {"state": before.state, "run": str(before.run), "note": "not started: the campaign stopped"}
    args = _arguments(cell, runs_dir)
    env = {**os.environ, "OMP_NUM_THREADS": str(cpus), "MKL_NUM_THREADS": str(cpus)}
    if cpus == 1 and "XLA_FLAGS" not in env:  # flags of the user's own are kept
        env["XLA_FLAGS"] = XLA_ONE_THREAD
    parent = os.getpid()
    with (root / cells.LOG).open("a") as log, cores(cpus, log) as pinned:
        log.write(f"# {time.strftime('%Y-%m-%d %H:%M:%S')} on {os.uname().nodename}, cores "
                  f"{sorted(pinned) or 'all'}: zoo {' '.join(args)}\n")
        if os.nice(0) > 0:  # a `ray start` node left at Ray's default worker niceness (15)
            log.write(f"# warning: this worker runs at nice {os.nice(0)}: beside other busy processes the run gets "
                      f"a small share of its cores; start the node with RAY_worker_niceness=0 ray start ...\n")
        log.flush()
        start = log.tell()
        proc = spawn([sys.executable, "-m", "zoo.cli", *args], log, env, pinned, parent)
        try:
            _follow(proc, root / cells.STOP)
        except KeyboardInterrupt:  # a Ray cancel that reached this thread: the same stop
            proc.send_signal(signal.SIGINT)
            proc.wait()
            raise
    after = cells.standing(cell, runs_dir)
    if after.state == "done" and after.run is not None and (names := [c[0] for c in cell.follow_ups(after.run)]):
        cells.owe(cell, runs_dir, names)  # here, before the driver hears of it: a driver lost now owes them still
    if proc.returncode not in (0, 130):
        with (root / cells.LOG).open() as log:
            log.seek(start)
            output = log.read().splitlines()
        errors = [line for line in output if "error" in line] or [line for line in output if line.strip()][-1:]
        note = errors[-1] if errors else f"exit status {proc.returncode}"
        (root / cells.FAILED).write_text(f"{note}\n")
        return {"state": "failed", "run": str(after.run), "note": note}
    return {"state": after.state, "run": str(after.run), "note": after.latest}
