status: finished
steps: 2000120
seconds:
  start_up: 3.764
  training: 3749.562
  evaluation: 227.424
  checkpoints: 2.533
  model_saves: 0.54
  tensorboard: 1.074
  total: 3984.898
machine:
  cpus: 2
  others_busy_cpus: 0.46
  alone: false
  core_gflops: 82.2
  cpu: AMD EPYC (family 26, model 2; avx512f)
