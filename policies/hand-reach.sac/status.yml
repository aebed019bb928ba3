status: finished
steps: 300000
seconds:
  start_up: 11.578
  training: 3206.107
  evaluation: 17.89
  checkpoints: 6.573
  model_saves: 4.783
  tensorboard: 3.627
  total: 3250.559
machine:
  cpus: 2
  others_busy_cpus: 1.26
  alone: false
  core_gflops: 49.7
  cpu: AMD EPYC (family 25, model 1; avx2)
