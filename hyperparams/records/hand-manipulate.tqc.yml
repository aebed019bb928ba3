task: hand-manipulate
algo: tqc
command: make bench-learn TASK=hand-manipulate ALGO=tqc SEEDS=3
seeds:
- 0
- 1
- 2
budget_steps: 3000000
full_budget: true
steps_trained:
  mean: 1447425.3333
  std: 77443.3612
  min: 1349484
  max: 1538844
  per_seed:
  - 1453948
  - 1349484
  - 1538844
time_limit: 'time limit: 85 min of wall-clock (stop_when.minutes)'
wall_s:
  mean: 5101.9333
  std: 0.2867
  min: 5101.6
  max: 5102.3
  per_seed:
  - 5101.9
  - 5102.3
  - 5101.6
machine_share:
  others_busy_cpus:
  - 0.0
  - 0.0
  - 0.01
  seeds: seeds 0, 1, 2 with the machine to itself
  core_gflops:
  - 85.2
  - 85.3
  - 80.6
  cpu:
  - AMD EPYC (family 26, model 2; avx512f)
  - AMD EPYC (family 26, model 2; avx512f)
  - AMD EPYC (family 26, model 2; avx512f)
trained: 'from finished runs (20261224-115304-s0, 20261224-131815-s1, 20261224-142317-s2);
  wall-clock from each run''s start to its end; 20261224-115304-s0 resumed: its training
  clock, carried by its checkpoints; 20261224-131815-s1 resumed: its training clock,
  carried by its checkpoints; 20261224-142317-s2 resumed: its training clock, carried
  by its checkpoints'
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: -81.6068
    std: 24.8174
    min: -114.2845
    max: -54.1783
    per_seed:
    - -114.2845
    - -76.3577
    - -54.1783
  success_rate:
    mean: 0.8833
    std: 0.0624
    min: 0.8
    max: 0.95
    per_seed:
    - 0.8
    - 0.95
    - 0.9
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
config_sha: 6351996ae093e139
config:
  n_timesteps: 3000000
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
    minutes: 85.0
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
