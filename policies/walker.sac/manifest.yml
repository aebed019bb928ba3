task: walker
algo: sac
seed: 1
steps: 300000
status: finished
record: hyperparams/records/walker.sac.yml
config_sha: 32a03c4f46791365
record_median_seed: 1
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 2644.7787
  std_return: 748.7427
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 1.32
  seconds: 1937.23
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-24'
files:
  config.yml:
    bytes: 353
    sha256: 7776fa5264a13ae043e425dbb90286d41fcc380110f3a18b367bed65cb5b82f7
  meta.yml:
    bytes: 395
    sha256: a5987067ae032faa7deba9058061c5ee1547d5ac6b18f0186eebaab803a05938
  command.txt:
    bytes: 86
    sha256: e33e2b8cbd855e9ba49d75cac9138747a6041399735788c74fb3fa024b200e3b
  status.yml:
    bytes: 304
    sha256: 0231a0ce4d99f204a4737df7f8906130f60cc3bd18381a03e4e4d12caa3090b2
  evaluations.csv:
    bytes: 716
    sha256: 4817444de122e6110da62cc1303d04381d96ce5959b86dc10654ae3a1997018c
  model.zip:
    bytes: 824050
    sha256: be303d789e835100cdec0f3c649423b492356f843c99ccd4a4530e10db1b47c7
  policy.onnx:
    bytes: 289468
    sha256: c1b8bfd97a55ee7c98c2ab8b0853a13f9b8edad3f3adc985a9bde5a212e368e8
  policy.json:
    bytes: 860
    sha256: 4a4e61b2b7d593650887fdbda5a555a0ff16ea8f6659db6b5e961b904ba7540d
