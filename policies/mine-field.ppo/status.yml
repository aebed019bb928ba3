status: finished
steps: 200704
seconds:
  start_up: 1.699
  training: 45.466
  evaluation: 0.303
  checkpoints: 0.015
  model_saves: 0.031
  tensorboard: 0.196
  total: 47.71
machine:
  cpus: 2
  others_busy_cpus: 1.04
  alone: false
  core_gflops: null
  cpu: AMD EPYC (family 25, model 1; avx2)
