task: cartpole
algo: trpo
seed: 1
steps: 100352
status: finished
record: hyperparams/records/cartpole.trpo.yml
config_sha: 1b80858168ebd3f8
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
  others_busy_cpus: 1.03
  seconds: 42.404
shipped: '2026-12-22'
files:
  config.yml:
    bytes: 462
    sha256: 048fd0e676042f35888d91e650175b0ebf01620145bbb0a3a94121db0525c02a
  meta.yml:
    bytes: 398
    sha256: 8390ec2fea937ae37abf9a3b6e25af1a9dbe2b601e5d5ff0712d7acaaf8273cf
  command.txt:
    bytes: 74
    sha256: 2b98cfbc43eee6cd5eb358e415c23f59dbca48b09bfb4cac1bffdde71761ee3a
  status.yml:
    bytes: 296
    sha256: 52ddb92e81da39e791cca0d526dbc0b529f1116dcb7da8b7b7b28b521d8dc88b
  evaluations.csv:
    bytes: 399
    sha256: d9d4e194577dacccdc8f5a315d54e89bc3612c314e694bb43a7ba81169c6386a
  model.zip:
    bytes: 99729
    sha256: df4f51ee3f1836415e2fd0e80e21f5a22cdb8f0dbcaf3553da12b15d1f5f7b5c
  policy.onnx:
    bytes: 20544
    sha256: 2e28d0c6e45684fe9f68936a97c687c9bb05dc97b5d08fe541c8485fd976c037
  policy.json:
    bytes: 637
    sha256: 56c7cd974b8bd36de23c6aceaee0696f81f2ed5ccaba4c865d68a7c59034f3a5
