solver: psm_fem
case: tension-bar
set:
  {}
status: ok
build: "?"
quantities:
  curve_points: 22
  elastic_stiffness: 10030619786.717638
  final_force_ratio: 0.01065109418934743
  first_crack_x: 0.00083333333333333339
  first_crack_y: 0.0016666666666666668
  linear_solves: 21
  max_angle_deg: 90
  min_angle_deg: 44.999999999999844
  n_cracked_triangles: 20
  n_dofs: 902
  n_open_cracks: 20
  n_particles: 451
  n_triangles: 800
  obtuse_fraction: 0
  peak_displacement: 7.4771052631572899e-06
  peak_force: 74999.9999999961
  peak_step: 1
  peak_stress: 2999999.999999844
  sla_events: 21
  sla_last_load_factor: 0.47555547836069817
  sla_teeth: 1
  snap_back_ratio: 0.16026252567098453
  spacing: 0.0025000000000000001
