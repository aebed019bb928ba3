task: half-cheetah
algo: sac
command: make bench-learn TASK=half-cheetah ALGO=sac SEEDS=3 STEPS=300000
seeds:
- 0
- 1
- 2
budget_steps: 300000
full_budget: false
steps_trained:
  mean: 300032.0
  std: 0.0
  min: 300032
  max: 300032
  per_seed:
  - 300032
  - 300032
  - 300032
wall_s:
  mean: 3273.2333
  std: 396.0728
  min: 2716.2
  max: 3602.7
  per_seed:
  - 3602.7
  - 3500.8
  - 2716.2
machine_share:
  others_busy_cpus:
  - 1.02
  - 1.16
  - 0.97
  seeds: seeds 0, 1, 2 sharing it with other jobs
  core_gflops:
  - 83.2
  - 86.5
  - 94.0
  cpu:
  - AMD EPYC (family 25, model 1; avx2)
  - AMD EPYC (family 25, model 1; avx2)
  - AMD EPYC (family 25, model 1; avx2)
trained: 'from finished runs (20261218-110113-s0, 20261218-120317-s1, 20261218-132034-s2);
  wall-clock from each run''s start to its end; 20261218-120317-s1 resumed: its training
  clock, carried by its checkpoints'
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 7089.3025
    std: 871.1797
    min: 5874.8157
    max: 7875.9822
    per_seed:
    - 7517.1096
    - 5874.8157
    - 7875.9822
machine:
  cpus: 2
  platform: Linux-6.18.44-fc-v2836-x86_64-with-glibc2.36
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
date: '2026-12-18'
config_sha: 17ea1eedc9b418ff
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
  train_freq: 64
  gradient_steps: 64
