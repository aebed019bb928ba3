task: hopper
algo: sac
seed: 0
steps: 300000
status: finished
record: hyperparams/records/hopper.sac.yml
config_sha: 32a03c4f46791365
record_median_seed: 0
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 2087.8271
  std_return: 644.2137
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 25, model 1; avx2)
  cpus: 2
  others_busy_cpus: 1.48
  seconds: 6968.63
  resumed_at_steps:
  - 50001
  - 85162
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-22'
files:
  config.yml:
    bytes: 404
    sha256: 2a4bcf5a73110bb14a87f5ea3bace29b905ca583f7b7230fad68ec309d561e77
  meta.yml:
    bytes: 398
    sha256: ac63655990a9bdc1de635286429d0aa87e84c55a00bd599be08271f25a63ef9f
  command.txt:
    bytes: 336
    sha256: 791404d9bef8216edf5a4c11d7848bf44741cf8f44cefedbb8c5fdd86868f15c
  status.yml:
    bytes: 305
    sha256: 490cf36dce9740bbf125fd346d553b13fa37e2a667277e269e39fd703678fec7
  evaluations.csv:
    bytes: 742
    sha256: b8e576d94627cbb36e56d5b6ecaf545331f8e7623a6193dd9c5193cffb577119
  model.zip:
    bytes: 797387
    sha256: e99a6efb4e40b33298c512711045dfa1b91e31a36b4362180dd4289e4ec4884a
  policy.onnx:
    bytes: 280214
    sha256: d1e856a7d5bc3b7204e55a53877c471a484ba8460d3fc5bb16df7f1928bbce53
  policy.json:
    bytes: 791
    sha256: bc6b69d85d07d2c36d3d80b966569f4bd56cf62b9ace273ba173752ac08ff020
