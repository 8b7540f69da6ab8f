solver: psm_fem
case: hard-snap-back
set:
  {}
status: ok
build: "?"
quantities:
  curve_points: 12
  displacement_at_peak: 2.9908421052629346e-05
  elastic_stiffness: 2507654946.6795158
  final_displacement_ratio: 0.65888064226166387
  final_force_ratio: 0.013614644497495674
  first_crack_x: 0.0016666666666666668
  first_crack_y: 0.0033333333333333335
  linear_solves: 11
  max_angle_deg: 90
  min_angle_deg: 44.999999999999702
  n_cracked_triangles: 10
  n_dofs: 972
  n_open_cracks: 10
  n_particles: 486
  n_triangles: 800
  obtuse_fraction: 0
  peak_force: 74999.999999999753
  peak_step: 1
  peak_stress: 2999999.9999999898
  sla_events: 11
  sla_last_load_factor: 0.32843466120314485
  sla_teeth: 1
  snap_back_ratio: 0.12352540349165701
  spacing: 0.0050000000000000001
