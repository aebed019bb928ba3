# SAC (stable-baselines3). Sources: RL Zoo hyperparams/sac.yml (MuJoCo, robotics with HER).
# Goal-conditioned tasks (Fetch, Shadow hand) learn from sparse rewards with HER, on observations
# normalised by running statistics (as in Plappert et al. 2018).

# The JAX backend, its updates chunked: 64 env steps, then 64 updates in one compiled loop (the same
# one update per env step as RL Zoo's settings; 1.25x SBX's updates/s and 1.6x SB3's at this 256x256
# network on this CPU, benchmarks/update_rate.py); 1M is a whole number of chunks
half-cheetah:
  n_timesteps: !!float 1e6
  policy: MlpPolicy
  learning_starts: 10000
  train_freq: 64
  gradient_steps: 64
  eval_freq: 25000
  backend: sbx

# RL Zoo's settings on the JAX backend, one update per env step: validated at 300k steps of the 1M
# (README, results table)
hopper: &mujoco
  n_timesteps: !!float 1e6
  policy: MlpPolicy
  learning_starts: 10000
  eval_freq: 25000
  backend: sbx

walker: *mujoco

ant: *mujoco

humanoid:
  <<: *mujoco
  n_timesteps: !!float 2e6

# dm_control on the JAX backend (SBX), as half-cheetah
cartpole-swingup:
  n_timesteps: !!float 1e5
  policy: MlpPolicy
  learning_starts: 5000
  batch_size: 256
  eval_freq: 10000
  backend: sbx

# dm_control at the protocol of the published state-based numbers (MR.Q, TD-MPC2's SAC baseline):
# each action held for 2 simulator steps, 500k decisions (1M simulator steps), returns on the task's
# own 0-1,000 scale; validated at 500k (README, results table; published beside it at the same budget)
walker-walk: &dmc
  policy: MlpPolicy
  env_kwargs: {action_repeat: 2}
  learning_starts: 5000
  batch_size: 256
  eval_freq: 10000
  backend: sbx
  n_timesteps: !!float 5e5

cheetah-run: *dmc

# Adroit (dense v1 rewards, no demonstrations): RL Zoo's MuJoCo SAC settings on the JAX backend (SBX),
# one update of 256 per env step, 500k steps (80 min - 2 h 25 min a seed pinned to one core beside
# another run), success on 20 episodes every 25k steps. Validated at 500k (README, results table):
# door reaches fresh success 0.80 and 0.95 (two seeds); hammer stays at 0 and relocate at 0 (they
# need more than SAC from scratch finds in 500k steps); pen reaches 0.10 and 0.15
adroit-door: &adroit
  n_timesteps: !!float 5e5
  policy: MlpPolicy
  learning_starts: 10000
  batch_size: 256
  policy_kwargs: {net_arch: [256, 256]}
  eval_freq: 25000
  eval_episodes: 20
  backend: sbx

adroit-hammer: *adroit

adroit-pen: *adroit

adroit-relocate: *adroit

fetch-reach:
  n_timesteps: !!float 1e4
  policy: MultiInputPolicy
  normalize: {norm_obs: true, norm_reward: false}
  buffer_size: 1000000
  batch_size: 256
  gamma: 0.95
  learning_rate: !!float 1e-3
  learning_starts: 1000
  tau: 0.05
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: {n_sampled_goal: 4, goal_selection_strategy: future}
  policy_kwargs: {net_arch: [64, 64]}
  torch_threads: 1
  eval_freq: 1000
  # every seed of the record before this setting reached success 1.0 at 3k steps and kept it to 10k
  stop_when: {success_rate: 1.0, evaluations: 3}

# The HER recipe for this CPU: SBX (JAX), 4 envs, 2x256 nets, batches of 512 at a quarter update per
# env step (updates_per_step: 0.25), where RL Zoo's TQC recipe makes one update of 2,048 per step on
# 3x512 nets (about 30x the gradient work per env step). Plappert et al.'s HER settings otherwise:
# lr 1e-3, tau 0.05, future strategy with k = 4; gamma 0.95 as RL Zoo's Fetch configs.
fetch-slide: &her-cpu
  n_timesteps: 800000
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

fetch-pick-place:
  <<: *her-cpu
  n_timesteps: 500000
  # half of the training episodes begin with the block held in the gripper (the HER paper's device for
  # this task; evaluation episodes always start with it on the table): 0.8 at 200k and 280k steps on
  # seeds 0 and 1 (seed 1 alone: 36 min), fresh 1.00 on both, where the plain recipe plateaued near
  # 0.6 with its targets above 15 cm never reached (README, flagship)
  env_kwargs: {grasp_start: 0.5}

hand-reach:
  <<: *her-cpu
  n_timesteps: 300000
  # the sparse reward minus 10 per metre between fingertips and targets (the task's distance_reward
  # option, relabelled by HER): 0.75 at 60k on 3 seeds where the sparse recipe had 0 to 60k, fresh
  # 0.90-0.95 at 300k against its 0.70-0.95 (4th seed alone: 0.95 in 24 min); thumb-ring goals, learned
  # last, 0.24-0.79 (README, flagship)
  env_kwargs: {distance_reward: 10.0}

fetch-push:
  <<: *her-cpu
  n_timesteps: 300000
  # LayerNorm in the critics (as mrl and DroQ use): seed 1, which the plain recipe left at 0.35
  # after 400k steps, reached 0.9 at 120k; 0.95-1.0 on every seed at 300k (README, flagship)
  policy_kwargs: {net_arch: [256, 256], layer_norm: true}
