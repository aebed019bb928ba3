task: hand-manipulate
algo: tqc
command: make bench-learn TASK=hand-manipulate ALGO=tqc SEEDS=2
seeds:
- 0
- 1
budget_steps: 1000000
full_budget: true
steps_trained:
  mean: 1000000.0
  std: 0.0
  min: 1000000
  max: 1000000
  per_seed:
  - 1000000
  - 1000000
wall_s:
  mean: 8861.75
  std: 582.45
  min: 8279.3
  max: 9444.2
  per_seed:
  - 8279.3
  - 9444.2
trained: from finished runs (20261213-181327-s0); wall-clock from each run's start
  to its end, with other jobs possibly sharing the cores; then seeds 1 from finished
  runs (20261214-000539-s1); wall-clock from each run's start to its end, with other
  jobs possibly sharing the cores
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: -63.85
    std: 18.1
    min: -81.95
    max: -45.75
    per_seed:
    - -45.75
    - -81.95
  success_rate:
    mean: 0.45
    std: 0.2
    min: 0.25
    max: 0.65
    per_seed:
    - 0.65
    - 0.25
machine:
  cpus: 2
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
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
    shimmy: 2.0.1
    ale-py: 0.12.1
    numpy: 2.4.6
    sbx-rl: 0.28.0
    jax: 0.10.2
date: '2026-12-14'
config_sha: 3a4771dad7c673fc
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
  env_kwargs: {}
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
