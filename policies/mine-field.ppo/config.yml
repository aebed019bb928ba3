task: mine-field
algo: ppo
seed: 1
hyperparams:
  n_timesteps: 200000
  policy: MlpPolicy
  n_envs: 8
  normalize: false
  policy_kwargs:
    net_arch:
      pi:
      - 64
      - 64
      vf:
      - 64
      - 64
  env_kwargs: {}
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 10000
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
  learning_rate: lin_1e-3
  n_steps: 128
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  ent_coef: 0.1
