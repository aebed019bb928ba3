task: hand-manipulate
algo: tqc
command: make bench-learn TASK=hand-manipulate ALGO=tqc SEEDS=2 STEPS=1000000
seeds:
- 0
- 1
budget_steps: 1000000
full_budget: true
steps_trained:
  mean: 982432.0
  std: 17568.0
  min: 964864
  max: 1000000
  per_seed:
  - 1000000
  - 964864
time_limit: 'time limit: 135 min of wall-clock (stop_when.minutes)'
wall_s:
  mean: 7631.25
  std: 472.95
  min: 7158.3
  max: 8104.2
  per_seed:
  - 7158.3
  - 8104.2
machine_share:
  others_busy_cpus:
  - 1.1
  - 0.06
  seeds: seed 0 sharing it with other jobs; seed 1 with the machine to itself
  core_gflops:
  - null
  - 82.3
  cpu:
  - null
  - null
trained: from finished runs (20261215-064735-s0); wall-clock from each run's start
  to its end; then seed 1 from finished runs (20261217-160720-s1); wall-clock from
  each run's start to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: -103.85
    std: 16.2479
    min: -120.0979
    max: -87.6022
    per_seed:
    - -120.0979
    - -87.6022
  success_rate:
    mean: 0.8
    std: 0.05
    min: 0.75
    max: 0.85
    per_seed:
    - 0.75
    - 0.85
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
date: '2026-12-17'
config_sha: 1c7569d59d176836
config:
  n_timesteps: 1000000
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
  vec_env: dummy
  eval_freq: 25000
  eval_episodes: 20
  checkpoint_freq: 50000
  checkpoint_minutes: 10.0
  record_every: 0
  device: auto
  backend: sbx
  updates_per_step: 0.05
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
