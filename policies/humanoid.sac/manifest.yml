task: humanoid
algo: sac
seed: 1
steps: 300000
status: finished
record: hyperparams/records/humanoid.sac.yml
config_sha: 106a761a70f3020f
record_median_seed: 1
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 4313.9791
  std_return: 1359.2484
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 25, model 1; avx2)
  cpus: 2
  others_busy_cpus: 1.36
  seconds: 10706.1
  resumed_at_steps:
  - 26825
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-22'
files:
  config.yml:
    bytes: 406
    sha256: 33b34a2082e11d956f974161ae07d2948ca911640c5e553d45dd0e69552f6eba
  meta.yml:
    bytes: 398
    sha256: 95084ada68eabbaa898a3d024107474e62cc083f2ceaa3fc36f89498f053f1ab
  command.txt:
    bytes: 215
    sha256: 43ad8f5ad4ac309f099aed6e88c7337dacd8de74c033b80ef036ebe78a4b5f60
  status.yml:
    bytes: 304
    sha256: 097275422a2698c46e601351ec0abeb5aca423a43ce863f54f614861566079c2
  evaluations.csv:
    bytes: 738
    sha256: 99a4ed3af0b795c59fb0e96c8c091ae57fdb89de6323f7d607df09a95989a975
  model.zip:
    bytes: 1821452
    sha256: 0e456d7ed6aca56d072a1a7c8dac1b700194cc867d8980e667a2a70e64f663e1
  policy.onnx:
    bytes: 639812
    sha256: 00f584a1cd9d91fc2f1da5ac309b62612dff6d75e93d2a6d7259b357b649d753
  policy.json:
    bytes: 1647
    sha256: a2c2332fbe2ad11920c8dddaa359fdbf7b4816ca3349954356e05af6cf7767d7
