task: fetch-reach
algo: sac
seed: 1
steps: 5000
status: finished
record: hyperparams/records/fetch-reach.sac.yml
config_sha: 8550b6224b8d3990
record_median_seed: 1
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: -1.68
  std_return: 0.9261
  success_rate: 1.0
trained_on:
  cpu: AMD EPYC (family 25, model 1; avx2)
  cpus: 2
  others_busy_cpus: 1.04
  seconds: 45.11
shipped: '2026-12-22'
files:
  config.yml:
    bytes: 752
    sha256: e0780b2edb0b9a24866c24d63ef2998f44ac18ac93c71d28b96bf2ea33a652e2
  meta.yml:
    bytes: 398
    sha256: c29cdc5e4ec62fe237e0d0bd2120c502c934b45e8e51a800713b7f657c8094db
  command.txt:
    bytes: 76
    sha256: 4a9f687fb95248f2a7e2836210c3fafa152c22c011c47bb1c3252b81554d7698
  status.yml:
    bytes: 326
    sha256: 6bb89c57627d44dd71019d2bcf897c8358497a28e663fee19d2ba7816686ff91
  evaluations.csv:
    bytes: 282
    sha256: 6662417b5d4296f7ae4a391d41e617caf017e30bc4bcded552659daded9cb530
  model.zip:
    bytes: 299983
    sha256: ba7f013cd0aa7dfe92ca42f3044dfa4aaf364399667ff990066acfee04f128a9
  vecnormalize.npz:
    bytes: 4756
    sha256: 5a29f01d0fffe20709cb33963fc4645fd48390e7030304122162d3113fd331ae
  policy.onnx:
    bytes: 29416
    sha256: 9e4ee349460102b698b422e53b3faa966233dcae6e22ef71b02fdeb84107b820
  policy.json:
    bytes: 1137
    sha256: 4bc8b8ec89dc8acdaee60069fe3d129816d9c4b986ea8a7e51197d9411016fe8
