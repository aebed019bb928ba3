task: cheetah-run
algo: sac
seed: 1
steps: 500000
status: finished
record: hyperparams/records/cheetah-run.sac.yml
config_sha: 27c24e2b54f54663
record_median_seed: 1
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 773.399
  std_return: 8.4873
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 1.23
  seconds: 2779.95
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-24'
files:
  config.yml:
    bytes: 393
    sha256: 601998ec8c52071a8f48817363ad3841455efebd7cb92d660058b4925996c621
  meta.yml:
    bytes: 395
    sha256: fbd1fc03ee65d6cb7c595592fcbf7f98d39cfdab25864837e00a56bf1bacf343
  command.txt:
    bytes: 91
    sha256: 76f99165429d519055e7acfb6f8f1e94dca25fcfcf88ea6f020c416eef94f071
  status.yml:
    bytes: 306
    sha256: 438caaed10f9d8581a7abd320eeb8783672027c0f1a6501c45fe80a77012e556
  evaluations.csv:
    bytes: 2712
    sha256: 2203c0bbb2a014b1cf56d92a13cbe3af548fb211513e2482bd3ae92e3e955a6a
  model.zip:
    bytes: 824299
    sha256: ebe9cb21464ab49155bf2bc3350da91bded226bc6efb60d56eecc5f0ec8001e6
  policy.onnx:
    bytes: 289468
    sha256: 6b078f0166ad17211c269fd4d6bf868210c7997f9868d7cea9e0f0f5101509e8
  policy.json:
    bytes: 896
    sha256: 46efd5a1bcb9f9b25504c384088aa1e9a267494d98af67140daa2e9f9ef8de1a
