task: breakout
algo: ppo
seed: 0
steps: 2000896
status: finished
record: hyperparams/records/breakout.ppo.yml
config_sha: d653a56b5cfe614e
record_median_seed: 0
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 41.46
  std_return: 14.2031
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 0.46
  seconds: 5019.6
model_zip: data without _last_obs, observation_space (large pickles zoo never reads);
  load it with zoo (api.load)
train_states: 'networks without their optimiser states (Adam''s moments): fine-tuning
  starts Adam afresh'
weights: float16 in model.zip and policy.onnx, computed in float32 (zoo.deploy.half);
  the fresh evaluation is of these weights
shipped: '2026-12-24'
rebuilt: '2026-12-24'
files:
  config.yml:
    bytes: 486
    sha256: 62e84e393fc6326f67bd8cf75628249038632ce70fe346b568b3da7e95c111fb
  meta.yml:
    bytes: 395
    sha256: e7440c702a61b37d6fafdbe27204db33193ec62ac6348af288c4ff889cfbc1b2
  command.txt:
    bytes: 115
    sha256: 0187d72dc2ddd29aea57a5ff84f201d17d11c280386ed06268cdfbdca573c2c1
  status.yml:
    bytes: 307
    sha256: 731c541bbed4caa7fdd79d94c9f2c44bc54f5db7b0ac86f1a021209157a4b3f5
  evaluations.csv:
    bytes: 981
    sha256: f4cadc626f8fb5f338bce3d8970913488974f26569dc4a8b493f5843261a799f
  model.zip:
    bytes: 3127514
    sha256: cb592fabc35cf2938f0a608c4054b65a387754f32b77c6afef7046caaed043c1
  policy.onnx:
    bytes: 3378071
    sha256: 84612da49edc15a6ecce51ac011d1eacb2bf9b4b1117c0acd74af4d8e3fad5cc
  policy.json:
    bytes: 774
    sha256: aafb37815c9a76240545bb14786a7bd28183d92bf2c00d37883d70c1f967adf9
