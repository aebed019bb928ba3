task: cartpole
algo: dqn
seed: 1
hyperparams:
  n_timesteps: 50000
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  policy_kwargs:
    net_arch:
    - 256
    - 256
  env_kwargs: {}
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 5000
  eval_episodes: 10
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  device: auto
  backend: sb3
  learning_rate: 0.0023
  batch_size: 64
  gamma: 0.99
  buffer_size: 100000
  learning_starts: 1000
  train_freq: 256
  gradient_steps: 128
  target_update_interval: 10
  exploration_fraction: 0.16
  exploration_final_eps: 0.04
