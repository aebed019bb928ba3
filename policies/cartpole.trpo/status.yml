status: finished
steps: 100352
seconds:
  start_up: 1.78
  training: 37.67
  evaluation: 2.859
  checkpoints: 0.007
  model_saves: 0.016
  tensorboard: 0.072
  total: 42.404
machine:
  cpus: 2
  others_busy_cpus: 1.03
  alone: false
  core_gflops: null
  cpu: AMD EPYC (family 25, model 1; avx2)
