task: adroit-hammer
algo: sac
command: ZOO_CONFIG_DIR=hyperparams/demos/expert RECORDS_DIR=hyperparams/records/demos/expert
  make bench-learn TASK=adroit-hammer ALGO=sac SEEDS=2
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
  mean: 987.6
  std: 71.2
  min: 916.4
  max: 1058.8
  per_seed:
  - 1058.8
  - 916.4
machine_share:
  others_busy_cpus:
  - 1.25
  - 1.14
  seeds: seeds 0, 1 sharing it with other jobs
  core_gflops:
  - 50.3
  - 83.3
  cpu:
  - AMD EPYC (family 26, model 2; avx512f)
  - AMD EPYC (family 26, model 2; avx512f)
trained: from finished runs (20261224-174118-s0, 20261224-175916-s1); wall-clock from
  each run's start to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 14335.2178
    std: 2085.5947
    min: 12249.6231
    max: 16420.8125
    per_seed:
    - 12249.6231
    - 16420.8125
  success_rate:
    mean: 0.875
    std: 0.125
    min: 0.75
    max: 1.0
    per_seed:
    - 0.75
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
config_sha: 02e241e9399d4ecd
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
    dataset: adroit-hammer/dapg-expert-v0
    share: 0.5
    bc_steps: 5000
    critic_warmup_steps: 0
    bc_steps_per_update: 10
  batch_size: 256
  ent_coef: 0.001
  learning_starts: 5000
demonstrations:
  dataset: adroit-hammer/dapg-expert-v0
  episodes: 25
  steps: 5000
  mean_return: 16362.03
  success_rate: 1.0
  source: DAPG's trained policy (hammer-v0.pickle), mean actions, fresh seed 20000
