solver: psm
case: five-distributions
set:
  model.calibration: paper
  particles.distribution: hex
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40180028953.688393
  E2_error: 0.0014343532115337464
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869026
  max_angle_deg: 90
  min_angle_deg: 29.898901838614552
  n_indefinite_triangles: 0
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.29698131867514344
  nu2_error: 0.0057581940006067216
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0
  reaction_bottom-left_x: -9.0619778347900137e-10
  reaction_bottom_y: 99999.999999997817
  spacing: 0.0050000000000000001
