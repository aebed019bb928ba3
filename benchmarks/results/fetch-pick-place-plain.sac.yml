task: fetch-pick-place
algo: sac
command: make bench-learn TASK=fetch-pick-place ALGO=sac SEEDS=2
seeds:
- 0
- 1
budget_steps: 500000
full_budget: true
steps_trained:
  mean: 500000.0
  std: 0.0
  min: 500000
  max: 500000
  per_seed:
  - 500000
  - 500000
wall_s:
  mean: 4396.25
  std: 940.25
  min: 3456.0
  max: 5336.5
  per_seed:
  - 3456.0
  - 5336.5
trained: from finished runs (20261213-211005-s0); wall-clock from each run's start
  to its end, with other jobs possibly sharing the cores; then seed 1 from finished
  runs (20261214-000609-s1); wall-clock from each run's start to its end, with other
  jobs possibly sharing the cores
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: -22.0
    std: 0.9
    min: -22.9
    max: -21.1
    per_seed:
    - -21.1
    - -22.9
  success_rate:
    mean: 0.675
    std: 0.025
    min: 0.65
    max: 0.7
    per_seed:
    - 0.7
    - 0.65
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
config_sha: 163048dcd33434c4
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
