gait:
  gait: exponential
  period: 1.528708761244946
  ramp_time: 1.0
  wavelength: 1.3843247994936765
  offset: 0.0
  amplitude: 0.0005582859789926448
  exponent: 7.486384794077284
metrics:
  steady:
    speed: 0.3000161589821867
    power_abs: 0.1128790308059838
    power_net: 0.04706043035516856
    te_abs: 2.6578555542158555
    te_net: 6.375125699402714
    strouhal: 0.36725558159103744
    t_steady: .nan
    joint_power_peak: 0.057296886960405004
    tail_amplitude: 0.16843711964436556
    turn_rate: -6.258769751390196e-09
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 1.829387801793563e-08
    power_abs_total: 0.07777284035764355
    frequency: 0.6541468364357529
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.30_r04'
  seed: 4004
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.6578555542158555
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 14.3
