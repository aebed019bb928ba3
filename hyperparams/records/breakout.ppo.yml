task: breakout
algo: ppo
command: make bench-learn TASK=breakout ALGO=ppo SEEDS=1 STEPS=2000000
seeds:
- 0
budget_steps: 2000000
full_budget: false
steps_trained:
  mean: 2000000.0
  std: 0.0
  min: 2000000
  max: 2000000
  per_seed:
  - 2000000
wall_s:
  mean: 5481.8
  std: 0.0
  min: 5481.8
  max: 5481.8
  per_seed:
  - 5481.8
machine_share:
  others_busy_cpus:
  - 0.01
  seeds: seed 0 with the machine to itself
  core_gflops:
  - 88.8
  cpu:
  - AMD EPYC (family 26, model 2; avx512f)
trained: from finished runs (20261221-143022-s0); wall-clock from each run's start
  to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 64.3
    std: 0.0
    min: 64.3
    max: 64.3
    per_seed:
    - 64.3
  stochastic_return:
    mean: 51.3
    std: 0.0
    min: 51.3
    max: 51.3
    per_seed:
    - 51.3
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
date: '2026-12-21'
config_sha: d653a56b5cfe614e
config:
  n_timesteps: 10000000
  policy: CnnPolicy
  n_envs: 8
  normalize: false
  policy_kwargs: {}
  env_kwargs:
    protocol: noframeskip-v4
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 100000
  eval_episodes: 5
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  device: auto
  backend: sb3
  learning_rate: lin_2.5e-4
  n_steps: 128
  batch_size: 256
  n_epochs: 4
  clip_range: lin_0.1
  ent_coef: 0.01
  vf_coef: 0.5
