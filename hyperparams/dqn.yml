# DQN (stable-baselines3). Sources: RL Zoo hyperparams/dqn.yml (CartPole-v1, Atari).

cartpole:
  n_timesteps: !!float 5e4
  policy: MlpPolicy
  learning_rate: !!float 2.3e-3
  batch_size: 64
  buffer_size: 100000
  learning_starts: 1000
  gamma: 0.99
  target_update_interval: 10
  train_freq: 256
  gradient_steps: 128
  exploration_fraction: 0.16
  exploration_final_eps: 0.04
  policy_kwargs: {net_arch: [256, 256]}
  eval_freq: 5000

# The grid worlds of the course notes: one-hot states (SB3 encodes Discrete observations).
mine-field: &grid
  n_timesteps: !!float 5e4
  policy: MlpPolicy
  learning_rate: !!float 5e-4
  batch_size: 128
  buffer_size: 50000
  learning_starts: 1000
  gamma: 0.99
  # an update every 4 steps (RL Zoo's DQN default): solved at the same 10-20k steps as with one a
  # step, at a third of the CPU time (seed 0: 80 s -> 26 s)
  train_freq: 4
  gradient_steps: 1
  target_update_interval: 250
  exploration_fraction: 0.3
  exploration_final_eps: 0.02
  policy_kwargs: {net_arch: [64, 64]}
  torch_threads: 1
  eval_freq: 5000
  eval_episodes: 1  # the world is deterministic: one greedy episode is the policy's return
  # 93 is mine-field's optimum (value iteration); two in a row, as one was followed by -50 on seed 0
  stop_when: {mean_return: 93, evaluations: 2}

coin-loop:
  <<: *grid
  stop_when: null  # the reward-hacking world: its runs show the alarm, they are not stopped
  train_freq: 1  # its record's cadence
  n_timesteps: !!float 2e4
  learning_starts: 500
  gamma: 0.9
  eval_freq: 1000
