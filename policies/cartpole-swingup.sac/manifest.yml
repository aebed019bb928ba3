task: cartpole-swingup
algo: sac
seed: 0
steps: 100000
status: finished
record: hyperparams/records/cartpole-swingup.sac.yml
config_sha: eb25cac942b62ce5
record_median_seed: 0
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 855.893
  std_return: 3.7562
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 25, model 1; avx2)
  cpus: 2
  others_busy_cpus: 1.24
  seconds: 1577.28
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-22'
rebuilt: '2026-12-22'
files:
  config.yml:
    bytes: 380
    sha256: 4096d0cc1b17f7105a3d730f5b014ecfb66d731e44e6939005f34560e196e3c4
  meta.yml:
    bytes: 398
    sha256: 77615fbfdc4575478d7a591651ad5804ee922bb69b72c9b4bb8c6d9bc0adac65
  command.txt:
    bytes: 81
    sha256: 4c65c655a6bedb5ea73be6266ca35c1cfb06c72241e667be06f963613cde4a2d
  status.yml:
    bytes: 304
    sha256: 00168359d6d1af814860a3fbbac6a497e5aa34b5fc0db152189afa43d092a664
  evaluations.csv:
    bytes: 597
    sha256: 17e490ff67d05d42e4220e44368859afe2d846b7f8be7b54865ba8eb00c1616b
  model.zip:
    bytes: 771598
    sha256: 5f651d2828f18cc92039cb5507d161a3a92ff584ff62db3e06e408e121f66a64
  policy.onnx:
    bytes: 271998
    sha256: 2ce21af98a59da350abfffaa6b63c74a64e8b1811367968e64d927a19e22636a
  policy.json:
    bytes: 782
    sha256: d6e178ee08d97f51386babbc5aa464c55c2d9ac3b5e8effcc0a2fa310f2b9ceb
