solver: psm
case: five-distributions
set:
  model.calibration: paper
  particles.distribution: mesh
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40057272596.521011
  E2_error: 0.001625187469340644
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869446
  max_angle_deg: 118.6461428788722
  min_angle_deg: 30.676928560563887
  n_indefinite_triangles: 858
  n_particles: 1090
  n_triangles: 2058
  nu2: 0.29437854222391313
  nu2_error: 0.014471836902551653
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0.14917395529640429
  reaction_bottom-left_x: 4.0699887904338539e-10
  reaction_bottom_y: 99999.999999999462
  spacing: 0.0050000000000000001
