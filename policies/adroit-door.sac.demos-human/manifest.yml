task: adroit-door
algo: sac
seed: 1
steps: 345355
status: finished
timed_out: 'time limit: 75 min of wall-clock (stop_when.minutes)'
variant: demos/human
record: hyperparams/records/demos/human/adroit-door.sac.yml
config_sha: 222003143d7940ae
record_median_seed: 1
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 1551.6547
  std_return: 903.5772
  success_rate: 0.48
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 1.0
  seconds: 4501.88
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-25'
files:
  config.yml:
    bytes: 614
    sha256: b0f7a29731756c269089a10a6f2e93848e326345d1a099c1059eae18625f794e
  meta.yml:
    bytes: 395
    sha256: b454ae9f4f71b52286e7dd1333022b6595d84e9695444d8623296d6824d1462d
  command.txt:
    bytes: 156
    sha256: 66f65be4d3f6f1748f95ba74930d4c89b9622b2053c729a31fa8801fca18ebe2
  status.yml:
    bytes: 373
    sha256: f9d401dc065f5b4df44bd6f4e1607eb4a24baccdf9522824751c935491878e9b
  evaluations.csv:
    bytes: 2119
    sha256: dbc1e6411e1b50a512c168937894e26e4b56f11a3452f48689c1d1a6f2407d41
  model.zip:
    bytes: 977536
    sha256: a8d376c6b4b1fa5388a5083f877ff23b7749288fbdcacb71b260f2397d222e38
  policy.onnx:
    bytes: 334792
    sha256: 30012eb51cc33eafe90d069c65dfdcfb27148dd58aaed14f007ad5cc865bcd14
  policy.json:
    bytes: 1389
    sha256: d17399960172b7b1ea2d8b6e52968f94f156046f5eddb3109d7b5bca4f3e89e4
