task: inverted-pendulum
algo: trpo
seed: 1
steps: 100352
status: finished
record: hyperparams/records/inverted-pendulum.trpo.yml
config_sha: 132b4453840885aa
record_median_seed: 1
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 1000.0
  std_return: 0.0
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 25, model 1; avx2)
  cpus: 2
  others_busy_cpus: 1.03
  seconds: 56.305
shipped: '2026-12-22'
files:
  config.yml:
    bytes: 373
    sha256: 3f7c327e928dfb1b3ea8989eccd5e51afe43cad85dd9a0aa4d0854f6f9c8d912
  meta.yml:
    bytes: 398
    sha256: 2c73cde94122ee9ec559d2a5f5e9411840c9fc91f54c33a14ea80a68a814a90c
  command.txt:
    bytes: 83
    sha256: 54d18ade8636d527438230e08fb05af34a55995242bb45b6e8304df1f79c1d33
  status.yml:
    bytes: 298
    sha256: edd88e7cf4c44b14f923bebcc518ab08a013a6cb62214f754da2371e5a755df5
  evaluations.csv:
    bytes: 421
    sha256: d1f00b55294c261a455649fc57b6c585d653a6bcaaf4fd9cea634e8caa341c87
  model.zip:
    bytes: 100415
    sha256: cc22e3a247a708f54dce9977e0d1d5408916cde793bcfcf3d1808ea92ec57267
  vecnormalize.npz:
    bytes: 2476
    sha256: 8b08f1fc8be4c99d2b7cfaf6f2f84ec6c80dc903bf32c9b3c84f75dcb133a88d
  policy.onnx:
    bytes: 21070
    sha256: 93e87a1cfef10bc612deed1a524dcde278111ad400f62fa374288209fc0ec914
  policy.json:
    bytes: 833
    sha256: 50ce961d2d8edc0c892085040c11e7fb708a58fc090cb5efb8cf1b510bbc3a34
