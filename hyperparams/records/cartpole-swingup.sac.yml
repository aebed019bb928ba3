task: cartpole-swingup
algo: sac
command: make bench-learn TASK=cartpole-swingup ALGO=sac SEEDS=3
seeds:
- 0
- 1
- 2
budget_steps: 100000
full_budget: true
wall_s:
  mean: 1259.7333
  std: 59.1913
  min: 1177.6
  max: 1314.8
  per_seed:
  - 1177.6
  - 1314.8
  - 1286.8
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 841.2616
    std: 21.3414
    min: 823.6952
    max: 871.2992
    per_seed:
    - 828.7903
    - 823.6952
    - 871.2992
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
config_sha: eb25cac942b62ce5
config:
  n_timesteps: 100000
  policy: MlpPolicy
  n_envs: 1
  normalize: false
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
  backend: sbx
  batch_size: 256
  learning_starts: 5000
