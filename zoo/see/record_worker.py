"""The ``--record-every`` worker: ``python -m zoo.see.record_worker RUN SNAPSHOT OUT TRAIN_STEP SEED [STATS]``.

It records one episode of the snapshot (``zoo.see.record.record_snapshot``), then removes the snapshot
files. It ends with training however training ends (``zoo.core.lifetime``: SIGTERM when it dies), and
it takes that signal before importing anything heavy, so its files are removed then too; what a
kill leaves is removed by the next ``zoo train --resume`` (``zoo.runs.layout.clean_temporaries``).
"""

from __future__ import annotations

import signal
import sys
from pathlib import Path


class _Terminated(SystemExit):
    """SIGTERM: training died (or someone ended this worker): nobody will read the log."""


def _terminate(signum: int, frame: object) -> None:
    # once: the kernel sends the parent-death signal again each time this process is handed to
    # another of training's dying threads, and a second one would cut the clean-up below short
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    raise _Terminated(143)


def main(argv: list[str]) -> None:
    # before anything heavy is imported: unwind on SIGTERM, so that the finally below runs. (Not
    # os.getppid(): when training is killed, its threads exit one by one and the kernel sends the
    # signal as the first goes, before this process is handed to another parent.)
    signal.signal(signal.SIGTERM, _terminate)
    run, snapshot, out = Path(argv[0]), Path(argv[1]), Path(argv[2])
    train_step, seed = int(argv[3]), int(argv[4])
    stats = Path(argv[5]) if len(argv) > 5 else None
    keep_log = True  # for training to report a failure
    try:
        from zoo.see.record import record_snapshot

        record_snapshot(run, snapshot, out, train_step, seed, stats)
        keep_log = False
    except _Terminated:
        keep_log = False
        raise
    finally:
        snapshot.unlink(missing_ok=True)
        if stats is not None:
            stats.unlink(missing_ok=True)
        if not keep_log:
            (out.parent / f".record-{train_step}.log").unlink(missing_ok=True)


if __name__ == "__main__":
    main(sys.argv[1:])
