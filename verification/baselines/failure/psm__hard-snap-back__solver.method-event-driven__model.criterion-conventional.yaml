solver: psm
case: hard-snap-back
set:
  solver.method: event-driven
  model.criterion: conventional
status: ok
build: commit ab1c2a82dbfa+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  broken_shear: 1
  broken_springs: 6
  broken_tension: 5
  damaged_triangles: 10
  displacement_at_peak: 2.0303435941873321e-05
  elastic_stiffness: 2507654962.2560267
  final_displacement_ratio: 2.9551648386890732
  final_force_ratio: 0
  first_break_displacement: 2.0303435941873321e-05
  first_break_force: 50914.011890485999
  first_break_x: 0.02
  first_break_y: 0.39750000000000002
  free_particles: 0
  max_angle_deg: 90
  max_pair_iterations: 1
  min_angle_deg: 44.999999999999702
  n_edges: 1285
  n_events: 6
  n_factorizations: 1
  n_indefinite_triangles: 0
  n_particles: 486
  n_rank_one_updates: 21
  n_triangles: 800
  obtuse_fraction: 0
  peak_event: 1
  peak_force: 50914.011890485999
  peak_stress: 2036560.47561944
  snap_back_ratio: 0.10541208668102696
  spacing: 0.0050000000000000001
