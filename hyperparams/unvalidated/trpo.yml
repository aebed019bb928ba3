# NOT YET VALIDATED: no run of these configs is recorded on this suite (README: "Not validated yet").
# A config moves up to hyperparams/trpo.yml with its record (make bench-learn).
# TRPO (sb3-contrib). Sources: RL Zoo hyperparams/trpo.yml (CartPole-v1, MuJoCo).


half-cheetah: &mujoco
  n_timesteps: !!float 1e6
  policy: MlpPolicy
  normalize: true
  n_envs: 2
  n_steps: 1024
  batch_size: 128
  gamma: 0.99
  gae_lambda: 0.95
  sub_sampling_factor: 1
  n_critic_updates: 20
  learning_rate: !!float 1e-3
  eval_freq: 25000

hopper: *mujoco
walker: *mujoco
