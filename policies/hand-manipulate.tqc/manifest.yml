task: hand-manipulate
algo: tqc
seed: 0
steps: 713188
status: finished
timed_out: 'time limit: 145 min of wall-clock (stop_when.minutes)'
record: hyperparams/records/hand-manipulate.tqc.yml
config_sha: 1c7569d59d176836
record_median_seed: 0
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: -107.3551
  std_return: 107.0594
  success_rate: 0.72
trained_on:
  cpu: AMD EPYC (family 25, model 1; avx2)
  cpus: 2
  others_busy_cpus: 1.35
  seconds: 8714.446
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
shipped: '2026-12-22'
files:
  config.yml:
    bytes: 813
    sha256: c02f108f5a633563956aab4b176482b5b08389ffd2b0bbcdc718da83e7163aab
  meta.yml:
    bytes: 398
    sha256: 06c228824be297fd2bb974ecc220ed1bad785a052adbb1cd53bac27d15ffa208
  command.txt:
    bytes: 108
    sha256: 77ee7df2343decce18b744dd159a8c0d3812bdf4b5971da3722c8d3f21e0af3f
  status.yml:
    bytes: 372
    sha256: 4b2e5d43a932552e4275361e41cca2d6b65f10bd9bf4fc80c8db4a8504367e31
  evaluations.csv:
    bytes: 1772
    sha256: e50c1ff5704e9e3d4a23b677d1753f2d44aa1386656781a488c77ae83335f474
  model.zip:
    bytes: 6500282
    sha256: 06aea84ad275d2154b0e1812ea087338ced3b20f3452d97e3d00d80b2b1e1e4e
  vecnormalize.npz:
    bytes: 5700
    sha256: a8f32075731261735f7b09a5c9854e0a7091181458afa0a87241b56d1141e9b6
  policy.onnx:
    bytes: 629571
    sha256: a3d993a668b41aada1169a2a90d5ebf5e9f946ce367c7891ee179f2c6afa2cb4
  policy.json:
    bytes: 1546
    sha256: fca4a1a7d6adedb1e6fe8a0651a446bca0c3b52113f9c220d4a004a8f9a880dc
