"""The baseline a user writes by hand: SB3 with its default hyperparameters, nothing else.

One algorithm, ``gym.make``, SB3's ``EvalCallback`` (deterministic, verbose, the same cadence the
benchmark gives every system) and ``learn``. Goal envs get ``HerReplayBuffer`` with its defaults,
as in SB3's HER example, since a plain SAC on a sparse Fetch reward is not a fair baseline.
Run by ``benchmarks/versus.py``; prints the same ``Eval num_timesteps=...`` lines as RL Zoo.
"""

from __future__ import annotations

import argparse

import gymnasium as gym
from stable_baselines3 import PPO, SAC, HerReplayBuffer
from stable_baselines3.common.callbacks import EvalCallback
from stable_baselines3.common.monitor import Monitor

ALGOS = {"ppo": PPO, "sac": SAC}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", required=True)
    parser.add_argument("--algo", choices=sorted(ALGOS), required=True)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--steps", type=int, required=True)
    parser.add_argument("--eval-freq", type=int, required=True)
    parser.add_argument("--eval-episodes", type=int, default=10)
    args = parser.parse_args()
    if args.env.startswith("Fetch"):
        import gymnasium_robotics

        gym.register_envs(gymnasium_robotics)
    env, eval_env = Monitor(gym.make(args.env)), Monitor(gym.make(args.env))
    goal = isinstance(env.observation_space, gym.spaces.Dict)
    kwargs = {"replay_buffer_class": HerReplayBuffer} if goal else {}
    model = ALGOS[args.algo]("MultiInputPolicy" if goal else "MlpPolicy", env, seed=args.seed, **kwargs)
    callback = EvalCallback(eval_env, eval_freq=args.eval_freq, n_eval_episodes=args.eval_episodes,
                            deterministic=True, verbose=1)
    model.learn(args.steps, callback=callback)


if __name__ == "__main__":
    main()
