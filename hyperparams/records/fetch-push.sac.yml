task: fetch-push
algo: sac
command: make bench-learn TASK=fetch-push ALGO=sac SEEDS=4
seeds:
- 0
- 2
- 1
- 3
budget_steps: 300000
full_budget: true
steps_trained:
  mean: 300000.0
  std: 0.0
  min: 300000
  max: 300000
  per_seed:
  - 300000
  - 300000
  - 300000
  - 300000
wall_s:
  mean: 2204.2
  std: 336.0396
  min: 1691.8
  max: 2635.2
  per_seed:
  - 2239.3
  - 2250.5
  - 2635.2
  - 1691.8
machine_share:
  others_busy_cpus:
  - null
  - null
  - null
  - null
  seeds: seeds 0, 2, 1, 3 with other jobs possibly sharing it
trained: from finished runs (20261214-064306-s0, 20261214-064306-s2); wall-clock from
  each run's start to its end, with other jobs possibly sharing the cores; then seed
  1 from finished runs (20261214-072242-s1); wall-clock from each run's start to its
  end, with other jobs possibly sharing the cores; then seed 3 from finished runs
  (20261214-120027-s3); wall-clock from each run's start to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: -12.8625
    std: 3.4981
    min: -17.7
    max: -9.1
    per_seed:
    - -17.7
    - -14.65
    - -10.0
    - -9.1
  success_rate:
    mean: 0.9625
    std: 0.065
    min: 0.85
    max: 1.0
    per_seed:
    - 0.85
    - 1.0
    - 1.0
    - 1.0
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
config_sha: 1ca2e20f34a7e5e9
config:
  n_timesteps: 300000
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
    layer_norm: true
  env_kwargs: {}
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
