task: adroit-door
algo: sac
command: ZOO_CONFIG_DIR=hyperparams/demos/expert RECORDS_DIR=hyperparams/records/demos/expert
  make bench-learn TASK=adroit-door ALGO=sac SEEDS=2
seeds:
- 0
- 1
budget_steps: 30000
full_budget: true
steps_trained:
  mean: 30000.0
  std: 0.0
  min: 30000
  max: 30000
  per_seed:
  - 30000
  - 30000
wall_s:
  mean: 969.55
  std: 59.75
  min: 909.8
  max: 1029.3
  per_seed:
  - 1029.3
  - 909.8
machine_share:
  others_busy_cpus:
  - 1.25
  - 1.17
  seeds: seeds 0, 1 sharing it with other jobs
  core_gflops:
  - 64.4
  - 81.7
  cpu:
  - AMD EPYC (family 26, model 2; avx512f)
  - AMD EPYC (family 26, model 2; avx512f)
trained: from finished runs (20261224-174117-s0, 20261224-175845-s1); wall-clock from
  each run's start to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 3021.9724
    std: 3.8356
    min: 3018.1368
    max: 3025.808
    per_seed:
    - 3018.1368
    - 3025.808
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
config_sha: 6218a33aa82f175d
config:
  n_timesteps: 30000
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  policy_kwargs:
    net_arch:
    - 256
    - 256
    layer_norm: true
  env_kwargs: {}
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 10000
  eval_episodes: 20
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  device: auto
  backend: sbx
  demos:
    dataset: adroit-door/dapg-expert-v0
    share: 0.5
    bc_steps: 5000
    critic_warmup_steps: 0
    bc_steps_per_update: 10
  batch_size: 256
  ent_coef: 0.001
  learning_starts: 5000
demonstrations:
  dataset: adroit-door/dapg-expert-v0
  episodes: 25
  steps: 5000
  mean_return: 3017.86
  success_rate: 1.0
  source: DAPG's trained policy (door-v0.pickle), mean actions, fresh seed 20000
