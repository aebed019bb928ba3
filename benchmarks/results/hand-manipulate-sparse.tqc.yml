task: hand-manipulate
algo: tqc
command: make bench-learn TASK=hand-manipulate ALGO=tqc SEEDS=3
seeds:
- 0
- 1
- 2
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
  - 1000000
wall_s:
  mean: 7400.7667
  std: 2120.1674
  min: 4478.8
  max: 9444.2
  per_seed:
  - 8279.3
  - 9444.2
  - 4478.8
machine_share:
  others_busy_cpus:
  - null
  - null
  - 0.0
  seeds: seeds 0, 1 with other jobs possibly sharing it; seed 2 with the machine to
    itself
trained: from finished runs (20261213-181327-s0); wall-clock from each run's start
  to its end, with other jobs possibly sharing the cores; then seed 1 from finished
  runs (20261214-000539-s1); wall-clock from each run's start to its end, with other
  jobs possibly sharing the cores; then seed 2 from finished runs (20261214-160150-s2);
  wall-clock from each run's start to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: -63.0333
    std: 14.8236
    min: -81.95
    max: -45.75
    per_seed:
    - -45.75
    - -81.95
    - -61.4
  success_rate:
    mean: 0.4667
    std: 0.165
    min: 0.25
    max: 0.65
    per_seed:
    - 0.65
    - 0.25
    - 0.5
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
