task: maze
algo: policy-iteration
command: make bench-learn TASK=maze ALGO=policy-iteration SEEDS=3
seeds:
- 0
- 1
- 2
budget_steps: 1
full_budget: true
wall_s:
  mean: 23.6667
  std: 0.3771
  min: 23.4
  max: 24.2
  per_seed:
  - 23.4
  - 23.4
  - 24.2
trained: by this command, one seed after another
fresh_evaluation:
  episodes: 20
  seeds: 100000 + training seed
  deterministic: true
  return:
    mean: -8.0
    std: 0.0
    min: -8.0
    max: -8.0
    per_seed:
    - -8.0
    - -8.0
    - -8.0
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
date: '2026-12-13'
config_sha: 56608c971d38b873
config:
  n_timesteps: 1
  alpha: 0.5
  n: 3
  lam: 0.8
  exploration:
    kind: decay
    epsilon: 1.0
    epsilon_final: 0.0
    decay_fraction: 0.7
    temperature: 1.0
  eval_freq: 5000
  eval_episodes: 10
