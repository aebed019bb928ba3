# TRPO (sb3-contrib). Sources: RL Zoo hyperparams/trpo.yml (CartPole-v1, MuJoCo).

cartpole:
  n_timesteps: !!float 1e5
  policy: MlpPolicy
  n_envs: 2
  n_steps: 512
  batch_size: 512
  n_critic_updates: 20
  cg_max_steps: 15
  learning_rate: !!float 1e-3
  gamma: 0.99
  gae_lambda: 0.95
  eval_freq: 10000

inverted-pendulum:
  n_timesteps: !!float 1e5
  policy: MlpPolicy
  normalize: true
  n_envs: 2
  n_steps: 1024
  batch_size: 128
  eval_freq: 10000
