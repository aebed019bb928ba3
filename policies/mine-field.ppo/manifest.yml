task: mine-field
algo: ppo
seed: 1
steps: 200704
status: finished
record: hyperparams/records/mine-field.ppo.yml
config_sha: 6142181da234ea18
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
  others_busy_cpus: 1.04
  seconds: 47.71
shipped: '2026-12-22'
files:
  config.yml:
    bytes: 548
    sha256: 243987b3f684df72a195f92af60497347359cb8a64db4b3083a5703756facc30
  meta.yml:
    bytes: 398
    sha256: 482749897be64413dd19f5b5ecb6aac7619a84f4c5025a2bb86b8433c6ce6f8d
  command.txt:
    bytes: 75
    sha256: 4929630b6ba2d1983a9fde0f041cbf8b8def5b1f50f43168c44e7794a9297be4
  status.yml:
    bytes: 297
    sha256: 345edf768f7bdfb1e1e37243db67cc5a42fad7617ac36f391139318916a46fea
  evaluations.csv:
    bytes: 644
    sha256: 4e61e2fccc410aeb8cbb5c8866f1d0be389f50fd617bf55553bedec9e42196a1
  model.zip:
    bytes: 291526
    sha256: dc191b777d97f76c873c7c48519b26a852da2258450ef40754af5faa7e31a3ed
  policy.onnx:
    bytes: 45979
    sha256: 06f64233cedc026ef3d3bac39331e9f5448558b0afee55d7f57a5a64a5bf7563
  policy.json:
    bytes: 628
    sha256: 23f7c6c6df3ecfa58ae749eacc0cf3c9335ffedb96c2fbacd4e592d75facb984
