# NOT YET VALIDATED: no run of these configs is recorded on this suite (README: "Not validated yet").
# A config moves up to hyperparams/tqc.yml with its record (make bench-learn).
# TQC (sb3-contrib). Sources: RL Zoo hyperparams/tqc.yml (MuJoCo, Fetch and Shadow hand with HER).
# hand-manipulate's validated recipe is in hyperparams/tqc.yml; these blocks are not yet run here.

hand-reach: &her
  n_timesteps: !!float 1e6
  policy: MultiInputPolicy
  n_envs: 2
  normalize: {norm_obs: true, norm_reward: false}
  buffer_size: 1000000
  batch_size: 512
  gamma: 0.95
  learning_rate: !!float 1e-3
  learning_starts: 1000
  tau: 0.05
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: {n_sampled_goal: 4, goal_selection_strategy: future}
  policy_kwargs: {net_arch: [256, 256, 256], n_critics: 2}
  eval_freq: 20000
  checkpoint_freq: 50000

fetch-reach:
  <<: *her
  n_timesteps: !!float 1e4
  policy_kwargs: {net_arch: [64, 64], n_critics: 2}
  eval_freq: 1000
fetch-push: *her
fetch-slide: *her
fetch-pick-place: *her

half-cheetah: &mujoco
  n_timesteps: !!float 1e6
  policy: MlpPolicy
  learning_starts: 10000
  eval_freq: 25000

hopper: *mujoco
walker: *mujoco
ant: *mujoco
humanoid:
  <<: *mujoco
  n_timesteps: !!float 2e6

adroit-door: &adroit
  <<: *mujoco
  batch_size: 256
adroit-hammer: *adroit
adroit-pen: *adroit
adroit-relocate: *adroit
