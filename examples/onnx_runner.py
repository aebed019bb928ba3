"""Run a policy exported by ``zoo export`` in its task's env with onnxruntime and numpy: no torch,
Stable-Baselines3 or JAX is imported (the tests run this script with them blocked).

    python examples/onnx_runner.py runs/fetch-push/sac/<stamp>-s0/policy.onnx --episodes 5

The env comes from the suite's ``tasks`` package (Gymnasium and MuJoCo only), built with the options
the run trained with (``policy.json``); on a robot, feed the same observation layout from its sensors
instead. Normalisation and action scaling are inside the ONNX file, so the loop is just this.
Atari tasks are the exception: their pixel preprocessing is SB3's, so they need SB3 to simulate.
"""

from __future__ import annotations

import argparse
import json
from collections import deque
from pathlib import Path

import numpy as np
import onnxruntime as ort

import tasks


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("policy", type=Path, help="the .onnx file (its .json must be beside it)")
    parser.add_argument("--episodes", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0, help="seed of the first reset")
    args = parser.parse_args()
    meta = json.loads(args.policy.with_suffix(".json").read_text())
    session = ort.InferenceSession(str(args.policy), providers=["CPUExecutionProvider"])
    inputs = {i["name"]: np.dtype(i["dtype"]) for i in meta["inputs"]}
    env = tasks.get(meta["task"]).make(**meta["env_kwargs"])
    frames: deque = deque(maxlen=meta["frame_stack"] or 1)

    def feeds(obs):
        if isinstance(obs, dict):
            return {k: np.asarray(obs[k], dtype=dtype)[None] for k, dtype in inputs.items()}
        frames.append(obs)
        while len(frames) < frames.maxlen:  # a new episode starts with its first frame repeated
            frames.append(obs)
        stacked = np.concatenate(list(frames), axis=-1) if meta["frame_stack"] else obs
        return {"obs": np.asarray(stacked, dtype=inputs["obs"])[None]}

    returns, successes = [], []
    obs, _ = env.reset(seed=args.seed)
    for _ in range(args.episodes):
        total, done, info = 0.0, False, {}
        frames.clear()
        while not done:
            action = session.run(["action"], feeds(obs))[0][0]
            obs, reward, terminated, truncated, info = env.step(action)
            total += float(reward)
            done = terminated or truncated
        returns.append(total)
        if "is_success" in info:
            successes.append(float(info["is_success"]))
        obs, _ = env.reset()
    line = f"return {np.mean(returns):.2f} ± {np.std(returns):.2f} over {len(returns)} episodes"
    print(line + (f", success {np.mean(successes):.2f}" if successes else ""))


if __name__ == "__main__":
    main()
