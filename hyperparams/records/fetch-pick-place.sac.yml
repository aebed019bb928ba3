task: fetch-pick-place
algo: sac
command: make bench-learn TASK=fetch-pick-place ALGO=sac SEEDS=2 STEPS=500000
seeds:
- 0
- 1
budget_steps: 500000
full_budget: true
steps_trained:
  mean: 484726.0
  std: 15274.0
  min: 469452
  max: 500000
  per_seed:
  - 500000
  - 469452
time_limit: 'time limit: 60 min of wall-clock (stop_when.minutes)'
wall_s:
  mean: 4538.3
  std: 933.8
  min: 3604.5
  max: 5472.1
  per_seed:
  - 5472.1
  - 3604.5
machine_share:
  others_busy_cpus:
  - 0.87
  - 0.02
  seeds: seed 0 sharing it with other jobs; seed 1 with the machine to itself
  core_gflops:
  - 65.0
  - 82.7
  cpu:
  - AMD EPYC (family 25, model 1; avx2)
  - AMD EPYC (family 25, model 1; avx2)
trained: from finished runs (20261217-190522-s0); wall-clock from each run's start
  to its end; then seed 1 from finished runs (20261217-203716-s1); wall-clock from
  each run's start to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: -9.4
    std: 1.05
    min: -10.45
    max: -8.35
    per_seed:
    - -8.35
    - -10.45
  success_rate:
    mean: 1.0
    std: 0.0
    min: 1.0
    max: 1.0
    per_seed:
    - 1.0
    - 1.0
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
config_sha: d68e165ff2ff14b8
config:
  n_timesteps: 500000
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
  env_kwargs:
    grasp_start: 0.5
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 20000
  eval_episodes: 20
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  device: auto
  backend: sbx
  updates_per_step: 0.25
  learning_rate: 0.001
  batch_size: 512
  gamma: 0.95
  buffer_size: 1000000
  learning_starts: 1000
  tau: 0.05
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs:
    n_sampled_goal: 4
    goal_selection_strategy: future
