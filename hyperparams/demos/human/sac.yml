# adroit-door with demonstrations, human protocol: DAPG's 25 human demonstrations, as recorded
# (make demos writes the dataset). Use with: zoo train adroit-door --config-dir hyperparams/demos/human
# Not yet validated. Measured so far (AMD EPYC family 26, one pinned core, 150k steps in 17 min):
# fresh success 0.05-0.15 from 40k steps on, as the from-scratch recipe at the same steps (0.10-0.15).
adroit-door:
  n_timesteps: !!float 5e5
  policy: MlpPolicy
  learning_starts: 5000
  batch_size: 256
  policy_kwargs: {net_arch: [256, 256], layer_norm: true}
  eval_freq: 10000
  eval_episodes: 20
  backend: sbx
  demos: {dataset: adroit-door/dapg-human-v0, share: 0.5, bc_steps: 5000}
