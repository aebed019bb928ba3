task: humanoid
algo: sac
command: make bench-learn TASK=humanoid ALGO=sac SEEDS=2 STEPS=300000
seeds:
- 0
- 1
budget_steps: 300000
full_budget: false
steps_trained:
  mean: 300000.0
  std: 0.0
  min: 300000
  max: 300000
  per_seed:
  - 300000
  - 300000
wall_s:
  mean: 4438.6
  std: 19.4
  min: 4419.2
  max: 4458.0
  per_seed:
  - 4419.2
  - 4458.0
machine_share:
  others_busy_cpus:
  - 0.97
  - 1.03
  seeds: seeds 0, 1 sharing it with other jobs
trained: from finished runs (20261215-014833-s0); wall-clock from each run's start
  to its end; then seed 1 from finished runs (20261215-032756-s1); wall-clock from
  each run's start to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 2116.7847
    std: 550.8204
    min: 1565.9643
    max: 2667.6051
    per_seed:
    - 2667.6051
    - 1565.9643
machine:
  cpus: 2
  platform: Linux-6.18.44-fc-v1782-x86_64-with-glibc2.36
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
date: '2026-12-15'
config_sha: 106a761a70f3020f
config:
  n_timesteps: 2000000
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
