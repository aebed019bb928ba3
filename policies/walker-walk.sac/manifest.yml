task: walker-walk
algo: sac
seed: 1
steps: 500000
status: finished
record: hyperparams/records/walker-walk.sac.yml
config_sha: 27c24e2b54f54663
record_median_seed: 1
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 705.2465
  std_return: 11.0468
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 1.2
  seconds: 3065.23
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-24'
files:
  config.yml:
    bytes: 393
    sha256: bfdc35c757202206e880e8441851c657c87946f74470428c2bc9c331b246baf7
  meta.yml:
    bytes: 395
    sha256: 312feb7249121a866fa9b5f6df1aa53e37df126251994eb4d45add06fc5e2d71
  command.txt:
    bytes: 91
    sha256: cb7240ad86369d24d5c41596117c1d42659cf03a3396952cedf1c176b8869927
  status.yml:
    bytes: 304
    sha256: 6faa79064e9f7111869ad886d124036e7bfcd51e9beb8e728ba896407732955b
  evaluations.csv:
    bytes: 2735
    sha256: 326d16bc58a28c2759eb9361e2e2f149d4b65c7b618bcc44d639cc345034bf51
  model.zip:
    bytes: 843388
    sha256: 8b77a0ed969c03dcf9928d3f76ffe01860480dba1ec06e01ecc4d4e816beab8d
  policy.onnx:
    bytes: 296636
    sha256: f881deec7d9f371a4e567ca0bee4d7b09c1c23eaf48c5ed84b5401757f49f741
  policy.json:
    bytes: 896
    sha256: 74f4356acf0120896b26f55cce18052dd4476384a4715a3024baef1d814b7772
