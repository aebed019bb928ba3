task: inverted-pendulum
algo: ppo
seed: 1
steps: 60000
status: finished
record: hyperparams/records/inverted-pendulum.ppo.yml
config_sha: 9157edd104101d23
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
  seconds: 23.565
shipped: '2026-12-22'
files:
  config.yml:
    bytes: 521
    sha256: 27827d2e6ca79d0feb2474c29d0fef8fd8b82943aff0427f5fedd9b9da01e06e
  meta.yml:
    bytes: 398
    sha256: 47cd939e797f1b2231cf6a4606babe4cdde54066e7a6aad0289a41e373e206b9
  command.txt:
    bytes: 82
    sha256: 53fe76c5f478b47b58a883aa1d98fb2b14bfdab10fbc0a645cfd113fa652eb62
  status.yml:
    bytes: 328
    sha256: 540534c1e419a5be047c9b2a2672c7ee9bb88511f9a4418595182f166c974534
  evaluations.csv:
    bytes: 163
    sha256: a500d18f4c35549ddb48cab3bad30069ac2344e04aba10d5a5445704d2ae92c7
  model.zip:
    bytes: 144090
    sha256: d8c4fde615fb2e58128f1afb9710616eae89ed052b22497530f13788a5ddcdf6
  vecnormalize.npz:
    bytes: 2476
    sha256: 8bdb019ff1185bdef50d7bff057995bc7adec703f945857231a362810a23ec7a
  policy.onnx:
    bytes: 21070
    sha256: 018c54ad17f613783e5a0d77c20c7d225db989f8f3d013c7428eded0317ff67e
  policy.json:
    bytes: 829
    sha256: d49dab107747ed86ed6f6fd870688e52f7908bd45fcef5a98ed3397248bc8513
