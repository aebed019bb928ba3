# RL Zoo 2.9 ships its Fetch recipes only for FetchPush-v1 in the retired format (online_sampling) of
# hyperparams/tqc.yml. These are the same hyperparameters in its current format, for FetchPush-v4:
# TQC + HER, 3x512 nets, 2 critics, batches of 2,048, one update per env step (TQC's defaults).
FetchPush-v4:
  n_timesteps: !!float 1e6
  policy: 'MultiInputPolicy'
  buffer_size: 1000000
  batch_size: 2048
  gamma: 0.95
  learning_rate: !!float 1e-3
  tau: 0.05
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  policy_kwargs: "dict(net_arch=[512, 512, 512], n_critics=2)"
