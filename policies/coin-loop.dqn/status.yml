status: finished
steps: 20000
seconds:
  start_up: 1.766
  training: 40.675
  evaluation: 0.024
  model_saves: 0.01
  tensorboard: 0.909
  total: 43.384
machine:
  cpus: 2
  others_busy_cpus: 1.04
  alone: false
  core_gflops: null
  cpu: AMD EPYC (family 25, model 1; avx2)
