gait:
  gait: spline
  period: 1.0000005120717221
  ramp_time: 1.0
  wavelength: 2.2936609869719016
  offset: 0.0
  nodes:
  - 1.166974281260763
  - 1.1467927867300578
  - 0.6477419909106557
  - 0.37504761386625146
  - 0.14860722708968038
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 1.0000002256544536
    power_abs: 179.86339058962065
    power_net: 167.79845880874714
    te_abs: 0.005559776352354388
    te_net: 0.005959531647392728
    strouhal: 0.9212435079083422
    t_steady: 3.0000015362151666
    joint_power_peak: 227.76838052599564
    tail_amplitude: 0.9212441875338986
    turn_rate: 2.317240624329568e-05
    converged: true
    cycles: 3
    frequency: 0.9999994879285401
provenance:
  command: swimmer optimize --speed 1.0 --work absolute --seed 9003 --population 200 --iterations 600
    --out out/studies/efficiency/absolute_v1.00_r03 --resume --no-progress
  seed: 9003
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.005559776352354387
  objective: efficiency
  parameterization: spline-a
  desired_speed: 1.0
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 126.07
