gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.588242988600953
  wavelength: 1.3084970039892567
  offset: 0.0
  nodes:
  - 0.5567395626480887
  - 0.33522114928746677
  - 0.5323040223057309
  - 0.5803739996946825
  - 0.11319521255357369
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.7549851246232052
    accel_peak: 3.281631076025677
    window_speed_peak: 1.1324776869348079
    window_speed_end: 1.1324776869348079
    window_power_avg: 21.936250153610192
    window_power_peak: 41.09541794858629
    window_joint_power_peak: 9.969833912286107
  steady:
    speed: 1.0166416386287456
    power_abs: 24.337257243713214
    power_net: 15.238355306604005
    te_abs: 0.04177305718750883
    te_net: 0.06671596889384467
    strouhal: 0.7000388917830702
    t_steady: .nan
    joint_power_peak: 10.445854003903579
    tail_amplitude: 0.7116886860461916
    turn_rate: 1.6656111776272575e-10
    converged: true
    cycles: 4.5
    status: limit_cycle
    residual: 4.5936676936222593e-10
    power_abs_total: 15.93075058393389
    frequency: 1.0
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/cm0_acceleration'
  seed: 5001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.7549851246232052
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 18.08
