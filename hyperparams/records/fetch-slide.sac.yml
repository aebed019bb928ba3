task: fetch-slide
algo: sac
command: make bench-learn TASK=fetch-slide ALGO=sac SEEDS=3
seeds:
- 0
- 1
- 2
budget_steps: 800000
full_budget: true
steps_trained:
  mean: 800000.0
  std: 0.0
  min: 800000
  max: 800000
  per_seed:
  - 800000
  - 800000
  - 800000
wall_s:
  mean: 5099.5667
  std: 790.5296
  min: 4383.8
  max: 6201.2
  per_seed:
  - 6201.2
  - 4713.7
  - 4383.8
machine_share:
  others_busy_cpus:
  - null
  - 1.02
  - 0.01
  seeds: seed 0 with other jobs possibly sharing it; seed 1 sharing it with other
    jobs; seed 2 with the machine to itself
  core_gflops:
  - null
  - null
  - 94.3
  cpu:
  - null
  - null
  - AMD EPYC (family 25, model 1; avx2)
trained: from finished runs (20261213-211005-s0); wall-clock from each run's start
  to its end, with other jobs possibly sharing the cores; then seed 1 from finished
  runs (20261214-122847-s1); wall-clock from each run's start to its end; then seed
  2 from finished runs (20261217-220216-s2); wall-clock from each run's start to its
  end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: -30.5333
    std: 1.7806
    min: -33.05
    max: -29.2
    per_seed:
    - -33.05
    - -29.35
    - -29.2
  success_rate:
    mean: 0.6167
    std: 0.0624
    min: 0.55
    max: 0.7
    per_seed:
    - 0.55
    - 0.7
    - 0.6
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
config_sha: 593ab5f22e40a56c
config:
  n_timesteps: 800000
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
