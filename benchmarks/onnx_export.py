"""ONNX export cost and inference latency: for each task's shipped config (trained a few steps: the
networks are the shipped ones), the wall seconds of ``zoo export`` (tracing and the parity check on
``--steps`` rollout steps), the file size, and the per-action latency at batch 1, the case of a robot
controller: onnxruntime on the raw observation against the run's own policy (VecNormalize's
``normalize_obs`` plus ``predict``), each the median of ``--calls`` calls after a warm-up. Writes
``benchmarks/results/onnx_export.csv``."""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from benchmarks.common import write_csv

TASKS = {"cartpole": ["--steps", "1024"], "fetch-reach": ["--steps", "1000"],
         "hand-manipulate": ["--steps", "800"]}


def _median_us(call, calls: int) -> float:
    for _ in range(50):
        call()
    times = []
    for _ in range(calls):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1e6


def latency(run: Path, onnx: Path, calls: int) -> tuple[float, float]:
    from stable_baselines3.common.vec_env import VecNormalize

    import tasks
    from zoo.deploy.runtime import OnnxPolicy
    from zoo.learners.sb3.envs import make_vec_env
    from zoo.learners.sb3.evaluate import load_model
    from zoo.runs import layout

    spec = layout.load_run(run)
    env = make_vec_env(tasks.get(spec.task), spec.hyperparams, 0, n_envs=1, training=False,
                       stats=layout.stats_for(spec))
    model = load_model(spec, env, device="cpu")
    obs = env.reset()
    raw = env.get_original_obs() if isinstance(env, VecNormalize) else obs
    norm = env.normalize_obs if isinstance(env, VecNormalize) else (lambda o: o)
    policy = OnnxPolicy(onnx)
    own = _median_us(lambda: model.predict(norm(raw), deterministic=True), calls)
    exported = _median_us(lambda: policy.predict(raw), calls)
    np.testing.assert_allclose(policy.predict(raw)[0], model.predict(norm(raw), deterministic=True)[0],
                               atol=1e-4)
    env.close()
    return own, exported


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--calls", type=int, default=2000)
    parser.add_argument("--steps", type=int, default=2000, help="parity-check steps of zoo export")
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for task, extra in TASKS.items():
            trained = subprocess.run([sys.executable, "-m", "zoo.cli", "train", task, *extra, "--runs-dir", d,
                                      "--quiet"], capture_output=True, text=True, check=True)
            run = Path(trained.stdout.strip().splitlines()[-1])
            start = time.perf_counter()
            subprocess.run([sys.executable, "-m", "zoo.cli", "export", str(run), "--steps", str(args.steps)],
                           capture_output=True, text=True, check=True)
            seconds = time.perf_counter() - start
            own, exported = latency(run, run / "policy.onnx", args.calls)
            backend = (run / "meta.yml").read_text().split("backend:")[1].split()[0]
            rows.append({"task": task, "backend": backend, "export_s": round(seconds, 1),
                         "parity_steps": args.steps, "file_kb": round((run / "policy.onnx").stat().st_size / 1024, 1),
                         "policy_us": round(own, 1), "onnx_us": round(exported, 1),
                         "speedup": round(own / exported, 1)})
            print(rows[-1], flush=True)
    write_csv("onnx_export.csv", rows)


if __name__ == "__main__":
    main()
