# NOT YET VALIDATED: no run of these configs is recorded on this suite (README: "Not validated yet").
# A config moves up to hyperparams/crossq.yml with its record (make bench-learn).
# CrossQ (sb3-contrib; Bhatt et al. 2024: batch-normalised critics, no target network).
# Sources: RL Zoo hyperparams/crossq.yml (MuJoCo).

half-cheetah: &mujoco
  n_timesteps: !!float 1e6
  policy: MlpPolicy
  learning_starts: 5000
  eval_freq: 25000

hopper: *mujoco
walker: *mujoco
ant: *mujoco
humanoid:
  <<: *mujoco
  n_timesteps: !!float 2e6

inverted-pendulum:
  <<: *mujoco
  n_timesteps: !!float 5e4
  learning_starts: 1000
  eval_freq: 5000

cartpole-swingup:
  <<: *mujoco
  n_timesteps: !!float 2e5
  eval_freq: 20000
