# NOT YET VALIDATED: no run of these configs is recorded on this suite (README: "Not validated yet").
# A config moves up to hyperparams/sac.yml with its record (make bench-learn).
# SAC (stable-baselines3). Sources: RL Zoo hyperparams/sac.yml (MuJoCo, robotics with HER).
# Goal-conditioned tasks (Fetch, Shadow hand) learn from sparse rewards with HER, on observations
# normalised by running statistics (as in Plappert et al. 2018).

inverted-pendulum:
  n_timesteps: !!float 5e4
  policy: MlpPolicy
  learning_starts: 1000
  eval_freq: 5000

# The Fetch recipe of hyperparams/sac.yml (SBX, 4 envs, 2x256, batch 512, updates_per_step 0.25),
# not yet run on the hand (hyperparams/tqc.yml holds its validated TQC recipe).
hand-manipulate:
  n_timesteps: 500000
  policy: MultiInputPolicy
  n_envs: 4
  normalize: {norm_obs: true, norm_reward: false}
  buffer_size: 1000000
  batch_size: 512
  updates_per_step: 0.25
  gamma: 0.95
  learning_rate: !!float 1e-3
  learning_starts: 1000
  tau: 0.05
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: {n_sampled_goal: 4, goal_selection_strategy: future}
  policy_kwargs: {net_arch: [256, 256]}
  eval_freq: 20000
  eval_episodes: 20
  backend: sbx
