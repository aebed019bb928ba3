task: cartpole
algo: ppo
seed: 2
steps: 20000
status: finished
record: hyperparams/records/cartpole.ppo.yml
config_sha: ebe9fd4c0e353ede
record_median_seed: 2
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 500.0
  std_return: 0.0
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 1.54
  seconds: 5.73
shipped: '2026-12-24'
files:
  config.yml:
    bytes: 525
    sha256: 5bd38590815e9f93285dc4533bf59af3d638e83f50172f3e20306f6581a20d77
  meta.yml:
    bytes: 395
    sha256: 0921115f198fb9f638ff66b0c67e675293b4f75dfb0bcc2dd9f0ddf2decb94cd
  command.txt:
    bytes: 81
    sha256: f9f2e8fe36231cc5759a094377398bb9fb7ad55d939c1976dd536d0bc69386dd
  status.yml:
    bytes: 329
    sha256: f1d5aba55e3542941d608e0dc1404ba1a7d52353d5ad867c091ce57930ca540b
  evaluations.csv:
    bytes: 131
    sha256: 59a27f9858a32a3be55c17e2ff41810e24e0c35387316511927e4ecea6106685
  model.zip:
    bytes: 114280
    sha256: 30d86f48f36253da9ccc494f85ac09484f02621c11a83f8554333665d331b5f8
  policy.onnx:
    bytes: 20544
    sha256: 3d1306653402262afd7b79a3c4f51a1aa7d98aacb1cd89849cb7bdae269a2431
  policy.json:
    bytes: 634
    sha256: c76dc6a97f11fb5cc3d35507bdd791b8647105831ca4e4dd0667417017ecc311
