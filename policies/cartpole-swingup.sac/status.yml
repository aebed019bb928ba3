status: finished
steps: 100000
seconds:
  start_up: 11.201
  training: 1516.168
  evaluation: 56.274
  checkpoints: 2.097
  model_saves: 3.018
  tensorboard: 0.036
  total: 1588.794
machine:
  cpus: 2
  others_busy_cpus: 1.24
  alone: false
  core_gflops: 87.8
  cpu: AMD EPYC (family 25, model 1; avx2)
