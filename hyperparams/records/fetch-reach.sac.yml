task: fetch-reach
algo: sac
command: make bench-learn TASK=fetch-reach ALGO=sac SEEDS=3
seeds:
- 0
- 1
- 2
budget_steps: 10000
full_budget: true
steps_trained:
  mean: 5000.0
  std: 0.0
  min: 5000
  max: 5000
  per_seed:
  - 5000
  - 5000
  - 5000
stopped_when: success_rate >= 1 in 3 evaluations in a row
wall_s:
  mean: 63.2
  std: 3.8114
  min: 59.7
  max: 68.5
  per_seed:
  - 59.7
  - 68.5
  - 61.4
trained: by this command, one seed after another
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: -1.6333
    std: 0.0624
    min: -1.7
    max: -1.55
    per_seed:
    - -1.7
    - -1.65
    - -1.55
  success_rate:
    mean: 1.0
    std: 0.0
    min: 1.0
    max: 1.0
    per_seed:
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
config_sha: 8550b6224b8d3990
config:
  n_timesteps: 10000
  policy: MultiInputPolicy
  n_envs: 1
  normalize:
    norm_obs: true
    norm_reward: false
    clip_obs: 10.0
    clip_reward: 10.0
  policy_kwargs:
    net_arch:
    - 64
    - 64
  env_kwargs: {}
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 1000
  eval_episodes: 10
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  torch_threads: 1
  device: auto
  backend: sb3
  stop_when:
    success_rate: 1.0
    evaluations: 3
  learning_rate: 0.001
  batch_size: 256
  gamma: 0.95
  buffer_size: 1000000
  learning_starts: 1000
  tau: 0.05
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs:
    n_sampled_goal: 4
    goal_selection_strategy: future
