status: finished
steps: 1000004
seconds:
  start_up: 9.004
  training: 3175.65
  evaluation: 45.439
  checkpoints: 18.64
  model_saves: 4.088
  tensorboard: 1.288
  total: 3254.109
machine:
  cpus: 2
  others_busy_cpus: 1.2
  alone: false
  core_gflops: 89.4
  cpu: AMD EPYC (family 25, model 1; avx2)
