task: hand-manipulate
algo: tqc
seed: 2
steps: 1538844
status: finished
timed_out: 'time limit: 85 min of wall-clock (stop_when.minutes)'
record: hyperparams/records/hand-manipulate.tqc.yml
config_sha: 6351996ae093e139
record_median_seed: 2
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: -73.8103
  std_return: 68.0266
  success_rate: 0.84
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 0.01
  seconds: 5101.61
  resumed_at_steps:
  - 1000000
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-24'
files:
  config.yml:
    bytes: 838
    sha256: 23ce7e6f965006693f6879e9befebbd30b2dabf7beaa662842044f68dc49a940
  meta.yml:
    bytes: 395
    sha256: 63784694d6d00157916a7d0ef01b790294ccb99bc5dc84961ebda55a3bd6a1f6
  command.txt:
    bytes: 275
    sha256: 5a2c59f9ce663bff8245bd2349bf3a03acbbff13dfbca94896547c6fce04b175
  status.yml:
    bytes: 373
    sha256: 28f8b1c9d556ff82a07f1c927a259c120c0cec03ce80fb4f24c1ee4216a4f154
  evaluations.csv:
    bytes: 3770
    sha256: 39873f4331b3303ac7655d74c54efa68640dc15d4d24e4399be5c5e864a7c7c7
  model.zip:
    bytes: 1835709
    sha256: 8cdbe072bcfc9bc8ba3308953f66cd5a18cb08d40098affa5bceb8c6d557ed64
  vecnormalize.npz:
    bytes: 5792
    sha256: 79a98256a9bb49f0e5bbca0f486dfc4c25fad76007af4115de263596d711ca73
  policy.onnx:
    bytes: 629571
    sha256: 65e4c91d410bfd1b0f1859c896133d29bb9e9974007358a97d228cf66897c378
  policy.json:
    bytes: 1548
    sha256: cfa7564ac70554ab988a719d58842039cb5b679ad7362cd33cfa9e2b990299b7
