task: ant
algo: sac
seed: 0
steps: 300000
status: finished
record: hyperparams/records/ant.sac.yml
config_sha: 32a03c4f46791365
record_median_seed: 0
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 1176.8069
  std_return: 717.1769
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 1.09
  seconds: 1843.19
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-24'
files:
  config.yml:
    bytes: 350
    sha256: ed10b84cdc4586e4e6fcd435fc6cf316e568bed313dfe32d16a9a2b4d19b1e18
  meta.yml:
    bytes: 395
    sha256: 40b2787a0f0037129610c2e45d544db1cca3c44b43411faf5cbb8a03e3af3c64
  command.txt:
    bytes: 83
    sha256: 407574d5d3459b74a55377ab7f392df78f361dd54449dc8904d1db3f2c258d8f
  status.yml:
    bytes: 308
    sha256: c7ddfe51393bc36b40acd59ab5d06cfad047a8f2e361c103b8904f0bfa80d184
  evaluations.csv:
    bytes: 694
    sha256: 24f74d4577957e5926446c9ef0f223908d8a2ff953c02349746d5704a8e94169
  model.zip:
    bytes: 1084350
    sha256: 6386d7a55a1ef4d919dd86724e8a92a3e4c0e84862521527c26741b7fdf22077
  policy.onnx:
    bytes: 381652
    sha256: d6033820f5aac1ca7aaa91a3cb2ba845418635a23007fc8e366f48e1b08c8480
  policy.json:
    bytes: 901
    sha256: 2ec0ad1847505834daa713f74620973c218383132eee97ee98aca28b70bea817
