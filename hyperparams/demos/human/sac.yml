# adroit-door with demonstrations, human protocol: DAPG's 25 human demonstrations, as recorded
# (make demos writes the dataset). Use with: zoo train adroit-door --config-dir hyperparams/demos/human
# Record in hyperparams/records/demos/human/: fresh success 0.55 and 0.40 at 342k-345k steps (75 min
# a seed, each pinned to one core beside another run, AMD EPYC family 26), below the 0.8 target. The
# demonstrations bring the rise forward (periodic 0.60-0.65 at 110k-120k steps on seed 0, where from
# scratch had 0.10-0.15 at 125k), and by 340k from scratch is as far (docs/demonstrations.md). Cloning
# the 25 human episodes alone reaches 0.00; the expert recipe's cloning while learning is untried here.
adroit-door:
  n_timesteps: !!float 1e6
  stop_when: {minutes: 75}
  policy: MlpPolicy
  learning_starts: 5000
  batch_size: 256
  policy_kwargs: {net_arch: [256, 256], layer_norm: true}
  eval_freq: 10000
  eval_episodes: 20
  backend: sbx
  demos: {dataset: adroit-door/dapg-human-v0, share: 0.5, bc_steps: 5000}
