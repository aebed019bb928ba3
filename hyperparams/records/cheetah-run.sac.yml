task: cheetah-run
algo: sac
command: make bench-learn TASK=cheetah-run ALGO=sac SEEDS=2
seeds:
- 0
- 1
budget_steps: 500000
full_budget: true
steps_trained:
  mean: 500000.0
  std: 0.0
  min: 500000
  max: 500000
  per_seed:
  - 500000
  - 500000
wall_s:
  mean: 6184.15
  std: 13.05
  min: 6171.1
  max: 6197.2
  per_seed:
  - 6171.1
  - 6197.2
machine_share:
  others_busy_cpus:
  - 1.01
  - 1.03
  seeds: seeds 0, 1 sharing it with other jobs
  core_gflops:
  - 90.3
  - 90.8
  cpu:
  - AMD EPYC (family 25, model 1; avx2)
  - AMD EPYC (family 25, model 1; avx2)
trained: 'from finished runs (20261217-231545-s0); wall-clock from each run''s start
  to its end; 20261217-231545-s0 resumed: its training clock, carried by its checkpoints;
  then seed 1 from finished runs (20261218-062211-s1); wall-clock from each run''s
  start to its end'
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 788.4727
    std: 5.2927
    min: 783.18
    max: 793.7654
    per_seed:
    - 793.7654
    - 783.18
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
config_sha: 27c24e2b54f54663
config:
  n_timesteps: 500000
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  policy_kwargs: {}
  env_kwargs:
    action_repeat: 2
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
