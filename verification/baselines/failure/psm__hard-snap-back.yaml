solver: psm
case: hard-snap-back
set:
  {}
status: ok
build: commit ab1c2a82dbfa+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  boundary_work: 1.130999910745043
  broken_shear: 0
  broken_springs: 182
  broken_tension: 182
  contacts: 0
  damaged_triangles: 211
  displacement_at_peak: 2.9849936786375504e-05
  elastic_stiffness: 2508638251.1355267
  explicit_critical_time_step: 9.6629129194754318e-07
  explicit_steps: 18078
  explicit_time_step: 6.6700043095667268e-07
  final_displacement_ratio: 1.0098877157700636
  final_force_ratio: 0.04985843450018921
  first_break_displacement: 2.9689856682946055e-05
  first_break_force: 74315.160353753454
  first_break_x: 0
  first_break_y: 0.0025000000000000001
  force_window_steps: 1
  free_particles: 7
  hold_steps: 0
  loading_time: 0.012058033790834729
  max_angle_deg: 90
  max_energy_ratio: 0.99518317725582084
  min_angle_deg: 44.999999999999702
  n_edges: 1285
  n_indefinite_triangles: 0
  n_particles: 486
  n_triangles: 800
  obtuse_fraction: 0
  peak_force: 74966.974141606828
  peak_force_raw: 74966.974141606828
  peak_force_window: 74363.609044276105
  peak_force_window_lag_bound: 593.47075443849155
  peak_stress: 2998678.9656642731
  snap_back_ratio: 1
  spacing: 0.0050000000000000001
