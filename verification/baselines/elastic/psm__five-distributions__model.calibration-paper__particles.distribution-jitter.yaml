solver: psm
case: five-distributions
set:
  model.calibration: paper
  particles.distribution: jitter
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40330783812.599365
  E2_error: 0.0051917197082332767
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869461
  max_angle_deg: 120.01200334115416
  min_angle_deg: 13.463245423001565
  n_indefinite_triangles: 266
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.29586762122903687
  nu2_error: 0.0094866593636591355
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0.062036055143160129
  reaction_bottom-left_x: 1.3631051842821762e-10
  reaction_bottom_y: 99999.999999998574
  spacing: 0.0050000000000000001
