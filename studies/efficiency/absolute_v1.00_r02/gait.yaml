gait:
  gait: spline
  period: 1.006397444002278
  ramp_time: 1.0
  wavelength: 2.999999271539356
  offset: 0.0
  nodes:
  - 1.2400175115032495
  - 1.0180653848791719
  - 1.015434801954789
  - 0.9478438177953444
  - 0.49137569109849144
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 1.000000790352776
    power_abs: 145.68498677009003
    power_net: 120.70442743203104
    te_abs: 0.006864130700927392
    te_net: 0.008284706796822998
    strouhal: 0.7298979843494096
    t_steady: 3.019192332006834
    joint_power_peak: 61.571455231919614
    tail_amplitude: 0.7345680463990962
    turn_rate: -0.00016699167802334525
    converged: true
    cycles: 3
    frequency: 0.993643223121835
provenance:
  command: swimmer optimize --speed 1.0 --work absolute --seed 9002 --population 200 --iterations 600
    --out out/studies/efficiency/absolute_v1.00_r02 --resume --no-progress
  seed: 9002
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.006864130700927392
  objective: efficiency
  parameterization: spline-a
  desired_speed: 1.0
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 165.97
