task: mine-field
algo: dqn
seed: 1
steps: 15000
status: finished
record: hyperparams/records/mine-field.dqn.yml
config_sha: eddf61cfe8c39737
record_median_seed: 1
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 93.0
  std_return: 0.0
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 1.61
  seconds: 40.24
shipped: '2026-12-25'
files:
  config.yml:
    bytes: 656
    sha256: 98c875fc633b1bfafbd2443c3bb7a8acbed8816c7641110b709015308ed98fa4
  meta.yml:
    bytes: 395
    sha256: 8641639888ae2fc731e8f2bf00774509db7608f1c4774db7b2bf10d0b9886343
  command.txt:
    bytes: 80
    sha256: 1d3893b2739fcdc90e0294b178e21f1b2c3dd5a2a4a0e3ce6dddf42c4c1f419b
  status.yml:
    bytes: 329
    sha256: 4f6500125099975fafb796ae99261fe25d10d8f812dad1def7ec267501bf37b2
  evaluations.csv:
    bytes: 155
    sha256: 596f7efd826b8e34e4d229ff30541fe2a0300ba988ea6b69874c2fb0f83bee8e
  model.zip:
    bytes: 144039
    sha256: 867ecc0b7a28b90bcd901a92b39440ac97056a3c2c2ff34b67ba61d54ac7a531
  policy.onnx:
    bytes: 45866
    sha256: 02086f018b0cd991e29f1e2eb3bb76b5b19e6110ceb40f2357fca7dbe8c55e25
  policy.json:
    bytes: 627
    sha256: 2c53d71aaa67c01b80e4a180aef0473be067d8e85a09f95b68a83ccb3a87f830
