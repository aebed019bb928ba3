status: finished
steps: 500000
seconds:
  start_up: 5.014
  training: 2646.856
  evaluation: 22.579
  checkpoints: 4.855
  model_saves: 0.971
  tensorboard: 0.385
  total: 2680.661
machine:
  cpus: 2
  others_busy_cpus: 1.04
  alone: false
  core_gflops: 119.8
  cpu: AMD EPYC (family 26, model 2; avx512f)
