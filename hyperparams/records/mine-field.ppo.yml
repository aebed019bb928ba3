task: mine-field
algo: ppo
command: make bench-learn TASK=mine-field ALGO=ppo SEEDS=3
seeds:
- 0
- 1
- 2
budget_steps: 200000
full_budget: true
wall_s:
  mean: 35.2667
  std: 1.1954
  min: 33.7
  max: 36.6
  per_seed:
  - 36.6
  - 33.7
  - 35.5
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 93.0
    std: 0.0
    min: 93.0
    max: 93.0
    per_seed:
    - 93.0
    - 93.0
    - 93.0
machine:
  cpus: 2
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  gpu: none used
  packages:
    robot-zoo: 0.1.0
    stable-baselines3: 2.9.2
    sb3-contrib: 2.9.2
    torch: 2.13.0+cpu
    gymnasium: 1.4.0
    gymnasium-robotics: 1.4.2
    mujoco: 3.11.0
    dm-control: 1.0.44
    shimmy: 2.0.1
    ale-py: 0.12.1
    numpy: 2.4.6
    sbx-rl: 0.28.0
    jax: 0.10.2
date: '2026-12-13'
config_sha: 6142181da234ea18
config:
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
  learning_rate: lin_1e-3
  n_steps: 128
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  ent_coef: 0.1
