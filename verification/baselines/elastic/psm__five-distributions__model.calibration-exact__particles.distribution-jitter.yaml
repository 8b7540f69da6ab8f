solver: psm
case: five-distributions
set:
  model.calibration: exact
  particles.distribution: jitter
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479146.868271
  E2_error: 2.7762282522101155e-14
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869461
  max_angle_deg: 120.01200334115416
  min_angle_deg: 13.463245423001565
  n_indefinite_triangles: 0
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.29870129870130097
  nu2_error: 7.6195088885687381e-15
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0.062036055143160129
  reaction_bottom-left_x: -6.1287038607434035e-10
  reaction_bottom_y: 100000.00000000311
  spacing: 0.0050000000000000001
