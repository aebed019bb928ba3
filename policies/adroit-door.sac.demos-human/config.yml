task: adroit-door
algo: sac
seed: 1
hyperparams:
  n_timesteps: 1000000
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  policy_kwargs:
    net_arch:
    - 256
    - 256
    layer_norm: true
  env_kwargs: {}
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 10000
  eval_episodes: 20
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  device: auto
  backend: sbx
  stop_when:
    evaluations: 3
    minutes: 75.0
  demos:
    dataset: adroit-door/dapg-human-v0
    share: 0.5
    bc_steps: 5000
    critic_warmup_steps: 0
    bc_steps_per_update: 0
  batch_size: 256
  learning_starts: 5000
