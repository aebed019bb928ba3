status: finished
steps: 50176
seconds:
  start_up: 1.71
  training: 83.452
  evaluation: 1.623
  model_saves: 0.04
  tensorboard: 0.067
  total: 86.893
machine:
  cpus: 2
  others_busy_cpus: 1.01
  alone: false
  core_gflops: null
  cpu: AMD EPYC (family 25, model 1; avx2)
