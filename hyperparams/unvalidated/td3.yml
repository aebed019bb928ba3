# NOT YET VALIDATED: no run of these configs is recorded on this suite (README: "Not validated yet").
# A config moves up to hyperparams/td3.yml with its record (make bench-learn).
# TD3 (stable-baselines3). Sources: RL Zoo hyperparams/td3.yml (MuJoCo).

half-cheetah: &mujoco
  n_timesteps: !!float 1e6
  policy: MlpPolicy
  learning_starts: 10000
  noise_type: normal
  noise_std: 0.1
  train_freq: 1
  gradient_steps: 1
  learning_rate: !!float 1e-3
  batch_size: 256
  policy_kwargs: {net_arch: [400, 300]}
  eval_freq: 25000

hopper: *mujoco
walker: *mujoco
ant: *mujoco

inverted-pendulum:
  <<: *mujoco
  n_timesteps: !!float 5e4
  learning_starts: 1000
  eval_freq: 5000
