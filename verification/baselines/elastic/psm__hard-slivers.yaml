solver: psm
case: hard-slivers
set:
  {}
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479146.89402
  E2_error: 6.1400281002647008e-13
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.871849
  max_angle_deg: 90
  mean_edge_length: 0.0068467188755158758
  min_angle_deg: 3.0127875041832355
  n_indefinite_triangles: 0
  n_particles: 4011
  n_triangles: 7600
  nu2: 0.29870129870152917
  nu2_error: 7.7161465622774139e-13
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0
  reaction_bottom-left_x: -5.492368100839226e-08
  reaction_bottom_y: 99999.999999870342
