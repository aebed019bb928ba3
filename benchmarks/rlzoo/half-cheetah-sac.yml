# RL Zoo 2.9's SAC config for HalfCheetah-v4 (its MuJoCo defaults), for the v5 env this suite runs.
HalfCheetah-v5:
  n_timesteps: !!float 1e6
  policy: 'MlpPolicy'
  learning_starts: 10000
