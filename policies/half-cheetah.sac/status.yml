status: finished
steps: 300032
seconds:
  start_up: 13.401
  training: 4157.193
  evaluation: 17.927
  checkpoints: 5.191
  model_saves: 4.839
  tensorboard: 0.102
  total: 4198.655
machine:
  cpus: 2
  others_busy_cpus: 1.32
  alone: false
  core_gflops: 84.1
  cpu: AMD EPYC (family 25, model 1; avx2)
