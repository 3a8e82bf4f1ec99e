gait:
  gait: spline
  period: 1.1214575497085022
  ramp_time: 1.0
  wavelength: 2.9990760960893446
  offset: 0.0
  nodes:
  - 0.9406566151808661
  - 0.7919665345236908
  - 0.7040056728320513
  - 0.6386244028057333
  - 0.3957608471803083
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.9000682481583798
    power_abs: 37.24343647970201
    power_net: 30.935146126547878
    te_abs: 0.02416716429078516
    te_net: 0.02909532880421601
    strouhal: 0.568882315412978
    t_steady: .nan
    joint_power_peak: 11.082604864481807
    tail_amplitude: 0.5742231715444047
    turn_rate: -2.0464016332298236e-10
    converged: true
    cycles: 4.25
    status: limit_cycle
    residual: 7.781608995748041e-10
    frequency: 0.8916967033303469
problem: null
provenance:
  command: swimmer optimize --robot config/robots/eel12.yaml --speed 0.90 --population 100 --iterations
    300 --seed 2 --no-progress --out studies_eel12/efficiency/absolute_v0.90_r02 --resume
  seed: 2
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.024167164290785154
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.9
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 61.9
