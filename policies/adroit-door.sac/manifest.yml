task: adroit-door
algo: sac
seed: 0
steps: 500000
status: finished
record: hyperparams/records/adroit-door.sac.yml
config_sha: 6496ca48161b114c
record_median_seed: 0
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 2089.6955
  std_return: 1155.0759
  success_rate: 0.76
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 1.25
  seconds: 3569.11
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-24'
files:
  config.yml:
    bytes: 407
    sha256: 0cf1991d017b94001aef45f062aa16426ae52bef0a70a40b40b91fbf89e1d0f9
  meta.yml:
    bytes: 395
    sha256: 593f10b463a043eb367a95983106655200ea103929c364708d7ecea9cd5a0b6f
  command.txt:
    bytes: 91
    sha256: ce0c753566e59daf238fa5cb7034990824d1f01b482011bd1f5048b11fa5820a
  status.yml:
    bytes: 307
    sha256: 76e09ec84b1e2b1fa9e5d17ab57d815abffdd828726df98067bbbee4e24c93a2
  evaluations.csv:
    bytes: 1222
    sha256: 4c9ecfd42c61c932f4eb1e9874604691f2807281769259d7b580bdceb09c2d81
  model.zip:
    bytes: 972298
    sha256: be08592a0783303e129da4106ef4cfca983df421d48d3b5aaf21df7e1d67ac53
  policy.onnx:
    bytes: 334792
    sha256: 70f237ca5de1e5c8607b669a4de35c49a77106287ec506ccfacecd81ab78db2b
  policy.json:
    bytes: 1395
    sha256: fbe12f2e23f4af857c67e891703193fdd5fd1d268d623d30b88f81bd34f55d31
