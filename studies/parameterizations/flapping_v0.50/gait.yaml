gait:
  gait: flapping
  period: 1.4284562476501306
  ramp_time: 1.0
  amplitudes:
  - 0.5863837019658391
  - 0.2987088452593104
  - 0.0041776841455604475
  - 0.7056649955119841
  - 1.362212918884066
  phases:
  - 6.139018918866475
  - 0.026264358953674266
  - 5.8744502942586365
  - 2.1823026846184037
  - 1.6708730623211594
  offsets:
  - -0.03334876600331037
  - 0.2055900400399393
  - 1.0909367297795476
  - 0.5149696183583988
  - -1.5698231578669615
metrics:
  steady:
    speed: 0.5007090106371562
    power_abs: 13.442626738426105
    power_net: 7.879056393236315
    te_abs: 0.03724785493045539
    te_net: 0.06354936246769145
    strouhal: 0.5939692718846091
    t_steady: 4.285368742950391
    joint_power_peak: 15.402984509663568
    tail_amplitude: 0.4248311252072677
    turn_rate: 1.4265177916823213e-06
    converged: true
    cycles: 3
    frequency: 0.700056443202262
provenance:
  command: 'swimmer study parameterizations --out studies  # run parameterizations/flapping_v0.50'
  seed: 4001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.03724785493045539
  objective: efficiency
  parameterization: flapping
  desired_speed: 0.5
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 53.02
