task: mine-field
algo: dqn
seed: 1
steps: 15000
status: finished
record: hyperparams/records/mine-field.dqn.yml
config_sha: eddf61cfe8c39737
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
  others_busy_cpus: 0.03
  seconds: 16.15
shipped: '2026-12-25'
files:
  config.yml:
    bytes: 656
    sha256: 98c875fc633b1bfafbd2443c3bb7a8acbed8816c7641110b709015308ed98fa4
  meta.yml:
    bytes: 395
    sha256: d2691814cde030f78611ed1fabfc079e0281af35fc147e24a47805c315da9178
  command.txt:
    bytes: 81
    sha256: 64a3cdd98956bf4b243b025521d627e9f1ef4b98e99f76db48b2e93e12e25ebd
  status.yml:
    bytes: 330
    sha256: 8830d4be562748e33760471a92f8c0d3efafde4123f8b529537b238a20958d1e
  evaluations.csv:
    bytes: 154
    sha256: c9a948eeb398966e76edb60cb2f3d11f9bde78a2038eae893a8b2692a63cf3a8
  model.zip:
    bytes: 144052
    sha256: 9a8f548384125c79600a7e7ac0b9ce40aff6c314d9fe2996cfcca2931e70ec4c
  policy.onnx:
    bytes: 45866
    sha256: 02086f018b0cd991e29f1e2eb3bb76b5b19e6110ceb40f2357fca7dbe8c55e25
  policy.json:
    bytes: 627
    sha256: 155aaab0fd0d0801dc9bb117ad3d7eaf64da20f7fcd92cb0c57881d5fdf64c78
