task: fetch-reach
algo: sac
seed: 1
hyperparams:
  n_timesteps: 10000
  policy: MultiInputPolicy
  n_envs: 1
  normalize:
    norm_obs: true
    norm_reward: false
    clip_obs: 10.0
    clip_reward: 10.0
  policy_kwargs:
    net_arch:
    - 64
    - 64
  env_kwargs: {}
  noise_std: 0.1
  vec_env: dummy
  eval_freq: 1000
  eval_episodes: 10
  checkpoint_freq: 100000
  checkpoint_minutes: 10.0
  record_every: 0
  torch_threads: 1
  device: auto
  backend: sb3
  stop_when:
    success_rate: 1.0
    evaluations: 3
  learning_rate: 0.001
  batch_size: 256
  gamma: 0.95
  buffer_size: 1000000
  learning_starts: 1000
  tau: 0.05
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs:
    n_sampled_goal: 4
    goal_selection_strategy: future
