# NOT YET VALIDATED: no run of these configs is recorded on this suite (README: "Not validated yet").
# A config moves up to hyperparams/dqn.yml with its record (make bench-learn).
# DQN (stable-baselines3). Sources: RL Zoo hyperparams/dqn.yml (CartPole-v1, Atari).


pong: &atari
  n_timesteps: !!float 1e7
  policy: CnnPolicy
  buffer_size: 100000
  learning_rate: !!float 1e-4
  batch_size: 32
  learning_starts: 100000
  target_update_interval: 1000
  train_freq: 4
  gradient_steps: 1
  exploration_fraction: 0.1
  exploration_final_eps: 0.01
  optimize_memory_usage: false
  eval_freq: 100000
  eval_episodes: 5

breakout: *atari
