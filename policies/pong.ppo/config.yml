task: pong
algo: ppo
seed: 0
hyperparams:
  n_timesteps: 2000000
  policy: CnnPolicy
  n_envs: 8
  normalize: false
  policy_kwargs: {}
  env_kwargs:
    protocol: noframeskip-v4
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 100000
  eval_episodes: 5
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  device: auto
  backend: sb3
  learning_rate: lin_2.5e-4
  n_steps: 128
  batch_size: 256
  n_epochs: 4
  clip_range: lin_0.1
  ent_coef: 0.01
  vf_coef: 0.5
