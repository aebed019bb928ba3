task: inverted-pendulum
algo: ppo
command: make bench-learn TASK=inverted-pendulum ALGO=ppo SEEDS=3
seeds:
- 0
- 1
- 2
budget_steps: 200000
full_budget: true
steps_trained:
  mean: 60000.0
  std: 0.0
  min: 60000
  max: 60000
  per_seed:
  - 60000
  - 60000
  - 60000
stopped_when: mean_return >= 1000 in 3 evaluations in a row
wall_s:
  mean: 19.0
  std: 1.631
  min: 17.7
  max: 21.3
  per_seed:
  - 21.3
  - 18.0
  - 17.7
trained: by this command, one seed after another
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: 1000.0
    std: 0.0
    min: 1000.0
    max: 1000.0
    per_seed:
    - 1000.0
    - 1000.0
    - 1000.0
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
config_sha: 9157edd104101d23
config:
  n_timesteps: 200000
  policy: MlpPolicy
  n_envs: 4
  normalize: true
  policy_kwargs: {}
  env_kwargs: {}
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 20000
  eval_episodes: 10
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  device: auto
  backend: sb3
  stop_when:
    mean_return: 1000.0
    evaluations: 3
  learning_rate: lin_0.0003
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
