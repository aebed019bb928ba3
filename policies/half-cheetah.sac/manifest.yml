task: half-cheetah
algo: sac
seed: 0
steps: 300032
status: finished
record: hyperparams/records/half-cheetah.sac.yml
config_sha: 17ea1eedc9b418ff
record_median_seed: 0
fresh_evaluation:
  episodes: 50
  seeds: 200000 + seed, one env, episodes in turn
  deterministic: true
  mean_return: 7607.916
  std_return: 893.3873
  success_rate: null
trained_on:
  cpu: AMD EPYC (family 25, model 1; avx2)
  cpus: 2
  others_busy_cpus: 1.32
  seconds: 4185.06
model_zip: data without policy, actor, qf (pickled copies of the msgpack weights);
  load it with zoo (api.load), not SBX's own load
train_states: 'networks and critics without optimiser states or target networks: fine-tuning
  starts Adam afresh with targets equal to the critics'
shipped: '2026-12-22'
files:
  config.yml:
    bytes: 397
    sha256: c82a6fa6b073d53ce41b954f28055db5ca8bd41601e887a6fa0d29111f20be1f
  meta.yml:
    bytes: 398
    sha256: 8a0ce214626e4f754749953637b3ecfd43b85313e82c8a065e715394ada8251a
  command.txt:
    bytes: 92
    sha256: 083a36a18fcfc0adf2ae1e75855ae0fa23f059db7288f5699b97203eb5610ce3
  status.yml:
    bytes: 304
    sha256: 7fe386aeb3209f13c621ccd30cd5f6560b7e1d1ab261495be3f6dc40a7ebc465
  evaluations.csv:
    bytes: 779
    sha256: 689f1e1c984f560a554e55364a632ac9fe0d911189384efa23c4912219a91231
  model.zip:
    bytes: 824621
    sha256: 4d8d7324dd4d6cd6f87b1cdf56c5a7b8bbfd5c89e38d515ca4e7b00af4408d0f
  policy.onnx:
    bytes: 289468
    sha256: ceba6a0de4e42120c484860ab17e9e8bbe81dadfe1c2b87889c6227578c578a5
  policy.json:
    bytes: 872
    sha256: 293d1a9f1a278e0407d03caf6781bd99bcda44e1550d8f29dce27388fa48e159
