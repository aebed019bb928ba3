# PPO (stable-baselines3). One block per task, RL Zoo layout; `lin_X` decays linearly from X to 0.
# Sources: RL Zoo hyperparams/ppo.yml (CartPole-v1, where the cartpole search started; MuJoCo v4, Atari),
# CleanRL ppo_continuous_action.

cartpole:
  n_timesteps: !!float 1e5
  policy: MlpPolicy
  n_envs: 8
  # searched by time to solve (zoo tune --multi-objective, 45 trials of 5 seeds, stop_when below;
  # README "Time to solve"): RL Zoo's block had n_steps 32, batch 256, gamma 0.98, gae_lambda 0.8,
  # 20 epochs, lin_0.001 and lin_0.2; a constant rate 2.5x higher over rollouts twice as long, in
  # four minibatches, first reaches 500 at a median 10k steps of held-out seeds 5-14 (RL Zoo's
  # settings with 10 epochs: 40k)
  n_steps: 64
  batch_size: 128
  gae_lambda: 0.965
  gamma: 0.983
  n_epochs: 10
  ent_coef: 0.0
  learning_rate: !!float 2.6e-3
  clip_range: 0.2
  eval_freq: 10000
  # 500 is the most CartPole-v1 gives: stop once two evaluations in a row (10 fresh episodes each)
  # reach it (a single 500 was followed by 490 on seed 0 of the record before this setting)
  stop_when: {mean_return: 500, evaluations: 2}

inverted-pendulum:
  n_timesteps: !!float 2e5
  policy: MlpPolicy
  normalize: true
  n_envs: 4
  n_steps: 256
  batch_size: 256
  gae_lambda: 0.95
  gamma: 0.99
  n_epochs: 10
  learning_rate: lin_0.0003
  clip_range: 0.2
  eval_freq: 20000
  # 1000 is the most InvertedPendulum-v5 gives (one point a step, 1,000 steps): every seed of the
  # record before this setting held it from its first evaluation, at 20k steps, to the end
  stop_when: {mean_return: 1000, evaluations: 3}

# The grid worlds of the course notes. A random walk rarely reaches E alive, so the entropy bonus
# is high: without it PPO settles on wandering for 50 steps (return -50) and never finds the end.
mine-field:
  n_timesteps: !!float 2e5
  policy: MlpPolicy
  n_envs: 8
  n_steps: 128
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  ent_coef: 0.1
  learning_rate: lin_1e-3
  policy_kwargs: {net_arch: {pi: [64, 64], vf: [64, 64]}}
  torch_threads: 1
  eval_freq: 10000
  eval_episodes: 1
  # 93 is the optimum; every seed of the record before this setting held it from its first two
  # evaluations at it (140k-170k) to the end of its 200k; stopped there, its seeds took 120k-160k
  stop_when: {mean_return: 93, evaluations: 2}

# RL Zoo's Atari PPO on the protocol of its published curves (NoFrameskip-v4: single emulator
# frames, SB3's max-pooled skip of 4, no sticky actions); `--set env_kwargs.protocol=v5` trains on
# ALE v5's own 4-frame repeat with sticky actions (0.25) instead. Its schedules run over the 10M
# steps; its records are read at 2M with `--set stop_when.steps=2000000` (the first 2M of this run,
# as RL Zoo's curve at 2M is) and evaluated both ways, deterministic and, as RL Zoo evaluates Atari,
# with sampled actions (`benchmarks.learn --stochastic`)
pong: &atari
  n_timesteps: !!float 1e7
  env_kwargs: {protocol: noframeskip-v4}
  policy: CnnPolicy
  n_envs: 8
  n_steps: 128
  n_epochs: 4
  batch_size: 256
  learning_rate: lin_2.5e-4
  clip_range: lin_0.1
  vf_coef: 0.5
  ent_coef: 0.01
  eval_freq: 100000
  eval_episodes: 5

breakout: *atari
