task: cartpole
algo: ppo
command: make bench-learn TASK=cartpole ALGO=ppo SEEDS=5
seeds:
- 0
- 1
- 2
- 4
- 3
budget_steps: 100000
full_budget: true
steps_trained:
  mean: 22000.0
  std: 4000.0
  min: 20000
  max: 30000
  per_seed:
  - 20000
  - 20000
  - 20000
  - 20000
  - 30000
stopped_when: mean_return >= 500 in 2 evaluations in a row
wall_s:
  mean: 14.44
  std: 4.2758
  min: 6.7
  max: 18.4
  per_seed:
  - 17.3
  - 16.8
  - 18.4
  - 6.7
  - 13.0
machine_share:
  others_busy_cpus:
  - 1.57
  - 1.57
  - 1.58
  - 1.58
  - 1.64
  seeds: seeds 0, 1, 2, 4, 3 sharing it with other jobs
  core_gflops:
  - null
  - null
  - null
  - null
  - null
  cpu:
  - AMD EPYC (family 25, model 1; avx2)
  - AMD EPYC (family 25, model 1; avx2)
  - AMD EPYC (family 25, model 1; avx2)
  - AMD EPYC (family 26, model 2; avx512f)
  - AMD EPYC (family 26, model 2; avx512f)
trained: by this command, one seed after another; then seed 4 from finished runs (20261224-071357-s4);
  wall-clock from each run's start to its end; then seed 3 from finished runs (20261224-071357-s3);
  wall-clock from each run's start to its end
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 500.0
    std: 0.0
    min: 500.0
    max: 500.0
    per_seed:
    - 500.0
    - 500.0
    - 500.0
    - 500.0
    - 500.0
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
config_sha: ebe9fd4c0e353ede
config:
  n_timesteps: 100000
  policy: MlpPolicy
  n_envs: 8
  normalize: false
  policy_kwargs: {}
  env_kwargs: {}
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 10000
  eval_episodes: 10
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  device: auto
  backend: sb3
  stop_when:
    mean_return: 500.0
    evaluations: 2
  learning_rate: 0.0026
  n_steps: 64
  batch_size: 128
  n_epochs: 10
  gamma: 0.983
  gae_lambda: 0.965
  clip_range: 0.2
  ent_coef: 0.0
