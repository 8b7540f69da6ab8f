solver: psm_fem
case: tension-bar
set:
  {}
status: ok
build: "?"
quantities:
  curve_points: 22
  displacement_at_peak: 7.4771052631575702e-06
  elastic_stiffness: 10030619786.71764
  final_displacement_ratio: 1.2965137711272456
  final_force_ratio: 0.020541398180919108
  first_crack_x: 0.0016666666666666668
  first_crack_y: 0.00083333333333333339
  linear_solves: 21
  max_angle_deg: 90
  min_angle_deg: 44.999999999999844
  n_cracked_triangles: 20
  n_dofs: 902
  n_open_cracks: 20
  n_particles: 451
  n_triangles: 800
  obtuse_fraction: 0
  peak_force: 74999.999999998923
  peak_step: 1
  peak_stress: 2999999.9999999567
  reaction_bottom-left_x: -4.2889496398856863e-09
  reaction_bottom_y: -1540.6048635632033
  reaction_top_y: 1540.6048635694808
  sla_events: 21
  sla_last_load_factor: 0.48470849709258995
  sla_teeth: 1
  snap_back_ratio: 0.16079519559821737
  spacing: 0.0025000000000000001
