solver: psm
case: five-distributions
set:
  material.poissons_ratio: 0.49
  particles.distribution: packed
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 50006579813.13192
  E2_error: 2.7767342015316612e-14
  E2_exact: 50006579813.133308
  E2_reuss: 50006579813.13324
  max_angle_deg: 111.80285334750089
  min_angle_deg: 30.304430058650468
  n_indefinite_triangles: 0
  n_particles: 763
  n_triangles: 1404
  nu2: 0.96078431372549689
  nu2_error: 7.0487833257323717e-15
  nu2_exact: 0.96078431372549011
  obtuse_fraction: 0.1631054131054131
  reaction_bottom-left_x: -1.1827535040582468e-08
  reaction_bottom_y: 100000.00000000201
  spacing: 0.0050000000000000001
