task: hand-block
algo: tqc
command: make bench-learn TASK=hand-block ALGO=tqc SEEDS=2
seeds:
- 0
- 1
budget_steps: 1500000
full_budget: true
steps_trained:
  mean: 908344.0
  std: 49000.0
  min: 859344
  max: 957344
  per_seed:
  - 859344
  - 957344
time_limit: 'time limit: 140 min of wall-clock (stop_when.minutes)'
wall_s:
  mean: 8406.85
  std: 0.45
  min: 8406.4
  max: 8407.3
  per_seed:
  - 8406.4
  - 8407.3
machine_share:
  others_busy_cpus:
  - 1.23
  - 1.16
  seeds: seeds 0, 1 sharing it with other jobs
  core_gflops:
  - 52.6
  - 67.0
  cpu:
  - AMD EPYC (family 26, model 2; avx512f)
  - AMD EPYC (family 26, model 2; avx512f)
trained: from finished runs (20261225-072050-s0, 20261225-101549-s1); wall-clock from
  each run's start to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: -266.0854
    std: 12.1669
    min: -278.2523
    max: -253.9185
    per_seed:
    - -253.9185
    - -278.2523
  success_rate:
    mean: 0.0
    std: 0.0
    min: 0.0
    max: 0.0
    per_seed:
    - 0.0
    - 0.0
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
config_sha: 4a608593b7993978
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
    distance_reward: 1.0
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
