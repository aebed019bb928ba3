task: humanoid
algo: sac
seed: 1
hyperparams:
  n_timesteps: 300000
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  policy_kwargs: {}
  env_kwargs: {}
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 25000
  eval_episodes: 10
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  device: auto
  backend: sbx
  stop_when:
    evaluations: 3
    minutes: 300.0
  learning_starts: 10000
