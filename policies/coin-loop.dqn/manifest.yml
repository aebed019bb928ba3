task: coin-loop
algo: dqn
seed: 1
steps: 20000
status: finished
record: hyperparams/records/coin-loop.dqn.yml
config_sha: 9930172030fd137e
record_median_seed: 1
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 1.0
  std_return: 0.0
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 25, model 1; avx2)
  cpus: 2
  others_busy_cpus: 1.04
  seconds: 43.384
shipped: '2026-12-22'
files:
  config.yml:
    bytes: 599
    sha256: 0cd960b0b03a08162925b26df50bfd85d44313541d517666059cbfa67f705005
  meta.yml:
    bytes: 398
    sha256: f91b78d61f70dcfa947fef2ad1167580fa25ad5eb0a75e414242a8754652d6c3
  command.txt:
    bytes: 74
    sha256: 452385c395f36ddab0e53178fa238c6c8f31c99b22cdaf2a2481123065899a3c
  status.yml:
    bytes: 275
    sha256: c12d19c6151e125ae0783305d5a2c4cf44fd0ffa13dda2620d5803caac56e777
  evaluations.csv:
    bytes: 560
    sha256: affe06114959e378bde72d52b9d08b85c68056071aafde2538138286af0f270c
  model.zip:
    bytes: 102321
    sha256: 887f575e560acda370fb9fc9159d60e462056f35f9c9e7579beed23f3391dabb
  policy.onnx:
    bytes: 21544
    sha256: 39b89c6bbd4ac989fa2d9acd3b26e81a1826bfc95a6007929b6ce4ef9e640491
  policy.json:
    bytes: 625
    sha256: 75e538969a8dab22b9781f14cf17fb6d12b606c17fd5277c8a05c1f79ab79a23
