# RL Zoo 2.9 ships FetchReach only as FetchReach-v1 in its retired her.yml format (model_class,
# online_sampling). These are the same hyperparameters in its current format, for FetchReach-v4.
FetchReach-v4:
  n_timesteps: !!float 20000
  policy: 'MultiInputPolicy'
  buffer_size: 1000000
  ent_coef: 'auto'
  batch_size: 256
  gamma: 0.95
  learning_rate: 0.001
  learning_starts: 1000
  normalize: True
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
