gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.7010670095284368
  wavelength: 1.042064365278402
  offset: 0.0
  nodes:
  - 0.2900265043573371
  - 0.28468161042149054
  - 0.7595148927797978
  - 0.47391469704159356
  - 0.12003808390338287
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.7837572084510449
    accel_peak: 6.327212372004306
    window_speed_peak: 1.1760855302343198
    window_speed_end: 1.1756358126765674
    window_power_avg: 18.79763433670539
    window_power_peak: 33.34610111218573
    window_joint_power_peak: 9.997272924708938
  steady:
    speed: 0.7222134766133407
    power_abs: 22.5563019156672
    power_net: 14.993992304509133
    te_abs: 0.03201825721758513
    te_net: 0.048166856561354235
    strouhal: 1.059231688256764
    t_steady: .nan
    joint_power_peak: 10.005112374023009
    tail_amplitude: 0.7649914001149358
    turn_rate: -2.9931335188138064e-12
    converged: true
    cycles: 4.25
    status: limit_cycle
    residual: 9.4228900341173e-12
    frequency: 1.0
problem: null
provenance:
  command: 'swimmer study acceleration --budget acceleration=100x100x3 --robot config/robots/eel12.yaml
    --out studies_eel12 --no-progress  # run acceleration/run01'
  seed: 1
  algorithm: pso
  budget:
    population: 100
    iterations: 100
    evaluations: 10000
  fitness: 0.7837572084510449
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 7.07
