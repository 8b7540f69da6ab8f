solver: psm_fem
case: hard-snap-back
set:
  {}
status: ok
build: "?"
quantities:
  curve_points: 17
  elastic_stiffness: 2507654946.6794834
  final_force_ratio: 0.048994230853912746
  first_crack_x: 0.023333333333333331
  first_crack_y: 0.38166666666666671
  linear_solves: 16
  max_angle_deg: 90
  min_angle_deg: 44.999999999999702
  n_cracked_triangles: 15
  n_dofs: 972
  n_open_cracks: 15
  n_particles: 486
  n_triangles: 800
  obtuse_fraction: 0
  peak_displacement: 2.9908421052621756e-05
  peak_force: 74999.999999979744
  peak_step: 1
  peak_stress: 2999999.9999991897
  sla_events: 16
  sla_last_load_factor: 0.35060845400837642
  sla_teeth: 1
  snap_back_ratio: 0.15244667742085183
  spacing: 0.0050000000000000001
