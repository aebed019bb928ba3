status: finished
steps: 2000896
seconds:
  start_up: 2.68
  training: 4932.489
  evaluation: 80.533
  checkpoints: 4.205
  model_saves: 0.935
  tensorboard: 1.441
  total: 5022.285
machine:
  cpus: 2
  others_busy_cpus: 0.46
  alone: false
  core_gflops: 118.9
  cpu: AMD EPYC (family 26, model 2; avx512f)
