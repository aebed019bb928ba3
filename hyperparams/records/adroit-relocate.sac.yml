task: adroit-relocate
algo: sac
command: make bench-learn TASK=adroit-relocate ALGO=sac SEEDS=1
seeds:
- 0
budget_steps: 500000
full_budget: true
steps_trained:
  mean: 500000.0
  std: 0.0
  min: 500000
  max: 500000
  per_seed:
  - 500000
wall_s:
  mean: 4967.3
  std: 0.0
  min: 4967.3
  max: 4967.3
  per_seed:
  - 4967.3
machine_share:
  others_busy_cpus:
  - 0.99
  seeds: seed 0 sharing it with other jobs
  core_gflops:
  - 87.1
  cpu:
  - AMD EPYC (family 26, model 2; avx512f)
trained: from finished runs (20261220-113519-s0); wall-clock from each run's start
  to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 18.5232
    std: 0.0
    min: 18.5232
    max: 18.5232
    per_seed:
    - 18.5232
  success_rate:
    mean: 0.0
    std: 0.0
    min: 0.0
    max: 0.0
    per_seed:
    - 0.0
machine:
  cpus: 2
  platform: Linux-6.18.44-fc-v3296-x86_64-with-glibc2.36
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
    shimmy: 2.1.0
    ale-py: 0.12.1
    numpy: 2.4.6
    sbx-rl: 0.28.0
    jax: 0.10.2
date: '2026-12-20'
config_sha: 6496ca48161b114c
config:
  n_timesteps: 500000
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
  eval_freq: 25000
  eval_episodes: 20
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  device: auto
  backend: sbx
  batch_size: 256
  learning_starts: 10000
