task: mine-field
algo: dqn
seed: 1
hyperparams:
  n_timesteps: 50000
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  policy_kwargs:
    net_arch:
    - 64
    - 64
  env_kwargs: {}
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 5000
  eval_episodes: 1
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  torch_threads: 1
  device: auto
  backend: sb3
  stop_when:
    mean_return: 93.0
    evaluations: 2
  learning_rate: 0.0005
  batch_size: 128
  gamma: 0.99
  buffer_size: 50000
  learning_starts: 1000
  train_freq: 4
  gradient_steps: 1
  target_update_interval: 250
  exploration_fraction: 0.3
  exploration_final_eps: 0.02
