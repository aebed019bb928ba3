task: hand-pen
algo: tqc
command: ZOO_CONFIG_DIR=hyperparams/sparse RECORDS_DIR=hyperparams/records/sparse
  make bench-learn TASK=hand-pen ALGO=tqc SEEDS=1
seeds:
- 0
budget_steps: 1500000
full_budget: true
steps_trained:
  mean: 934052.0
  std: 0.0
  min: 934052
  max: 934052
  per_seed:
  - 934052
time_limit: 'time limit: 140 min of wall-clock (stop_when.minutes)'
wall_s:
  mean: 8408.6
  std: 0.0
  min: 8408.6
  max: 8408.6
  per_seed:
  - 8408.6
machine_share:
  others_busy_cpus:
  - 1.15
  seeds: seed 0 sharing it with other jobs
  core_gflops:
  - 64.9
  cpu:
  - AMD EPYC (family 26, model 2; avx512f)
trained: from finished runs (20261225-101549-s0); wall-clock from each run's start
  to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: -88.2
    std: 0.0
    min: -88.2
    max: -88.2
    per_seed:
    - -88.2
  success_rate:
    mean: 0.15
    std: 0.0
    min: 0.15
    max: 0.15
    per_seed:
    - 0.15
machine:
  cpus: 2
  platform: Linux-7.3.0-fc-v793-x86_64-with-glibc2.36
  python: 3.11.7
  gpu: none used
  packages:
    robot-zoo: 0.2.0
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
date: '2026-12-25'
config_sha: a27f7d1aa0304b28
config:
  n_timesteps: 1500000
  policy: MultiInputPolicy
  n_envs: 4
  normalize:
    norm_obs: true
    norm_reward: false
    clip_obs: 10.0
    clip_reward: 10.0
  policy_kwargs:
    net_arch:
    - 256
    - 256
    - 256
    n_critics: 2
  env_kwargs:
    distance_reward: 0.0
  noise_std: 0.1
  vec_env: subproc
  overlap_updates: true
  eval_freq: 25000
  eval_episodes: 20
  checkpoint_freq: 50000
  checkpoint_minutes: 10.0
  record_every: 0
  device: auto
  backend: sbx
  updates_per_step: 0.05
  stop_when:
    evaluations: 3
    minutes: 140.0
  learning_rate: 0.001
  batch_size: 1024
  gamma: 0.95
  buffer_size: 1000000
  learning_starts: 1000
  tau: 0.05
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs:
    n_sampled_goal: 4
    goal_selection_strategy: future
