task: inverted-pendulum
algo: trpo
command: make bench-learn TASK=inverted-pendulum ALGO=trpo SEEDS=3
seeds:
- 0
- 1
- 2
budget_steps: 100000
full_budget: true
wall_s:
  mean: 104.6667
  std: 4.3927
  min: 98.5
  max: 108.4
  per_seed:
  - 108.4
  - 98.5
  - 107.1
trained: by this command, one seed after another
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 1000.0
    std: 0.0
    min: 1000.0
    max: 1000.0
    per_seed:
    - 1000.0
    - 1000.0
    - 1000.0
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
config_sha: 132b4453840885aa
config:
  n_timesteps: 100000
  policy: MlpPolicy
  n_envs: 2
  normalize: true
  policy_kwargs: {}
  env_kwargs: {}
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 10000
  eval_episodes: 10
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  device: auto
  backend: sb3
  n_steps: 1024
  batch_size: 128
