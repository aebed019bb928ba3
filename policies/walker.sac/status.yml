status: finished
steps: 300000
seconds:
  start_up: 6.77
  training: 1919.43
  evaluation: 13.121
  checkpoints: 2.779
  model_saves: 1.838
  tensorboard: 0.296
  total: 1944.233
machine:
  cpus: 2
  others_busy_cpus: 1.32
  alone: false
  core_gflops: 98.8
  cpu: AMD EPYC (family 26, model 2; avx512f)
