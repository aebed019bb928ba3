task: mine-field
algo: dqn
seed: 1
steps: 20000
status: finished
record: hyperparams/records/mine-field.dqn.yml
config_sha: b4ba880a1e120c8f
record_median_seed: 1
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 93.0
  std_return: 0.0
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 25, model 1; avx2)
  cpus: 2
  others_busy_cpus: 1.03
  seconds: 41.237
shipped: '2026-12-22'
files:
  config.yml:
    bytes: 656
    sha256: 60fee9d76e8470ce34778662be850dafa351cdbeba9099937d71f24eccaebd80
  meta.yml:
    bytes: 398
    sha256: 9449ed49b32066fc8bb6a46cefe4799fc640db98256c0d3bb0587d4d2245a332
  command.txt:
    bytes: 75
    sha256: f8fa64211de869094cd26ce6abbc9c9b695ba30711f46811ae8db249d43db524
  status.yml:
    bytes: 327
    sha256: a6685bba3108489abe05007f396931e34efb610a2507f5e9b711b72288354ca9
  evaluations.csv:
    bytes: 180
    sha256: 7d68cf066224a40a5feabc9d2b1de66d9a747f4eb404bdbf47cc0cc4528abc25
  model.zip:
    bytes: 199614
    sha256: 463506e3d131337af9c394bd90341f6b3e7e6c70e65654527492e896bc21b757
  policy.onnx:
    bytes: 45866
    sha256: f9dbbde02e0b515e9a958ba01492f62dde64836ae4932ef20b92160ea694b3f4
  policy.json:
    bytes: 627
    sha256: 9e0f2683a3df95bd00ab353f33ec000a477e4dfba58029ddb2d563b2a6398dee
