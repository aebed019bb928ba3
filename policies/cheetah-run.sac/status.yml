status: finished
steps: 500000
seconds:
  start_up: 5.671
  training: 2745.201
  evaluation: 26.268
  checkpoints: 3.486
  model_saves: 4.912
  tensorboard: 0.248
  total: 2785.787
machine:
  cpus: 2
  others_busy_cpus: 1.23
  alone: false
  core_gflops: 59.8
  cpu: AMD EPYC (family 26, model 2; avx512f)
