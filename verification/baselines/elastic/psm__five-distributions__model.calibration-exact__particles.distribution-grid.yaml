solver: psm
case: five-distributions
set:
  model.calibration: exact
  particles.distribution: grid
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479146.868805
  E2_error: 1.4451599121093753e-14
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.868889
  max_angle_deg: 90
  min_angle_deg: 44.999999999999844
  n_indefinite_triangles: 0
  n_particles: 861
  n_triangles: 1600
  nu2: 0.29870129870129897
  nu2_error: 9.2920840104496801e-16
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0
  reaction_bottom-left_x: 1.7391167888583185e-10
  reaction_bottom_y: 100000.00000000156
  spacing: 0.0050000000000000001
