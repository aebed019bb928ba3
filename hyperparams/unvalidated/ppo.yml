# NOT YET VALIDATED: no run of these configs is recorded on this suite (README: "Not validated yet").
# A config moves up to hyperparams/ppo.yml with its record (make bench-learn).
# PPO (stable-baselines3). One block per task, RL Zoo layout; `lin_X` decays linearly from X to 0.
# Sources: RL Zoo hyperparams/ppo.yml (CartPole-v1, MuJoCo v4, Atari), CleanRL ppo_continuous_action.


half-cheetah: &mujoco
  n_timesteps: !!float 1e6
  policy: MlpPolicy
  normalize: true
  n_envs: 1
  n_steps: 512
  batch_size: 64
  gamma: 0.98
  gae_lambda: 0.92
  learning_rate: !!float 2.0633e-05
  ent_coef: 0.000401762
  clip_range: 0.1
  n_epochs: 20
  max_grad_norm: 0.8
  vf_coef: 0.58096
  policy_kwargs: {log_std_init: -2.0, ortho_init: false, activation_fn: relu,
                  net_arch: {pi: [256, 256], vf: [256, 256]}}
  eval_freq: 25000

hopper: &cleanrl
  n_timesteps: !!float 1e6
  policy: MlpPolicy
  normalize: true
  n_envs: 1
  n_steps: 2048
  batch_size: 64
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: lin_0.0003
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5
  eval_freq: 25000

walker: *cleanrl
ant: *cleanrl

humanoid:
  <<: *cleanrl
  n_timesteps: !!float 2e6

cartpole-swingup: &dmc
  <<: *cleanrl
  n_timesteps: !!float 5e5
  n_envs: 4
  n_steps: 1024
  batch_size: 256
  policy_kwargs: {net_arch: {pi: [256, 256], vf: [256, 256]}}

walker-walk:
  <<: *dmc
  n_timesteps: !!float 1e6

cheetah-run:
  <<: *dmc
  n_timesteps: !!float 1e6
