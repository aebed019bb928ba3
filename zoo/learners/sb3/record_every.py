"""The ``record_every`` callback: during training, one evaluation episode recorded to Rerun every N
steps, by a worker process (``python -m zoo.see.record_worker``), so training pays only for a snapshot."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

from stable_baselines3.common.callbacks import BaseCallback

from zoo.core.lifetime import die_with
from zoo.runs import weights


class RecordEvery(BaseCallback):
    """Every ``every`` steps, record one deterministic evaluation episode to
    ``rollouts/train-step-<N>.rrd``, tagged with its training step, to watch a policy improve.

    Rendering and logging an episode costs milliseconds per step, far more than a training step
    of a small policy, so the episode is recorded by a separate process from a snapshot of the
    model: training pays only for the snapshot. Recordings fall strictly before the end of
    training, where nothing would be left to overlap them with; ``zoo record RUN`` records the
    final policy.
    """

    def __init__(self, run: Path, every: int, seed: int) -> None:
        super().__init__()
        self.run, self.every, self.seed = run, every, seed
        self.last = 0
        self.seconds = 0.0
        self.workers: list[tuple[subprocess.Popen, Path]] = []

    def _on_step(self) -> bool:
        if self.num_timesteps - self.last >= self.every and self.num_timesteps < self.model._total_timesteps:
            self.last = self.num_timesteps
            self.record()
        return True

    def record(self) -> None:
        start = time.monotonic()
        folder = self.run / "rollouts"
        folder.mkdir(exist_ok=True)
        step = self.num_timesteps
        snapshot = folder / f".snapshot-{step}.zip"
        weights.save_model(self.model, snapshot)
        cmd = [sys.executable, "-m", "zoo.see.record_worker", str(self.run), str(snapshot),
               str(folder / f"train-step-{step}.rrd"), str(step), str(self.seed + step)]
        venv = self.model.get_vec_normalize_env()
        if venv is not None:  # the recording normalises with the statistics of this moment
            weights.save_stats(venv, snapshot.with_suffix(".npz"))
            cmd.append(str(snapshot.with_suffix(".npz")))
        log = (folder / f".record-{step}.log").open("w")
        parent = os.getpid()  # a worker ends with training, however it ends (zoo.core.lifetime)
        self.workers.append((subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
                                              preexec_fn=lambda: die_with(parent)), folder / log.name))
        log.close()
        self.seconds += time.monotonic() - start

    def _on_training_end(self) -> None:
        self.wait()

    def wait(self) -> None:
        """Wait for every recording process; a failed one is reported, never fatal to training."""
        start = time.monotonic()
        for proc, log in self.workers:
            if proc.wait() != 0:
                tail = log.read_text().strip().splitlines()[-1:] if log.exists() else []
                print(f"warning: recording {log.name} failed: {' '.join(tail)}", file=sys.stderr)
            else:
                log.unlink(missing_ok=True)
        self.workers.clear()
        self.seconds += time.monotonic() - start
