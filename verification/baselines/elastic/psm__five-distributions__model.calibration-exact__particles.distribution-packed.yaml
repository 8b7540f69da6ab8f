solver: psm
case: five-distributions
set:
  model.calibration: exact
  particles.distribution: packed
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479146.870148
  E2_error: 1.9015262001439149e-14
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869377
  max_angle_deg: 111.80285334750089
  min_angle_deg: 30.304430058650468
  n_indefinite_triangles: 0
  n_particles: 763
  n_triangles: 1404
  nu2: 0.29870129870129958
  nu2_error: 2.9734668833438977e-15
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0.1631054131054131
  reaction_bottom-left_x: 1.0596621140526458e-11
  reaction_bottom_y: 99999.999999997817
  spacing: 0.0050000000000000001
