task: fetch-slide
algo: sac
seed: 2
steps: 800000
status: finished
record: hyperparams/records/fetch-slide.sac.yml
config_sha: 593ab5f22e40a56c
record_median_seed: 2
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: -29.16
  std_return: 13.4408
  success_rate: 0.72
trained_on:
  cpu: AMD EPYC (family 26, model 2; avx512f)
  cpus: 2
  others_busy_cpus: 1.05
  seconds: 2658.64
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-24'
files:
  config.yml:
    bytes: 708
    sha256: ac37423eb391c18e46e7cf989e2ce2cad2d2b48afae57114328832b3fabaa371
  meta.yml:
    bytes: 395
    sha256: 1d893b37f044e0471104c67a20049dcf49c7d714d0b1a997ffff83134841da8b
  command.txt:
    bytes: 120
    sha256: aa5b4cd478dad4a72184ba69f5c8158e9e5eb6f4f1b7fded6af8b47cddd41506
  status.yml:
    bytes: 307
    sha256: a0942896312809df32651d82e917bff81d6416e1436d5205f993d34c6676cfcf
  evaluations.csv:
    bytes: 2010
    sha256: d7e8ab39c924e1c7766a20942aab057f7ca7a45027413354a9e9ecb6ad244aed
  model.zip:
    bytes: 860980
    sha256: 51d11fb5c6d70395504750a8244ec8cbe42dafb6c0a1c5bef0b98f27734999ad
  vecnormalize.npz:
    bytes: 5084
    sha256: 80fc23094014fe8974a6ce683980356dd6eb726e3ae14099bf15d2b578cc530c
  policy.onnx:
    bytes: 304085
    sha256: 763f316faa1c3a8efe6593ab76aa621d6f296708f9718a4d36070ee8ba32cd39
  policy.json:
    bytes: 1140
    sha256: 774d900b6388c2d6db9e90df2c7c792966682cf800ef52b10ab0cd3c0256db2a
