# TQC (sb3-contrib; here on SBX, the JAX backend). Validated configs: each has a record in
# hyperparams/records/. The unvalidated starting points are in unvalidated/tqc.yml.

# The Shadow hand rotating a block about z (HandManipulateBlockRotateZ-v1), sized for a 2-core CPU.
# RL Zoo's TQC + HER recipe (3x512 nets, batches of 2,048, one update per env step) would take days
# here; this one makes one update of 1,024 samples per 20 env steps (updates_per_step 0.05, as
# OpenAI's HER baseline makes few large updates: about 0.01-0.02 per env step of about 4,900 samples)
# on 3x256 nets, with 4 envs to collect. HER future strategy (k = 4), lr 1e-3, tau 0.05, gamma 0.95.
# The envs step in subprocesses while the updates run (vec_env: subproc, overlap_updates), so one run
# uses both cores; it trains for 85 min of wall-clock (stop_when.minutes: the 3M-step budget is not
# reached on a 2-core CPU, where the record's seeds made 1.35M-1.54M steps).
hand-manipulate: &flagship
  n_timesteps: 3000000
  stop_when: {minutes: 85}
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
  # the sparse reward plus the env's own dense one (minus 1 per radian to the target rotation; the
  # task's distance_reward option, relabelled by HER): seeds 0 and 1 passed 0.5 at 475k-550k where the
  # sparse recipe's three seeds had 0.1-0.2 at 500k, fresh 0.75 and 0.85 at the end (record); weights
  # 0.3 and 3.0 rose as early (README, flagship)
  env_kwargs: {distance_reward: 1.0}
  eval_freq: 25000
  eval_episodes: 20
  checkpoint_freq: 50000
  backend: sbx

# The Shadow hand rotating an egg about all three axes (HandManipulateEggRotate-v1): the flagship's
# recipe above unchanged (merged from it), with a budget for the harder target. It trains for 140 min
# of wall-clock or 1.5M steps, whichever comes first (stop_when.minutes: a seed pinned to one core
# beside another run made about 1.4M steps in 140 min; the machine to itself, 1.5M steps end it
# sooner). The pen (HandManipulatePenRotate-v1) and the block (HandManipulateBlockRotateXYZ-v1) take
# the same recipe and budget.
hand-egg: &in-hand
  <<: *flagship
  n_timesteps: !!float 1.5e6
  stop_when: {minutes: 140}
hand-pen: *in-hand
hand-block: *in-hand
