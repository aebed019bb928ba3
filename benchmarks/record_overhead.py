"""Cost of Rerun recording: periodic recording during training as a share of training wall time
(cartpole and fetch-reach, shipped configs), and the per-step logging cost of ``zoo record``.
Writes ``benchmarks/results/record_overhead.csv``."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from benchmarks.common import write_csv
from zoo.see.record import record_run
from zoo.train import train

CASES = [("cartpole", "ppo", None, 25_000), ("fetch-reach", "sac", None, 5_000)]


def main() -> None:
    rows = []
    for task, algo, steps, every in CASES:
        with tempfile.TemporaryDirectory() as tmp:
            start = time.perf_counter()
            # the full budget both times: a run that stop_when ends early would time less work
            plain = train(task, algo, steps=steps, runs_dir=Path(tmp), quiet=True, overrides=["stop_when=null"])
            plain_wall = time.perf_counter() - start
            start = time.perf_counter()
            recorded = train(task, algo, steps=steps, runs_dir=Path(tmp), quiet=True,
                             overrides=[f"record_every={every}", "stop_when=null"])
            wall = time.perf_counter() - start
            n_files = len(list((recorded.run / "rollouts").glob("*.rrd")))
            rollout = record_run(plain.run, episodes=3)
        rows.append({
            "task": task, "algo": algo, "steps": recorded.steps, "record_every": every,
            "recordings": n_files, "train_wall_s": round(plain_wall, 1),
            "train_wall_with_recording_s": round(wall, 1),
            "recording_s": round(recorded.record_seconds, 2),
            "recording_share_pct": round(100 * recorded.record_seconds / wall, 2),
            "record_steps": rollout.steps,
            "log_ms_per_step": round(1000 * rollout.log_seconds / rollout.steps, 3),
        })
        print(rows[-1], flush=True)
    write_csv("record_overhead.csv", rows)


if __name__ == "__main__":
    main()
