status: finished
steps: 300000
seconds:
  start_up: 6.524
  training: 5474.049
  evaluation: 29.595
  checkpoints: 12.341
  model_saves: 10.203
  tensorboard: 0.657
  total: 5533.369
machine:
  cpus: 2
  others_busy_cpus: 1.48
  alone: false
  core_gflops: 42.6
  cpu: AMD EPYC (family 25, model 1; avx2)
