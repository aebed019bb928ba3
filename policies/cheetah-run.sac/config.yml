task: cheetah-run
algo: sac
seed: 1
hyperparams:
  n_timesteps: 500000
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  policy_kwargs: {}
  env_kwargs:
    action_repeat: 2
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 10000
  eval_episodes: 10
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  device: auto
  backend: sbx
  batch_size: 256
  learning_starts: 5000
