solver: psm
case: hard-snap-back
set:
  solver.method: event-driven
status: ok
build: commit ab1c2a82dbfa+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  broken_shear: 0
  broken_springs: 19
  broken_tension: 19
  damaged_triangles: 28
  displacement_at_peak: 2.9908420827565587e-05
  elastic_stiffness: 2507654962.2560267
  final_displacement_ratio: 2.0061239724398963
  final_force_ratio: 4.6566128791939254e-15
  first_break_displacement: 2.9908420827565587e-05
  first_break_force: 74999.999901486342
  first_break_x: 0.02
  first_break_y: 0.39250000000000002
  free_particles: 0
  max_angle_deg: 90
  max_pair_iterations: 46
  min_angle_deg: 44.999999999999702
  n_edges: 1285
  n_events: 19
  n_factorizations: 1
  n_indefinite_triangles: 0
  n_particles: 486
  n_rank_one_updates: 123
  n_triangles: 800
  obtuse_fraction: 0
  peak_event: 1
  peak_force: 74999.999901486342
  peak_stress: 2999999.9960594536
  snap_back_ratio: 0.36309851243326641
  spacing: 0.0050000000000000001
