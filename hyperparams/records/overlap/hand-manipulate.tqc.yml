task: hand-manipulate
algo: tqc
command: ZOO_CONFIG_DIR=hyperparams/overlap RECORDS_DIR=hyperparams/records/overlap
  make bench-learn TASK=hand-manipulate ALGO=tqc SEEDS=3
seeds:
- 0
- 1
- 2
budget_steps: 1000000
full_budget: true
steps_trained:
  mean: 1000001.3333
  std: 1.8856
  min: 1000000
  max: 1000004
  per_seed:
  - 1000004
  - 1000000
  - 1000000
wall_s:
  mean: 3499.6
  std: 469.794
  min: 2838.9
  max: 3890.5
  per_seed:
  - 3769.4
  - 3890.5
  - 2838.9
machine_share:
  others_busy_cpus:
  - 0.11
  - 0.09
  - 0.02
  seeds: seeds 0, 1, 2 with the machine to itself
  core_gflops:
  - 96.4
  - 88.7
  - 112.6
  cpu:
  - AMD EPYC (family 26, model 2; avx512f)
  - AMD EPYC (family 26, model 2; avx512f)
  - AMD EPYC (family 26, model 2; avx512f)
trained: 'from finished runs (20261224-115304-s0, 20261224-131815-s1, 20261224-142317-s2);
  wall-clock from each run''s start to its end; 20261224-115304-s0 resumed: its training
  clock, carried by its checkpoints'
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: -112.9068
    std: 45.9729
    min: -173.4065
    max: -62.039
    per_seed:
    - -173.4065
    - -103.2748
    - -62.039
  success_rate:
    mean: 0.6833
    std: 0.17
    min: 0.45
    max: 0.85
    per_seed:
    - 0.45
    - 0.75
    - 0.85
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
date: '2026-12-24'
config_sha: 411ca3dd3d277910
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
