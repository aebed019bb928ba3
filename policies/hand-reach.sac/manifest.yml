task: hand-reach
algo: sac
seed: 2
steps: 300000
status: finished
record: hyperparams/records/hand-reach.sac.yml
config_sha: 4b2f3ce997cae7a5
record_median_seed: 2
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: -20.3543
  std_return: 23.6267
  success_rate: 0.76
trained_on:
  cpu: AMD EPYC (family 25, model 1; avx2)
  cpus: 2
  others_busy_cpus: 1.26
  seconds: 3250.559
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-22'
rebuilt: '2026-12-22'
files:
  config.yml:
    bytes: 780
    sha256: 7a5f402d6694ac56142c34181645b45c0cd7f8aceff91c9cb57b80acff4a1352
  meta.yml:
    bytes: 398
    sha256: f4519fcf602136581d7b9524fcfe8104ede452f3048c478bfe32940df62b1b87
  command.txt:
    bytes: 102
    sha256: abdb273c501065d8787cb0d9c273d4dc397c334e05a9b6e0c6cff15c0690d805
  status.yml:
    bytes: 303
    sha256: a3bbea8040f4f3713820e4d49b9d401ae5b3b8824ebbdcf2f8b5c43a667a44b7
  evaluations.csv:
    bytes: 974
    sha256: 4c3ef1a28c3a2f4e1964d47e43fc11ed48a08b18e9b3362c6e0aa2b6aa5e639b
  model.zip:
    bytes: 1100308
    sha256: d5478b779b12903f51fbfda1fa2574800e16b5f2a9b904151b12df795035ba2a
  vecnormalize.npz:
    bytes: 5988
    sha256: 03f5d22e1753823a8cd70c493d0cbe859184c4e751bb601f40a3dac8de8bd58e
  policy.onnx:
    bytes: 384649
    sha256: 05516108bbe0abb3d77a94f8630eb194606caf4176f3e3e3e45efc2b156cfd33
  policy.json:
    bytes: 1540
    sha256: d98c37c537bf5da7f1dcce510d033f9f6b2157da25a5da4b2d9e349f0ce1ceeb
