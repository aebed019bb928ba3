task: adroit-door
algo: sac
command: ZOO_CONFIG_DIR=hyperparams/demos/human RECORDS_DIR=hyperparams/records/demos/human
  make bench-learn TASK=adroit-door ALGO=sac SEEDS=2
seeds:
- 0
- 1
budget_steps: 1000000
full_budget: true
steps_trained:
  mean: 343586.0
  std: 1769.0
  min: 341817
  max: 345355
  per_seed:
  - 341817
  - 345355
time_limit: 'time limit: 75 min of wall-clock (stop_when.minutes)'
wall_s:
  mean: 4503.95
  std: 0.95
  min: 4503.0
  max: 4504.9
  per_seed:
  - 4504.9
  - 4503.0
machine_share:
  others_busy_cpus:
  - 0.83
  - 1.0
  seeds: seeds 0, 1 sharing it with other jobs
  core_gflops:
  - 77.9
  - 77.1
  cpu:
  - AMD EPYC (family 26, model 2; avx512f)
  - AMD EPYC (family 26, model 2; avx512f)
trained: from finished runs (20261224-222057-s0, 20261224-224953-s1); wall-clock from
  each run's start to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 1824.0865
    std: 244.2069
    min: 1579.8796
    max: 2068.2934
    per_seed:
    - 2068.2934
    - 1579.8796
  success_rate:
    mean: 0.475
    std: 0.075
    min: 0.4
    max: 0.55
    per_seed:
    - 0.55
    - 0.4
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
config_sha: 222003143d7940ae
config:
  n_timesteps: 1000000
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
  stop_when:
    evaluations: 3
    minutes: 75.0
  demos:
    dataset: adroit-door/dapg-human-v0
    share: 0.5
    bc_steps: 5000
    critic_warmup_steps: 0
    bc_steps_per_update: 0
  batch_size: 256
  learning_starts: 5000
demonstrations:
  dataset: adroit-door/dapg-human-v0
  episodes: 25
  steps: 6704
  mean_return: 790.78
  success_rate: 0.24
  source: DAPG human demonstrations (door-v0_demos.pickle), as recorded
