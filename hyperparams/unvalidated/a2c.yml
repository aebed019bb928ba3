# NOT YET VALIDATED: no run of these configs is recorded on this suite (README: "Not validated yet").
# A config moves up to hyperparams/a2c.yml with its record (make bench-learn).
# A2C (stable-baselines3). Sources: RL Zoo hyperparams/a2c.yml (CartPole-v1, Atari).

cartpole:
  n_timesteps: !!float 5e5
  policy: MlpPolicy
  n_envs: 8
  ent_coef: 0.0
  eval_freq: 10000

pong: &atari
  n_timesteps: !!float 1e7
  policy: CnnPolicy
  n_envs: 16
  ent_coef: 0.01
  vf_coef: 0.25
  eval_freq: 100000
  eval_episodes: 5

breakout: *atari
