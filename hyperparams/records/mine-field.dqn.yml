task: mine-field
algo: dqn
command: make bench-learn TASK=mine-field ALGO=dqn SEEDS=3
seeds:
- 0
- 1
- 2
budget_steps: 50000
full_budget: true
steps_trained:
  mean: 25000.0
  std: 10801.2345
  min: 15000
  max: 40000
  per_seed:
  - 20000
  - 15000
  - 40000
stopped_when: mean_return >= 93 in 2 evaluations in a row
wall_s:
  mean: 28.5333
  std: 12.6365
  min: 16.2
  max: 45.9
  per_seed:
  - 23.5
  - 16.2
  - 45.9
machine_share:
  others_busy_cpus:
  - 0.25
  - 0.03
  - 0.01
  seeds: seed 0 sharing it with other jobs; seeds 1, 2 with the machine to itself
  core_gflops:
  - null
  - null
  - null
  cpu:
  - AMD EPYC (family 26, model 2; avx512f)
  - AMD EPYC (family 26, model 2; avx512f)
  - AMD EPYC (family 26, model 2; avx512f)
trained: by this command, one seed after another
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 93.0
    std: 0.0
    min: 93.0
    max: 93.0
    per_seed:
    - 93.0
    - 93.0
    - 93.0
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
date: '2026-12-25'
config_sha: eddf61cfe8c39737
config:
  n_timesteps: 50000
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  policy_kwargs:
    net_arch:
    - 64
    - 64
  env_kwargs: {}
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 5000
  eval_episodes: 1
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  torch_threads: 1
  device: auto
  backend: sb3
  stop_when:
    mean_return: 93.0
    evaluations: 2
  learning_rate: 0.0005
  batch_size: 128
  gamma: 0.99
  buffer_size: 50000
  learning_starts: 1000
  train_freq: 4
  gradient_steps: 1
  target_update_interval: 250
  exploration_fraction: 0.3
  exploration_final_eps: 0.02
