task: mine-field
algo: ppo
seed: 1
steps: 150000
status: finished
record: hyperparams/records/mine-field.ppo.yml
config_sha: e83f91edefccaf77
record_median_seed: 1
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 93.0
  std_return: 0.0
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 0.01
  seconds: 39.32
shipped: '2026-12-25'
files:
  config.yml:
    bytes: 602
    sha256: d013602d74a01617185cbace98049c3bec5bce08919cbaa13d2562637e3debbb
  meta.yml:
    bytes: 395
    sha256: 79ecc912f3e1a2924060d4ca0eb571ff12ab750bf0834e22183b1848e04df92b
  command.txt:
    bytes: 82
    sha256: a2ab25f54df86dce88b0fb7a2cd6e9540e6652c9beb009f81ebe4f4e17848d14
  status.yml:
    bytes: 351
    sha256: 4a252ff00e6986588fb0b53d2d270da2ea4b04834bfa6e26b31fc41ad69d8b2a
  evaluations.csv:
    bytes: 478
    sha256: 886bdddad55504f89207f6fbfb3f127eb538427ab1eec4f6509ad665dbb9aab1
  model.zip:
    bytes: 213576
    sha256: c0cd3151111d2be9cb18f71b7a5c154366e416f90fa7ebaada9fc1afcfab2581
  policy.onnx:
    bytes: 45979
    sha256: 71b04c78dab6549ff2cd1748bfa88f5a69bf2f4a0804622b1bb446bb81c78107
  policy.json:
    bytes: 628
    sha256: c8393a7838b959159d59e22fb7a13232189f41948addfd6d8111932ad74476c8
