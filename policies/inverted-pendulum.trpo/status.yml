status: finished
steps: 100352
seconds:
  start_up: 2.068
  training: 46.318
  evaluation: 7.835
  checkpoints: 0.007
  model_saves: 0.029
  tensorboard: 0.047
  total: 56.305
machine:
  cpus: 2
  others_busy_cpus: 1.03
  alone: false
  core_gflops: null
  cpu: AMD EPYC (family 25, model 1; avx2)
