"""Off-policy gradient updates per second: SB3's default SAC against the levers this suite can pull,
at the same network (256x256) and batch size (256) and one update per env step.

For each env (HalfCheetah-v5 with ``MlpPolicy``; FetchReach-v4 with ``MultiInputPolicy`` and HER)
it trains ``--steps`` env steps after ``learning_starts`` and counts SAC's updates per second of
wall-clock time, in one process per variant so thread settings do not leak:

- ``sb3-default``: ``SAC(policy, env)``, torch's default thread count;
- ``threads-1`` / ``threads-2``: the same with ``torch.set_num_threads``;
- ``chunked-64``: ``train_freq=64, gradient_steps=64`` (same update-to-data ratio, fewer calls);
- ``sbx``: SBX 0.28's JAX SAC (the suite's ``backend: sbx``), the same 256x256 network;
- ``sbx-xla-1-thread``: the same with XLA's CPU thread pool limited to one thread;
- ``sbx-chunked-64``: SBX with ``train_freq=64, gradient_steps=64`` (its updates run in one
  compiled loop).

Each row also says how close it runs to this CPU's limit (``benchmarks/roofline.py``): the GFLOP of
one update as the framework counts it, the GFLOP/s achieved (updates/s times that), and its fraction
of two measured ceilings: the best float32 matmul of any backend on the machine (``of_peak``), and
the same backend's matmul at SAC's layer shape, a batch of 256 through 256x256 (``of_layer``).

Writes ``benchmarks/results/update_rate.csv`` and ``matmul_peak.csv``.
``python -m benchmarks.update_rate``; ``--peak-only`` measures the matmuls alone.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

from benchmarks.common import significant, write_csv
from benchmarks.roofline import SHAPES, matmul_gflops, update_flops
from zoo.campaign.worker import XLA_ONE_THREAD

ENVS = {"half-cheetah": "HalfCheetah-v5", "fetch-reach": "FetchReach-v4"}
VARIANTS = ("sb3-default", "threads-1", "threads-2", "chunked-64", "sbx", "sbx-xla-1-thread", "sbx-chunked-64")
LEARNING_STARTS = 256
ROOT = Path(__file__).resolve().parent.parent
# the matmul ceilings, one child process each (XLA reads its flags at import): name -> (backend, env)
PEAKS = {"torch-1-thread": ("torch", {"ZOO_TORCH_THREADS": "1"}), "torch-2-threads": ("torch", {"ZOO_TORCH_THREADS": "2"}),
         "jax": ("jax", {}), "jax-xla-1-thread": ("jax", {"XLA_FLAGS": XLA_ONE_THREAD})}
PEAK_OF = {"sb3-default": "torch-2-threads", "threads-1": "torch-1-thread", "threads-2": "torch-2-threads",
           "chunked-64": "torch-2-threads", "sbx": "jax", "sbx-xla-1-thread": "jax-xla-1-thread",
           "sbx-chunked-64": "jax"}


def measure(env_name: str, variant: str, steps: int) -> dict:
    """In this process: build the variant's SAC, fill ``learning_starts``, time ``steps`` more."""
    import gymnasium as gym
    import torch

    if env_name.startswith("Fetch"):
        import gymnasium_robotics

        gym.register_envs(gymnasium_robotics)
    env = gym.make(env_name)
    goal = isinstance(env.observation_space, gym.spaces.Dict)
    kwargs: dict = {"learning_starts": LEARNING_STARTS, "batch_size": 256, "seed": 0, "verbose": 0}
    if variant.startswith("sbx"):
        from sbx import SAC
        from stable_baselines3 import HerReplayBuffer
    else:
        from stable_baselines3 import SAC, HerReplayBuffer
    kwargs["policy_kwargs"] = {"net_arch": [256, 256]}
    if variant.startswith("threads-"):
        torch.set_num_threads(int(variant.split("-")[1]))
    if variant.endswith("chunked-64"):
        kwargs.update(train_freq=64, gradient_steps=64)
    if goal:
        kwargs["replay_buffer_class"] = HerReplayBuffer
    model = SAC("MultiInputPolicy" if goal else "MlpPolicy", env, **kwargs)
    model.learn(LEARNING_STARTS + 64)  # warm-up: buffer filled, first updates (JIT compile for SBX)
    before = model._n_updates if hasattr(model, "_n_updates") else model.num_timesteps
    start = time.perf_counter()
    model.learn(steps, reset_num_timesteps=False)
    wall = time.perf_counter() - start
    after = model._n_updates if hasattr(model, "_n_updates") else model.num_timesteps
    gflop = update_flops(model, 256) / 1e9
    return {"env": env_name, "variant": variant, "env_steps": steps, "updates": after - before,
            "wall_s": round(wall, 2), "updates_per_s": significant((after - before) / wall),
            "env_steps_per_s": significant(steps / wall),
            "threads": os.environ.get("XLA_FLAGS", "xla default") if variant.startswith("sbx")
            else f"torch {torch.get_num_threads()}",
            "net_arch": "256x256", "batch_size": 256, "gflop_per_update": significant(gflop, 4),
            "gflops": significant(gflop * (after - before) / wall)}


def peak(name: str, seconds: float) -> list[dict]:
    """In this process: the matmul GFLOP/s of every shape for one of ``PEAKS``."""
    backend, _ = PEAKS[name]
    if backend == "torch":
        import torch

        torch.set_num_threads(int(os.environ["ZOO_TORCH_THREADS"]))
    return [{"setting": name, "shape": "x".join(map(str, shape)), "gflops": significant(matmul_gflops(backend, shape, seconds))}
            for shape in SHAPES]


def child(args: list[str], extra_env: dict) -> dict | list:
    """Run this module with ``args`` in a fresh process; its last stdout line is JSON."""
    out = subprocess.run([sys.executable, "-m", "benchmarks.update_rate", *args], cwd=ROOT,
                         env={**os.environ, **extra_env}, capture_output=True, text=True, check=False)
    if out.returncode != 0:
        raise SystemExit(f"{' '.join(args)} failed: {(out.stderr.strip().splitlines() or ['no output'])[-1]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2_000, help="timed env steps per variant (default 2000)")
    parser.add_argument("--envs", nargs="*", default=list(ENVS), choices=list(ENVS))
    parser.add_argument("--variants", nargs="*", default=list(VARIANTS), choices=list(VARIANTS))
    parser.add_argument("--peak-only", action="store_true", help="measure the matmul ceilings only")
    parser.add_argument("--peak-seconds", type=float, default=1.0, help="timing per matmul shape (default 1 s)")
    parser.add_argument("--peaks", nargs="*", default=list(PEAKS), choices=list(PEAKS),
                        help="the matmul ceilings to measure (default all; of_peak is the best of those measured)")
    parser.add_argument("--one", nargs=2, metavar=("ENV", "VARIANT"), help=argparse.SUPPRESS)
    parser.add_argument("--peak-one", choices=list(PEAKS), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one or args.peak_one:  # a child process: print its JSON
        print(json.dumps(measure(args.one[0], args.one[1], args.steps) if args.one else peak(args.peak_one, args.peak_seconds)))
        return
    unmeasured = sorted({PEAK_OF[v] for v in args.variants} - set(args.peaks)) if not args.peak_only else []
    if unmeasured:
        parser.error(f"--peaks must include {', '.join(unmeasured)}, the ceiling of a variant measured")
    peaks = [row for name in args.peaks
             for row in child(["--peak-one", name, "--peak-seconds", str(args.peak_seconds)], PEAKS[name][1])]
    for row in peaks:
        print(row, flush=True)
    write_csv("matmul_peak.csv", peaks)
    if args.peak_only:
        return
    ceiling = max(row["gflops"] for row in peaks)
    rows = []
    for name in args.envs:
        for variant in args.variants:
            extra = {"XLA_FLAGS": XLA_ONE_THREAD} if variant == "sbx-xla-1-thread" else {}
            row = child(["--one", ENVS[name], variant, "--steps", str(args.steps)], extra)
            layer = next(p["gflops"] for p in peaks if p["setting"] == PEAK_OF[variant] and p["shape"] == "256x256x256")
            rows.append({"task": name, **row, "of_peak": significant(row["gflops"] / ceiling, 2),
                         "of_layer": significant(row["gflops"] / layer, 2)})
            print(rows[-1], flush=True)
    for row in rows:  # each variant against SB3's default on the same env
        base = next(r for r in rows if r["task"] == row["task"] and r["variant"] == "sb3-default")
        row["vs_sb3_default"] = significant(row["updates_per_s"] / base["updates_per_s"], 2)
    write_csv("update_rate.csv", rows)


if __name__ == "__main__":
    main()
