task: cartpole
algo: ppo
command: make bench-learn TASK=cartpole ALGO=ppo SEEDS=3
seeds:
- 0
- 1
- 2
budget_steps: 100000
full_budget: true
steps_trained:
  mean: 60000.0
  std: 8164.9658
  min: 50000
  max: 70000
  per_seed:
  - 70000
  - 60000
  - 50000
stopped_when: mean_return >= 500 in 2 evaluations in a row
wall_s:
  mean: 32.6333
  std: 8.6581
  min: 24.8
  max: 44.7
  per_seed:
  - 44.7
  - 28.4
  - 24.8
trained: by this command, one seed after another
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
config_sha: 1dbb6687c79170d5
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
  learning_rate: lin_0.001
  n_steps: 32
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.8
  clip_range: lin_0.2
  ent_coef: 0.0
