gait:
  gait: spline
  period: 1.2377923798513182
  ramp_time: 1.0
  wavelength: 2.908993841599319
  offset: 0.0
  nodes:
  - 0.9358951618575954
  - 0.8023303072811288
  - 0.7109249146244058
  - 0.6516322801274518
  - 0.41023458885057545
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.8001207789041873
    power_abs: 26.296336933038404
    power_net: 21.570523686522847
    te_abs: 0.030427081191636434
    te_net: 0.03709324773621971
    strouhal: 0.5890646406221961
    t_steady: .nan
    joint_power_peak: 7.914634446412928
    tail_amplitude: 0.5833998434183996
    turn_rate: -6.294867865307582e-11
    converged: true
    cycles: 4.25
    status: limit_cycle
    residual: 4.846112197689481e-10
    frequency: 0.8078899307169095
problem: null
provenance:
  command: swimmer optimize --robot config/robots/eel12.yaml --speed 0.80 --population 100 --iterations
    300 --seed 2 --no-progress --out studies_eel12/efficiency/absolute_v0.80_r02 --resume
  seed: 2
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.0304270811916364
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 67.11
