# The in-hand rotations about all three axes with the sparse reward alone: the shipped recipe of
# hyperparams/tqc.yml (hand-egg, hand-pen, hand-block) with its dense term off (distance_reward: 0),
# every other setting and the budget the same, so each task's record can be set beside the same
# task's sparse recipe (issue 46). Use with
#   zoo train hand-egg --algo tqc --config-dir hyperparams/sparse
# and make its record with
#   ZOO_CONFIG_DIR=hyperparams/sparse RECORDS_DIR=hyperparams/records/sparse python -m benchmarks.learn hand-egg tqc --from-runs RUN...
hand-egg: &sparse
  n_timesteps: !!float 1.5e6
  stop_when: {minutes: 140}
  policy: MultiInputPolicy
  n_envs: 4
  vec_env: subproc
  overlap_updates: true
  normalize: {norm_obs: true, norm_reward: false}
  buffer_size: 1000000
  batch_size: 1024
  updates_per_step: 0.05
  gamma: 0.95
  learning_rate: !!float 1e-3
  learning_starts: 1000
  tau: 0.05
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: {n_sampled_goal: 4, goal_selection_strategy: future}
  policy_kwargs: {net_arch: [256, 256, 256], n_critics: 2}
  env_kwargs: {distance_reward: 0.0}
  eval_freq: 25000
  eval_episodes: 20
  checkpoint_freq: 50000
  backend: sbx
hand-pen: *sparse
hand-block: *sparse
