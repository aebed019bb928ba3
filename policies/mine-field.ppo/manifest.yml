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
  others_busy_cpus: 1.61
  seconds: 126.89
shipped: '2026-12-25'
files:
  config.yml:
    bytes: 602
    sha256: d013602d74a01617185cbace98049c3bec5bce08919cbaa13d2562637e3debbb
  meta.yml:
    bytes: 395
    sha256: 310fbc3223dfc8b328da7fd5b5a9cddd744638f5e3598d70051ed1d7239cb0ae
  command.txt:
    bytes: 82
    sha256: 7332544997d1b8ea4c7e8d3085b7416875f3318976f5b2e346e9162c091b103c
  status.yml:
    bytes: 353
    sha256: 3c50c63230ba40000da17294ab82ed39dbebcde0119ddf0ea611969fad8aea55
  evaluations.csv:
    bytes: 488
    sha256: 3f38cb212bd79a954038e536e227a41a9b59f54be53b68078c8077d4edeac81b
  model.zip:
    bytes: 213599
    sha256: d48159ac583933802ec3c4aa689aa6fd1f4bcfaec4e13212acebb6118602da8d
  policy.onnx:
    bytes: 45979
    sha256: 71b04c78dab6549ff2cd1748bfa88f5a69bf2f4a0804622b1bb446bb81c78107
  policy.json:
    bytes: 628
    sha256: c43640552b3118c1de43e0acc44c66f105d35c7766c928dd492f09ada0107d3b
