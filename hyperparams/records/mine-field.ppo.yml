task: mine-field
algo: ppo
command: make bench-learn TASK=mine-field ALGO=ppo SEEDS=3
seeds:
- 0
- 1
- 2
budget_steps: 200000
full_budget: true
steps_trained:
  mean: 143333.3333
  std: 16996.7317
  min: 120000
  max: 160000
  per_seed:
  - 120000
  - 150000
  - 160000
stopped_when: mean_return >= 93 in 2 evaluations in a row
wall_s:
  mean: 37.8333
  std: 2.6512
  min: 34.1
  max: 40.0
  per_seed:
  - 34.1
  - 39.4
  - 40.0
machine_share:
  others_busy_cpus:
  - 0.01
  - 0.01
  - 0.01
  seeds: seeds 0, 1, 2 with the machine to itself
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
config_sha: e83f91edefccaf77
config:
  n_timesteps: 200000
  policy: MlpPolicy
  n_envs: 8
  normalize: false
  policy_kwargs:
    net_arch:
      pi:
      - 64
      - 64
      vf:
      - 64
      - 64
  env_kwargs: {}
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 10000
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
  learning_rate: lin_1e-3
  n_steps: 128
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  ent_coef: 0.1
