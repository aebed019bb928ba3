"""What the channels-last layout (``zoo.learners.sb3.conv_layout``) buys Atari's PPO on this CPU.

Two measurements, each in alternating rounds (a busy machine slows both layouts alike), median of
``--rounds``:

- ``update``: one Adam step of the shipped Pong config's policy (NatureCNN, actor and critic) on a
  minibatch of 256 stacked 84x84 frames, at ``--threads`` torch threads;
- ``train``: ``--steps`` env steps of the shipped Pong PPO config (8 envs, rollouts of 128, 4 epochs
  of minibatches of 256, ``NoFrameskip-v4``), rollouts and updates together, no evaluations.

Both layouts train the same network from the same seed; only ``zoo.learners.sb3.conv_layout.channels_last`` differs.
Writes ``benchmarks/results/conv_layout.csv``. ``python -m benchmarks.conv_layout [--steps 8192]``.
"""

from __future__ import annotations

import argparse
import contextlib
import statistics
import time

from benchmarks.common import write_csv

LAYOUTS = ("contiguous", "channels-last")


def pong_model(layout: str, n_steps: int | None = None):
    """The shipped Pong PPO model as ``zoo train`` builds it (``zoo.learners.sb3.model.build_model``), in
    ``layout``: the contiguous baseline is the same build with ``channels_last`` switched off."""
    from unittest import mock

    import tasks
    from zoo.config import loading
    from zoo.config.algos import get_algo
    from zoo.learners.sb3 import model as zoo_model
    from zoo.learners.sb3.envs import make_vec_env

    task = tasks.get("pong")
    hp = loading.load(task.name, "ppo", [] if n_steps is None else [f"n_timesteps={n_steps}"])
    env = make_vec_env(task, hp, seed=0, training=True)
    off = mock.patch.object(zoo_model, "channels_last", lambda model: 0)
    with off if layout == "contiguous" else contextlib.nullcontext():
        model = zoo_model.build_model(get_algo("ppo"), hp, env, seed=0, device="cpu")
    return model, env


def update_seconds(layout: str, repeats: int = 10) -> float:
    """Seconds per PPO minibatch update (forward, backward, Adam step) on 256 random frames."""
    import torch

    model, env = pong_model(layout)
    policy = model.policy
    frames = torch.randint(0, 256, (256, *model.observation_space.shape), dtype=torch.uint8).float()
    actions = torch.randint(0, int(model.action_space.n), (256,))
    times = []
    for _ in range(repeats + 2):
        start = time.perf_counter()
        values, log_prob, entropy = policy.evaluate_actions(frames, actions)
        loss = values.mean() - log_prob.mean() - 0.01 * entropy.mean()
        policy.optimizer.zero_grad()
        loss.backward()
        policy.optimizer.step()
        times.append(time.perf_counter() - start)
    env.close()
    return statistics.median(times[2:])  # the first two warm oneDNN's kernels up


def train_steps_per_s(layout: str, steps: int) -> float:
    model, env = pong_model(layout, n_steps=steps)
    start = time.perf_counter()
    model.learn(steps)
    rate = model.num_timesteps / (time.perf_counter() - start)
    env.close()
    return rate


def main() -> None:
    import torch

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=8192, help="env steps per training round (default 8192)")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--threads", type=int, default=2, help="torch threads (zoo train's for CNNs: 2)")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.distributions.Distribution.set_default_validate_args(False)  # as zoo train runs
    update = {layout: [] for layout in LAYOUTS}
    train = {layout: [] for layout in LAYOUTS}
    for _ in range(args.rounds):
        for layout in LAYOUTS:
            update[layout].append(update_seconds(layout))
            train[layout].append(train_steps_per_s(layout, args.steps))
            print(layout, f"update {1000 * update[layout][-1]:.0f} ms, train {train[layout][-1]:.0f} steps/s",
                  flush=True)
    rows = []
    for layout in LAYOUTS:
        ms, rate = 1000 * statistics.median(update[layout]), statistics.median(train[layout])
        rows.append({"layout": layout, "update_ms": round(ms, 1), "train_steps_per_s": round(rate, 1),
                     "threads": args.threads, "steps": args.steps, "rounds": args.rounds})
    for row in rows[1:]:
        row["update_speedup"] = round(rows[0]["update_ms"] / row["update_ms"], 2)
        row["train_speedup"] = round(row["train_steps_per_s"] / rows[0]["train_steps_per_s"], 2)
    rows[0].update(update_speedup=1.0, train_speedup=1.0)
    write_csv("conv_layout.csv", rows)


if __name__ == "__main__":
    main()
