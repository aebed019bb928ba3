# NOT YET VALIDATED: no run of these configs is recorded on this suite (README: "Not validated yet").
# A config moves up to hyperparams/qrdqn.yml with its record (make bench-learn).
# QR-DQN (sb3-contrib). Sources: RL Zoo hyperparams/qrdqn.yml (CartPole-v1, Atari).

cartpole:
  n_timesteps: !!float 5e4
  policy: MlpPolicy
  learning_starts: 1000
  batch_size: 64
  buffer_size: 100000
  learning_rate: !!float 2.3e-3
  gamma: 0.99
  target_update_interval: 10
  train_freq: 256
  gradient_steps: 128
  exploration_fraction: 0.16
  exploration_final_eps: 0.04
  policy_kwargs: {net_arch: [256, 256], n_quantiles: 10}
  eval_freq: 5000

pong: &atari
  n_timesteps: !!float 1e7
  policy: CnnPolicy
  exploration_fraction: 0.025
  optimize_memory_usage: false
  buffer_size: 100000
  eval_freq: 100000
  eval_episodes: 5

breakout: *atari
