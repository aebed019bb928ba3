task: fetch-push
algo: sac
seed: 2
steps: 300000
status: finished
record: hyperparams/records/fetch-push.sac.yml
config_sha: 1ca2e20f34a7e5e9
record_median_seed: 2
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: -10.3
  std_return: 5.1118
  success_rate: 1.0
trained_on:
  cpu: AMD EPYC (family 25, model 1; avx2)
  cpus: 2
  others_busy_cpus: 1.25
  seconds: 3287.71
  resumed_at_steps:
  - 275812
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-22'
rebuilt: '2026-12-22'
files:
  config.yml:
    bytes: 778
    sha256: 084900513a823b39776542e7fde646b5ac99a463cc88126e4769fd20ef027138
  meta.yml:
    bytes: 398
    sha256: eec953dc930a4fe3bfbba34e0831b2aac0fb3c8cadaba9b0d92f63179288c3ee
  command.txt:
    bytes: 231
    sha256: beec87cc9a41451b45542506ba5f7851d6d1d7dd51fe51453afdaf51f4d63e04
  status.yml:
    bytes: 277
    sha256: 4ee7d0475df8043a3c32adca38748e5907a76641bb7d0ee0d619e6265d20ae6b
  evaluations.csv:
    bytes: 840
    sha256: a831d4f84cb452b984a8f66b62767c8d5cb2158548ad95ceb0aa993df59808b2
  model.zip:
    bytes: 866184
    sha256: 06baee967237772bd6aa5734ca0c32ddeb4d26c14c1b439182c6e036ce947a85
  vecnormalize.npz:
    bytes: 4996
    sha256: da12493c17f0ad8f3c587677865891531cd31b7128dc832049c51cdbe04318e7
  policy.onnx:
    bytes: 304085
    sha256: 8d8b398a92a72b52ffb76063dac14d2f6182bc30cb109b540b7aeee4bb3dc2f2
  policy.json:
    bytes: 1137
    sha256: 17717dd9afef03ca20dce4f5c96ee9b74d1f5291ae382c656fe0245d00f05f42
