task: adroit-pen
algo: sac
seed: 0
steps: 500000
status: finished
record: hyperparams/records/adroit-pen.sac.yml
config_sha: 6496ca48161b114c
record_median_seed: 0
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 2159.1063
  std_return: 3974.5659
  success_rate: 0.16
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 1.04
  seconds: 2674.15
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-24'
files:
  config.yml:
    bytes: 406
    sha256: d3bbf8fdb7439f3a4c8407c5eaf2d77741ce6a13a52719327dd0262f834e74ce
  meta.yml:
    bytes: 395
    sha256: f7f1e9f615ccf879eea03eb1af48782a7f7c90f474cd33bde62f860d3053bd43
  command.txt:
    bytes: 118
    sha256: a893f5afcda7a170f0c6188989faaf07997b378d6d5979582e3dc08c668acfe1
  status.yml:
    bytes: 307
    sha256: 17ac86e286fa29c07f27abc5d2266b0b3c97bcc981b9f5183f91299b80831229
  evaluations.csv:
    bytes: 1237
    sha256: 5701bce58e6f4bebdad34a923b6978d7b6bc7b71283f12a4954f354fd1024365
  model.zip:
    bytes: 972585
    sha256: 71d785e8a26f4f165ac7993315f3f15dfdca31c298ce59289a622e73e46b4470
  policy.onnx:
    bytes: 336790
    sha256: a2bb7268d0c6e276511f3a36f4aa72a76a496c4653e127448707266bde1f9f6d
  policy.json:
    bytes: 1283
    sha256: 40d96ea52c74e5a7f01257f977117a9a486b5945b63bf77229d9f14060d8aac8
