task: cartpole
algo: ppo
seed: 1
steps: 20000
status: finished
record: hyperparams/records/cartpole.ppo.yml
config_sha: ebe9fd4c0e353ede
record_median_seed: 1
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 500.0
  std_return: 0.0
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 25, model 1; avx2)
  cpus: 2
  others_busy_cpus: 1.0
  seconds: 7.651
shipped: '2026-12-22'
files:
  config.yml:
    bytes: 525
    sha256: 70d28c0fa19e12ec2f75f67cdfd5dc07651670503125f39cfe242724b1fc5578
  meta.yml:
    bytes: 398
    sha256: 3bb5b90dcaf78b1e9c37d72b17fcc658a139754dc2518c0fa055ee9b8a142d99
  command.txt:
    bytes: 73
    sha256: c68fb0654e0020b26efc9b7461e75b79e05bc0b3e8e4577a8c217f78ddc1d8af
  status.yml:
    bytes: 325
    sha256: b05671fb4aff99a7fb75b68932c51a0b38fa9de1d46f079119f2d16823404611
  evaluations.csv:
    bytes: 131
    sha256: 8b1c5e46150d4349abf9341e8036918db452923aef05a16332d19e9b4d685329
  model.zip:
    bytes: 141276
    sha256: 6a5e57aa66882a3d271e8e0f28473e832541b0b236ad59639aab07e48de345af
  policy.onnx:
    bytes: 20544
    sha256: c24d6eb1e5783da30132d646b39561a606f17b652f8b97f3b176c04084b544e5
  policy.json:
    bytes: 634
    sha256: 0cefa4e9fdce2d7aff2d6ba140e810d3193a8a2cff749a89b29e4c140dd71466
