# The Adroit tasks with demonstrations, expert protocol: 25 episodes of DAPG's trained policy
# (make demos writes the datasets). Use with: zoo train adroit-pen --config-dir hyperparams/demos/expert
# Not yet validated: no record yet.
# The shipped from-scratch recipe (hyperparams/sac.yml), plus: behaviour cloning of the dataset
# first (5,000 steps: by itself fresh success 1.00 door, 1.00 hammer, 0.80 relocate, 0.70 pen over
# 10 episodes), half of every batch from the dataset (RLPD's symmetric sampling) with LayerNorm
# critics (RLPD), updates from 5k steps.
adroit-door: &expert
  n_timesteps: !!float 3e5
  policy: MlpPolicy
  learning_starts: 5000
  batch_size: 256
  policy_kwargs: {net_arch: [256, 256], layer_norm: true}
  eval_freq: 10000
  eval_episodes: 20
  backend: sbx
  demos: {dataset: adroit-door/dapg-expert-v0, share: 0.5, bc_steps: 5000}

adroit-hammer:
  <<: *expert
  demos: {dataset: adroit-hammer/dapg-expert-v0, share: 0.5, bc_steps: 5000}

adroit-pen:
  <<: *expert
  demos: {dataset: adroit-pen/dapg-expert-v0, share: 0.5, bc_steps: 5000}

adroit-relocate:
  <<: *expert
  demos: {dataset: adroit-relocate/dapg-expert-v0, share: 0.5, bc_steps: 5000}
