# Gait table for robot thesis (340b7c9d11d7) built by `swimmer table --studies studies` from 22 efficiency, 10 acceleration and 3 braking runs.
# Generated: do not edit by hand; provenance of every anchor is in gait_table.provenance_*.
/**:
  ros__parameters:
    gait_table.n_joints: 9
    gait_table.frequency_limit: 1.0
    gait_table.set_points:
    - 0.0
    - 0.4918215585889803
    - 0.5901858703067764
    - 0.6885501820245724
    - 0.7869144937423685
    - 0.8852788054601646
    - 1.0
    gait_table.profiles:
    - 0.07555697825609053
    - 0.018238588433407227
    - 5.4241904424012975e-05
    - 0.0016180877993714898
    - 0.0035442752484802454
    - 3.115780761348691e-05
    - 0.03961390673516489
    - 0.18441189771516064
    - 0.4965445064316269
    - 0.12905716331237158
    - 0.040490153137417065
    - 0.0014819080648744627
    - 3.5610896077097227e-06
    - 0.024026245206480657
    - 0.06704222844039698
    - 0.1446283189364192
    - 0.27788245986964977
    - 0.48790259441519124
    - 0.1695159641979211
    - 0.06616647200867375
    - 0.012607356157932634
    - 0.0080092200872042
    - 0.051542667237994874
    - 0.1377375387765134
    - 0.24256062676777662
    - 0.3373379610015037
    - 0.393395571267414
    - 0.21209310908519183
    - 0.08555682232406449
    - 0.03081113796019017
    - 0.04133580068226511
    - 0.11061055517898544
    - 0.22363174625658747
    - 0.331462119191467
    - 0.37668101937756043
    - 0.3018677922088038
    - 0.2859208407554078
    - 0.1071843603559465
    - 0.054736753485147754
    - 0.09529447624564923
    - 0.19557398474008847
    - 0.31759491823051966
    - 0.4045896486166619
    - 0.3950937309576511
    - 0.22764272031262311
    - 0.3258619879989805
    - 0.14664928559838883
    - 0.1096091196507277
    - 0.17104299869544345
    - 0.2872524312719825
    - 0.4101339654927862
    - 0.473964307762274
    - 0.40861520405786084
    - 0.1439584003569614
    - 0.4446703392915461
    - 0.31543030898942387
    - 0.3107670781976259
    - 0.3852370046601581
    - 0.4933964461210261
    - 0.5856419635248717
    - 0.5957309306188784
    - 0.4532609243508658
    - 0.08782952166865336
    gait_table.wavelengths:
    - 1.4774873894403804
    - 1.2799897506831033
    - 1.2114773626034316
    - 1.1487632761640874
    - 1.1372593625078797
    - 1.1207839483397137
    - 1.309144234323542
    gait_table.anchor_speeds:
    - 0.3
    - 0.5
    - 0.6
    - 0.7
    - 0.8
    - 0.9
    - 1.0166288794547425
    gait_table.feedforward_speeds:
    - 0.0
    - 0.1
    - 0.2
    - 0.3
    - 0.4
    - 0.5
    - 0.6
    - 0.7
    - 0.8
    - 0.9
    - 1.0
    gait_table.feedforward_frequencies:
    - 0.0
    - 0.2743330154658522
    - 0.5416101931091906
    - 0.8083388744413474
    - 0.9999012213417885
    - 0.9999966564881375
    - 0.9999966564881375
    - 0.9999966564881375
    - 0.9999966564881375
    - 0.9999991510135247
    - 0.9999991510135247
    gait_table.brake_profile:
    - 0.037948204328245326
    - 0.0
    - 0.05706253707784929
    - 0.8165791654902328
    - 1.4068852720744984
    - 1.4735772765580302
    - 1.252187767137267
    - 1.1257333741259106
    - 1.4772307278376626
    gait_table.brake_wavenumber: -2.2516934175041126
    gait_table.brake_frequency: 0.9056599966088739
    gait_table.provenance_keys:
    - anchor_0
    - anchor_1
    - anchor_2
    - anchor_3
    - anchor_4
    - anchor_5
    - anchor_6
    - feedforward_absolute_v0.10
    - feedforward_absolute_v0.20
    - feedforward_absolute_v0.30
    - feedforward_absolute_v0.40
    - feedforward_absolute_v0.50
    - feedforward_absolute_v0.60
    - feedforward_absolute_v0.70
    - feedforward_absolute_v0.80
    - feedforward_absolute_v0.90
    - feedforward_absolute_v1.00_r02
    - built_by
    - swimmer_ros_version
    - clipped_profile_values
    - anchors_left_out_as_dominated
    - runs_left_out_below_desired_speed
    - feedforward_raised_points
    - robot_name
    - robot_digest
    - robot_description
    - anchor_rule
    - brake
    gait_table.provenance_values:
    - '{"run":"absolute_v0.30","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.30","seed":2001,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":3.020127638150323,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v0.50","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.50","seed":4001,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":0.9349952053312217,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v0.60","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.60","seed":5001,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":0.569450501314925,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v0.70","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.70","seed":6001,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":0.35310895406863824,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v0.80","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.80","seed":7001,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":0.21931795502758125,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v0.90","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.90","seed":8001,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":0.13771511000713,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"run09","command":"swimmer study acceleration --out out/studies --no-progress  # run acceleration/run09","seed":9,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":0.754867854652515,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v0.10","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.10","seed":1,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":27.194488632912375,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v0.20","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.20","seed":1001,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":6.82099823842553,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v0.30","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.30","seed":2001,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":3.020127638150323,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v0.40","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.40","seed":3001,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":1.6405090566742886,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v0.50","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.50","seed":4001,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":0.9349952053312217,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v0.60","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.60","seed":5001,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":0.569450501314925,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v0.70","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.70","seed":6001,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":0.35310895406863824,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v0.80","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.80","seed":7001,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":0.21931795502758125,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v0.90","command":"swimmer study efficiency --work absolute --out out/studies --no-progress  #
      run efficiency/absolute_v0.90","seed":8001,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":0.13771511000713,"swimmer_ros_version":"0.1.0"}'
    - '{"run":"absolute_v1.00_r02","command":"swimmer optimize --speed 1.0 --work absolute --seed 9002
      --population 200 --iterations 600 --out out/studies/efficiency/absolute_v1.00_r02 --resume --no-progress","seed":9002,"algorithm":"pso","budget":{"population":200,"iterations":600,"evaluations":120000},"fitness":0.006864130700927392,"swimmer_ros_version":"0.1.0"}'
    - swimmer table --studies studies
    - 0.1.0
    - '0'
    - absolute_v1.00_r02
    - none
    - '4'
    - thesis
    - 340b7c9d11d7
    - '{"name":"thesis","body":{"n_links":10,"link_length":0.1,"major_diameter":0.1,"minor_diameter":0.05,"density":1000.0},"fluid":{"density":1000.0,"drag_coefficient":2.0,"added_mass_coefficient":1.0,"friction_coefficient":0.03,"moment_coefficient":1.0},"model":{"accel_perp":"projected","lateral_drag":"center","inertia":"cylinder"},"joint_limits":{"max_joint_angle":2.0}}'
    - '0: fastest absolute-work run below the frequency limit and slower than the acceleration gait; middle:
      absolute-work runs at 0.5-1.0 m/s at set point v/v_accel; 1: best acceleration run at its steady
      speed'
    - '{"run":"run03","command":"swimmer study braking --out studies --no-progress  # run braking/run03","seed":3,"algorithm":"pso","budget":{"population":100,"iterations":100,"evaluations":10000},"fitness":0.797166437772426,"swimmer_ros_version":"0.1.0"}'
