task: hand-manipulate
algo: tqc
seed: 0
steps: 1000004
status: finished
record: hyperparams/records/hand-manipulate.tqc.yml
config_sha: 1c7569d59d176836
record_median_seed: 0
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: -75.4582
  std_return: 89.4652
  success_rate: 0.86
trained_on:
  cpu: AMD EPYC (family 25, model 1; avx2)
  cpus: 2
  others_busy_cpus: 1.2
  seconds: 11890.9
  resumed_at_steps:
  - 706964
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-22'
rebuilt: '2026-12-22'
files:
  config.yml:
    bytes: 813
    sha256: 05dabaf5855d8f346e9a7804f690ca8313ce6259fecd40618eb7278195dd1bb6
  meta.yml:
    bytes: 398
    sha256: 06c228824be297fd2bb974ecc220ed1bad785a052adbb1cd53bac27d15ffa208
  command.txt:
    bytes: 243
    sha256: 7d00efa6a5cc5f7fb82b5995bab178f4acdcb8acb0832ea050ddae57700c17ca
  status.yml:
    bytes: 302
    sha256: f667226c6dbd3808953e4958f7f9d05887018f02ec91d71ca120919bbe4cfe89
  evaluations.csv:
    bytes: 2492
    sha256: 4d1045fb8409148e7c926013c10b69a7408b809126552a0c34622bb9d9b6f4f3
  model.zip:
    bytes: 1835839
    sha256: 56b0f38a4adb04a31992d29fbae811bf83ecd33003e81b9e0e7e6b0a9c868a0f
  vecnormalize.npz:
    bytes: 5700
    sha256: 40612fbe0c9b5a30124df54823efb23adb196a1cff87fd0534ea5c262f3369a6
  policy.onnx:
    bytes: 629571
    sha256: 87c8186dea98ab6e84172862dc58b7214f84a42c465aaecbb683e6dc72e2a392
  policy.json:
    bytes: 1547
    sha256: ad7cd86a3ae53e5333ec04100bbc50e0ccb4793fd6d044eba75c9b98093871de
