gait:
  gait: exponential
  period: 1.348405206309991
  ramp_time: 1.0
  wavelength: 1.4042609775197465
  offset: 0.0
  amplitude: 7.865809726325788e-05
  exponent: 9.678269252818158
metrics:
  steady:
    speed: 0.2999999897810594
    power_abs: 0.10290752704412927
    power_net: 0.04204164070916695
    te_abs: 2.9152385486089085
    te_net: 7.135782160748214
    strouhal: 0.3539047714357937
    t_steady: .nan
    joint_power_peak: 0.06350227203252012
    tail_amplitude: 0.14316210602604112
    turn_rate: 1.220933439622745e-07
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 3.166771612664137e-07
    power_abs_total: 0.0795966158825318
    frequency: 0.7416168339608928
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.30_r05'
  seed: 4005
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.9152375043414422
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 15.53
