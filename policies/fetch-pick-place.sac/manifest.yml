task: fetch-pick-place
algo: sac
seed: 1
steps: 500000
status: finished
record: hyperparams/records/fetch-pick-place.sac.yml
config_sha: d68e165ff2ff14b8
record_median_seed: 1
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: -7.8
  std_return: 4.2988
  success_rate: 1.0
trained_on:
  cpu: AMD EPYC (family 25, model 1; avx2)
  cpus: 2
  others_busy_cpus: 1.33
  seconds: 5232.58
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-22'
rebuilt: '2026-12-22'
files:
  config.yml:
    bytes: 782
    sha256: 75e83c3b200b3265a799227931fae69739b8d07b95ec046080d546e5df6d0d04
  meta.yml:
    bytes: 398
    sha256: bdf2ec4e5d91f6df05e54de0be30766bf86f14790cc940b7051fe9c0231ff1c8
  command.txt:
    bytes: 109
    sha256: 4462089fe65901e11dd43b239487f550433c5e2483d58db22d7ee5723fc7a73a
  status.yml:
    bytes: 301
    sha256: 85afabfd9d7f4893c49ed30b153932a3ad34c719a4f49cc3ec160ff24fb2bfb0
  evaluations.csv:
    bytes: 1265
    sha256: 0608c498e0452f67b819e18dd28085daa7c8e92d349f46474c83f4bf4ea9ab59
  model.zip:
    bytes: 859231
    sha256: 9fac0fd527c3a3b5e25cd043ea54804b98c4d38f48cd56be5060a84b36395543
  vecnormalize.npz:
    bytes: 4996
    sha256: 3b031d9d240ff7538f622254c319b9a248d1230962240afd266daec17471f5f0
  policy.onnx:
    bytes: 304085
    sha256: e36a767a7d66647d3d54d6ed24ac7e10d36f64c32de1e06b868e6f5bf56ca4a8
  policy.json:
    bytes: 1175
    sha256: df767abbe45f45201fe5ef7b9c8a41f64d6ee9757622a57631ac527020795ef0
