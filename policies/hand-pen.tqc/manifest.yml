task: hand-pen
algo: tqc
seed: 0
steps: 982044
status: finished
timed_out: 'time limit: 140 min of wall-clock (stop_when.minutes)'
record: hyperparams/records/hand-pen.tqc.yml
config_sha: 4a608593b7993978
record_median_seed: 0
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: -146.8963
  std_return: 117.2136
  success_rate: 0.3
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 1.13
  seconds: 8402.63
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-25'
files:
  config.yml:
    bytes: 832
    sha256: 97f19371096a80fb8686c45c857d8794804b1469a297ee0f30a69a56d67c8463
  meta.yml:
    bytes: 395
    sha256: 2b2c5f9b3bf8ef5417d8e0155882d7738f88c4a93ff3efdd48920273f4cdf64a
  command.txt:
    bytes: 63
    sha256: b9feecb328a4426275dc9cc7ed837afdb3f7a39f93a157202508be9497d4dbbd
  status.yml:
    bytes: 376
    sha256: 3aa19fb30893e54fd3d3103f9355245fd3eabc45cffcff8483f06830f563194e
  evaluations.csv:
    bytes: 2432
    sha256: b856359e7ce6538c05ee917dab5811c383ea180386f69a79ea293fd8a902a47f
  model.zip:
    bytes: 1835982
    sha256: f35e814de2c22140a0daa3a1c590529b63dfc13f3ecdf5761ab02bdedcad7eaa
  vecnormalize.npz:
    bytes: 5788
    sha256: a4b887eff36cc9c19825254efab674be45bdda8cb183822efb94b3483e1480c9
  policy.onnx:
    bytes: 629571
    sha256: d7bda4cbe6fefd0a5334ec92141d92e87613f47b2521f742167a124dac899da5
  policy.json:
    bytes: 1532
    sha256: 4775bae7508349319a942ee58df9a2a4d041ca4c8ab4e71dab4a8a66e38fa313
