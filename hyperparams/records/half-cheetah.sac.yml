task: half-cheetah
algo: sac
command: make bench-learn TASK=half-cheetah ALGO=sac SEEDS=3 STEPS=300000
seeds:
- 0
- 1
- 2
budget_steps: 300000
full_budget: false
wall_s:
  mean: 4203.8667
  std: 66.2468
  min: 4154.3
  max: 4297.5
  per_seed:
  - 4154.3
  - 4159.8
  - 4297.5
trained: from finished runs (20261213-061620-s0, 20261213-072544-s1, 20261213-072035-s2);
  wall-clock from each run's start to its end, with other jobs possibly sharing the
  cores
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 7363.7121
    std: 461.9561
    min: 6822.5412
    max: 7951.245
    per_seed:
    - 7951.245
    - 6822.5412
    - 7317.3501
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
config_sha: 32a03c4f46791365
config:
  n_timesteps: 1000000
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
  learning_starts: 10000
