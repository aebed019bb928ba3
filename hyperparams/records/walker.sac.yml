task: walker
algo: sac
command: make bench-learn TASK=walker ALGO=sac SEEDS=2 STEPS=300000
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
  mean: 2313.1
  std: 36.5
  min: 2276.6
  max: 2349.6
  per_seed:
  - 2349.6
  - 2276.6
machine_share:
  others_busy_cpus:
  - 0.98
  - 0.68
  seeds: seeds 0, 1 sharing it with other jobs
trained: from finished runs (20261214-233744-s0); wall-clock from each run's start
  to its end; then seed 1 from finished runs (20261214-235138-s1); wall-clock from
  each run's start to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 2739.5901
    std: 161.0586
    min: 2578.5315
    max: 2900.6487
    per_seed:
    - 2900.6487
    - 2578.5315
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
