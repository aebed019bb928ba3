task: pong
algo: ppo
seed: 0
steps: 2000120
status: finished
record: hyperparams/records/pong.ppo.yml
config_sha: d653a56b5cfe614e
record_median_seed: 0
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 8.28
  std_return: 16.0574
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 0.46
  seconds: 6346.08
  resumed_at_steps:
  - 25040
  - 403696
  - 988408
model_zip: data without _last_obs, observation_space (large pickles zoo never reads);
  load it with zoo (api.load)
train_states: 'networks without their optimiser states (Adam''s moments): fine-tuning
  starts Adam afresh'
weights: float16 in model.zip and policy.onnx, computed in float32 (zoo.deploy.half);
  the fresh evaluation is of these weights
shipped: '2026-12-24'
files:
  config.yml:
    bytes: 482
    sha256: 6f313eba0550ebf2d811db96b58a68311fa849e12f0ec03eb6100d9c4d803ba2
  meta.yml:
    bytes: 395
    sha256: e205a45d39ac1244e3193c87346fbc1d6fd9a2534e32835da37004bd7ddcbb53
  command.txt:
    bytes: 460
    sha256: 221d9742aff791a5c6c3256afbbe96328467a27f79bc818b0f9c95d1f8820c27
  status.yml:
    bytes: 307
    sha256: a3c49448223ca1997f1751b0094aaf7f15e81ad7b04373f522a67c0d4db80083
  evaluations.csv:
    bytes: 908
    sha256: 04f7e63b4a297805a9c7fdbd2433a3fb86a50c10e41017d88a01bc0d81fd12b6
  model.zip:
    bytes: 3127840
    sha256: 7de70d1e8c9fb5b393267a48bcb200ec44350e16c0c31a90e64c3abbafb82793
  policy.onnx:
    bytes: 3380127
    sha256: 63dab9528f807228a75ae3794ed73e4a0e8118cdc7136c282600d053824e5e1d
  policy.json:
    bytes: 766
    sha256: 857b063a8f9f766da29a789c69008b239eebebac83ef9587e14fc7e548dc9c20
