task: cartpole
algo: dqn
seed: 1
steps: 50176
status: finished
record: hyperparams/records/cartpole.dqn.yml
config_sha: c7fe93764145d858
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
  others_busy_cpus: 1.01
  seconds: 86.893
shipped: '2026-12-22'
files:
  config.yml:
    bytes: 588
    sha256: 778c762ad8662baae81516190572c566dae61c3115ed25c2c0d582019d3cec72
  meta.yml:
    bytes: 398
    sha256: 927b5cd03579c2a955abf83797ed0ec714b797319ac83a5ded755984b4ba2f92
  command.txt:
    bytes: 73
    sha256: 11c023ed03d92d64f9ef5f805deed8e64a34169bb50016ef489cace98ad1aaf4
  status.yml:
    bytes: 274
    sha256: 6d50e15831b34f140213148cc3209f302efe85f387d841109bd8eadd89cc45b0
  evaluations.csv:
    bytes: 482
    sha256: f1475b1cdb48b88b01c8a18aaf6b861da49ef7a6c1340d8f668d72e1a410c463
  model.zip:
    bytes: 1107566
    sha256: fc37efbfac6428155afb6d7037a2389a707308c73dca9d3be27f1a65277184ce
  policy.onnx:
    bytes: 272274
    sha256: ce901e021e2f8a6fbda5a45cbf93eb907406562bfb403db216a3f5cef5962106
  policy.json:
    bytes: 634
    sha256: 5239a21573a2c2044c8ac9f53d449b608383898db86981202faaabe1e1d59d75
