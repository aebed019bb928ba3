# NOT YET VALIDATED: no run of these configs is recorded on this suite (README: "Not validated yet").
# A config moves up to hyperparams/ddpg.yml with its record (make bench-learn).
# DDPG (stable-baselines3) with HER for the Fetch arm. Sources: RL Zoo hyperparams/ddpg.yml,
# Plappert et al. 2018 (DDPG + HER on Fetch and the Shadow hand).

fetch-reach: &her
  n_timesteps: !!float 2e4
  policy: MultiInputPolicy
  normalize: {norm_obs: true, norm_reward: false}
  buffer_size: 1000000
  batch_size: 256
  gamma: 0.95
  learning_rate: !!float 1e-3
  learning_starts: 1000
  tau: 0.05
  noise_type: normal
  noise_std: 0.2
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: {n_sampled_goal: 4, goal_selection_strategy: future}
  policy_kwargs: {net_arch: [256, 256, 256]}
  eval_freq: 2000

fetch-push:
  <<: *her
  n_timesteps: !!float 1e6
  eval_freq: 20000

half-cheetah:
  n_timesteps: !!float 1e6
  policy: MlpPolicy
  learning_starts: 10000
  noise_type: normal
  noise_std: 0.1
  learning_rate: !!float 1e-3
  batch_size: 256
  policy_kwargs: {net_arch: [400, 300]}
  eval_freq: 25000
