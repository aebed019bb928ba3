task: hand-reach
algo: sac
command: make bench-learn TASK=hand-reach ALGO=sac SEEDS=4 STEPS=300000
seeds:
- 0
- 1
- 2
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
  mean: 1936.85
  std: 322.7176
  min: 1431.6
  max: 2221.9
  per_seed:
  - 1879.9
  - 2221.9
  - 2214.0
  - 1431.6
machine_share:
  others_busy_cpus:
  - 1.03
  - 1.19
  - 1.13
  - 0.06
  seeds: seeds 0, 1, 2 sharing it with other jobs; seed 3 with the machine to itself
trained: from finished runs (20261215-044234-s0, 20261215-051425-s1, 20261215-051706-s2);
  wall-clock from each run's start to its end; then seed 3 from finished runs (20261215-062257-s3);
  wall-clock from each run's start to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: -10.5957
    std: 1.2517
    min: -12.445
    max: -9.0907
    per_seed:
    - -12.445
    - -9.9122
    - -10.9349
    - -9.0907
  success_rate:
    mean: 0.9375
    std: 0.0217
    min: 0.9
    max: 0.95
    per_seed:
    - 0.9
    - 0.95
    - 0.95
    - 0.95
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
date: '2026-12-15'
config_sha: 4b2f3ce997cae7a5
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
  env_kwargs:
    distance_reward: 10.0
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
